#include "widget_test_util.h"

#include <QDeadlineTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <memory>
#include <vector>

namespace cl::gui::test {

std::string sourceFile(const std::string& rel) { return std::string(CONTOURLAB_SOURCE_DIR) + "/" + rel; }

io::LoadedScenario scenarioFromText(const std::string& json) {
  return io::readScenarioText(json, sourceFile("resources/scenarios/test.json"));
}

io::LoadedScenario defaultScenario() { return io::readScenarioFile(sourceFile("resources/scenarios/default.json")); }

bool waitUntil(const std::function<bool()>& pred, int timeoutMs) { return QTest::qWaitFor(pred, timeoutMs); }

QByteArray readAll(const QString& file) {
  QFile f(file);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QString tempDir() {
  static std::vector<std::unique_ptr<QTemporaryDir>> dirs;
  dirs.push_back(std::make_unique<QTemporaryDir>());
  return dirs.back()->path();
}

}  // namespace cl::gui::test
