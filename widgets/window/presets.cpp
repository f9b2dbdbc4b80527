#include "window/presets.h"

#include <QCoreApplication>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>

namespace cl::gui {

QString presetDir() {
  QStringList candidates;
  const QString env = qEnvironmentVariable("CONTOURLAB_PRESETS");
  if (!env.isEmpty()) candidates << env;
  const QString app = QCoreApplication::applicationDirPath();
  candidates << app + "/../share/contourlab/scenarios"        // installed: bin/ and share/
             << app + "/../../../resources/scenarios";        // build tree: BUILD/app/gui
#ifdef CONTOURLAB_SOURCE_DIR
  candidates << QString(CONTOURLAB_SOURCE_DIR) + "/resources/scenarios";
#endif
  for (const QString& c : candidates)
    if (QFileInfo(c).isDir()) return QDir(c).canonicalPath();
  return QString();
}

bool isScenarioFile(const QString& file) {
  // Study files (*.study.json) and neuro weights (seed000_weights/...) are JSON
  // too, but not scenarios: a scenario is an object with a path.
  if (file.endsWith(".study.json", Qt::CaseInsensitive)) return false;
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly)) return false;
  const QJsonDocument d = QJsonDocument::fromJson(f.readAll());
  return d.isObject() && d.object().contains("path");
}

QStringList presetFiles() {
  const QString dir = presetDir();
  if (dir.isEmpty()) return {};
  QStringList out;
  QDirIterator it(dir, {"*.json"}, QDir::Files, QDirIterator::Subdirectories);
  while (it.hasNext()) {
    const QString f = it.next();
    if (isScenarioFile(f)) out << QDir(dir).relativeFilePath(f);
  }
  // Top-level presets first, then each folder's, each group by name.
  std::sort(out.begin(), out.end(), [](const QString& a, const QString& b) {
    const bool da = a.contains('/'), db = b.contains('/');
    if (da != db) return !da;
    return a < b;
  });
  return out;
}

QString defaultScenario() {
  const QString dir = presetDir();
  const QString f = dir + "/default.json";
  return !dir.isEmpty() && QFileInfo::exists(f) ? f : QString();
}

}  // namespace cl::gui
