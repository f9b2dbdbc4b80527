// Help > About: the version, the licence, and the libraries ContourLab is built on
// with their licences (the versions are the ones it was built against).
#pragma once

#include <QString>

class QWidget;

namespace cl::help {

struct LibraryInfo {
  QString name, version, licence, use;
};
// The linked and header-only libraries, Qt first.
QList<LibraryInfo> libraries();
// The About text (rich text): name, CONTOURLAB_VERSION_FULL, licence, libraries.
QString aboutText();
void showAbout(QWidget* parent);

}  // namespace cl::help
