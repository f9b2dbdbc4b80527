#include "document/rebase.h"

#include <QDir>
#include <QFileInfo>

namespace cl::gui {

void rebaseFiles(Json& j, const std::string& oldDir, const std::string& newDir) {
  if (j.is_array()) {
    for (Json& e : j) rebaseFiles(e, oldDir, newDir);
    return;
  }
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it.key() == "file" && it.value().is_string()) {
      const QString f = QString::fromStdString(it.value().get<std::string>());
      if (QFileInfo(f).isAbsolute()) continue;
      const QString abs = QDir(QString::fromStdString(oldDir)).absoluteFilePath(f);
      QString rel = QDir(QString::fromStdString(newDir)).relativeFilePath(abs);
      if (rel.startsWith("..")) rel = QDir::cleanPath(abs);
      it.value() = rel.toStdString();
    } else {
      rebaseFiles(it.value(), oldDir, newDir);
    }
  }
}

Scenario rebased(const Scenario& s, const std::string& newDir) {
  Scenario out = s;
  if (s.baseDir != newDir) {
    rebaseFiles(out.path, s.baseDir, newDir);
    rebaseFiles(out.cutting, s.baseDir, newDir);
    out.baseDir = newDir;
  }
  return out;
}

}  // namespace cl::gui
