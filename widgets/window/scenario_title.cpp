#include "window/scenario_title.h"

#include <QFileInfo>

#include "util/param.h"

namespace cl::gui {

QString pathSummary(const Json& path) {
  if (!path.is_object()) return "no path";
  const std::string type = path.value("type", std::string());
  QString label = QString::fromStdString(type);
  if (const ModelDesc* d = findModel(pathTypeDescs(), type)) label = QString::fromStdString(d->label);
  if (path.contains("file") && path["file"].is_string())
    return label + " " + QFileInfo(QString::fromStdString(path["file"].get<std::string>())).fileName();
  if (path.contains("points") && path["points"].is_array())
    return label + QString(", %1 points").arg(path["points"].size());
  if (path.contains("segments") && path["segments"].is_array())
    return label + QString(", %1 segments").arg(path["segments"].size());
  return label;
}

QString scenarioTitle(const Scenario& s, const Json& namedPath) {
  const QString name = QString::fromStdString(s.name);
  if (name.isEmpty()) return "Untitled: " + pathSummary(s.path);
  if (s.path == namedPath) return name;
  return pathSummary(s.path) + " — edited from \"" + name + "\"";
}

}  // namespace cl::gui
