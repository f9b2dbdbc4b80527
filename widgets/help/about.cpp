#include "help/about.h"

#include <QIcon>
#include <QList>
#include <QMessageBox>
#include <QtGlobal>

#include "contourlab_version.h"

// Versions of the libraries the build found (widgets/help/CMakeLists.txt); empty
// when CMake could not tell.
#ifndef CL_QCUSTOMPLOT_VERSION
#define CL_QCUSTOMPLOT_VERSION ""
#endif
#ifndef CL_VTK_VERSION
#define CL_VTK_VERSION ""
#endif
#ifndef CL_EIGEN_VERSION
#define CL_EIGEN_VERSION ""
#endif
#ifndef CL_JSON_VERSION
#define CL_JSON_VERSION ""
#endif
#ifndef CL_DXFLIB_VERSION
#define CL_DXFLIB_VERSION ""
#endif
#ifndef CL_NLOPT_VERSION
#define CL_NLOPT_VERSION ""
#endif
#ifndef CL_BOOST_VERSION
#define CL_BOOST_VERSION ""
#endif

namespace cl::help {

QList<LibraryInfo> libraries() {
  QList<LibraryInfo> l;
  l.append({"Qt", qVersion(), "LGPL-3.0-only or GPL-2.0/3.0", "windows, widgets, printing, SVG"});
  l.append({"QCustomPlot", CL_QCUSTOMPLOT_VERSION, "GPL-3.0-or-later", "the plots"});
#ifdef CL_HAVE_VTK
  l.append({"VTK", CL_VTK_VERSION, "BSD-3-Clause", "the 3-D view"});
#endif
  l.append({"Eigen", CL_EIGEN_VERSION, "MPL-2.0", "linear algebra"});
  l.append({"nlohmann-json", CL_JSON_VERSION, "MIT", "scenario and result files"});
  l.append({"dxflib", CL_DXFLIB_VERSION, "GPL-2.0-or-later", "DXF import"});
  l.append({"NLopt", CL_NLOPT_VERSION, "LGPL-2.1-or-later (parts MIT)", "the tuning optimiser"});
  l.append({"Boost.Math", CL_BOOST_VERSION, "BSL-1.0", "root finding and special functions"});
  return l;
}

QString aboutText() {
  QString rows;
  for (const LibraryInfo& lib : libraries())
    rows += QString("<tr><td>%1</td><td>%2</td><td>%3</td><td>%4</td></tr>")
                .arg(lib.name, lib.version.isEmpty() ? QString("&ndash;") : lib.version, lib.licence, lib.use);
  return QString(
             "<h3>ContourLab %1</h3>"
             "<p>A lab for CNC contouring control: toolpaths, axis dynamics, contour-error models and "
             "controllers, tuned live. The same engine runs headless as <tt>contourlab-cli</tt>.</p>"
             "<p>Copyright &copy; 2026 ContourLab developers. ContourLab is free software: you can "
             "redistribute it and/or modify it under the terms of the GNU General Public License "
             "(<b>GPL-3.0-or-later</b>) as published by the Free Software Foundation, version 3 of the "
             "License or any later version. It comes with ABSOLUTELY NO WARRANTY.</p>"
             "<p>Built with:</p>"
             "<table cellspacing='0' cellpadding='3'>"
             "<tr><th align='left'>library</th><th align='left'>version</th><th align='left'>licence</th>"
             "<th align='left'>for</th></tr>%2</table>")
      .arg(QString(CONTOURLAB_VERSION_FULL).toHtmlEscaped(), rows);
}

void showAbout(QWidget* parent) {
  QMessageBox box(parent);
  box.setObjectName("aboutBox");
  box.setWindowTitle("About ContourLab");
  box.setTextFormat(Qt::RichText);
  box.setText(aboutText());
  box.setIconPixmap(QIcon(":/icons/contourlab.svg").pixmap(64, 64));
  box.exec();
}

}  // namespace cl::help
