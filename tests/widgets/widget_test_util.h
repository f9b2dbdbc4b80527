// Helpers shared by the widget tests.
#pragma once

#include <QByteArray>
#include <QString>

#include <functional>
#include <string>

#include "io/scenario_io.h"

namespace cl::gui::test {

// A file of the source tree (resources/scenarios/default.json, ...).
std::string sourceFile(const std::string& rel);
// Reads a scenario from text with a file name in the source tree's scenario folder.
io::LoadedScenario scenarioFromText(const std::string& json);
// The default preset.
io::LoadedScenario defaultScenario();
// Processes events until pred() holds or the timeout passes; returns pred().
bool waitUntil(const std::function<bool()>& pred, int timeoutMs = 20000);
// The whole file; empty when it cannot be read.
QByteArray readAll(const QString& file);
// A fresh temporary folder, removed at exit.
QString tempDir();

}  // namespace cl::gui::test
