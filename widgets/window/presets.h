// Where the scenario presets live and what they are: resources/scenarios in the
// source tree (and its papers/ and 3d/ folders), share/contourlab/scenarios
// when installed, or the folder in $CONTOURLAB_PRESETS.
#pragma once

#include <QString>
#include <QStringList>

namespace cl::gui {

// The first existing preset folder, or empty.
QString presetDir();
// Every scenario below presetDir() (not study files, not neuro weights), as paths
// relative to it, sorted (folders first).
QStringList presetFiles();
// Whether a JSON file is a scenario (an object with a "path"), not a study or weights file.
bool isScenarioFile(const QString& file);
// resources/scenarios/default.json, or empty if there is none.
QString defaultScenario();

}  // namespace cl::gui
