#include "help/help_sections.h"

namespace cl::help {

QString dockSection(const QString& dockName) {
  static const QStringList docks = {"path", "machine", "control", "results", "cutting", "tuning"};
  if (!docks.contains(dockName)) return QString();
  return "the-" + dockName + "-dock";
}

QStringList knownSections() {
  return {"first-run", "the-docks", dockSection("path"), dockSection("machine"), dockSection("control"),
          dockSection("cutting"), dockSection("results"), dockSection("tuning"), "live-tuning",
          "reading-the-xy-magnified-and-polar-plots", "the-papers-presets", "g-code-dxf-and-csv-import", "captures",
          "tuning-assistants", "ballbar", "reports", "the-command-line", "files-and-double-click", "about-and-licences"};
}

}  // namespace cl::help
