#include "window/app_setup.h"

#include <QApplication>
#include <QIcon>
#include <QSurfaceFormat>

#ifdef CONTOURLAB_HAVE_VTK
#include "view3d/path_view_3d.h"
#endif

static void initResources() { Q_INIT_RESOURCE(contourlab); }

namespace cl::gui {

void prepareApplication() {
#ifdef CONTOURLAB_HAVE_VTK
  QSurfaceFormat::setDefaultFormat(PathView3D::defaultSurfaceFormat());
#endif
}

void setupApplication(QApplication& app) {
  initResources();
  app.setOrganizationName("ContourLab");
  app.setApplicationName("ContourLab");
  app.setApplicationVersion(CONTOURLAB_VERSION);
  app.setWindowIcon(QIcon(":/icons/contourlab.svg"));
  app.setDesktopFileName("contourlab");
}

}  // namespace cl::gui
