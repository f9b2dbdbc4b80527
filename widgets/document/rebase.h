// Relative file names inside a scenario (path files, cutting data) refer to the
// scenario's folder. Saving the scenario elsewhere rewrites them so they still
// name the same files.
#pragma once

#include <string>

#include "sim/scenario.h"

namespace cl::gui {

// Every relative "file" value anywhere in `j` made relative to newDir (or
// absolute when it lies outside newDir's tree).
void rebaseFiles(Json& j, const std::string& oldDir, const std::string& newDir);
Scenario rebased(const Scenario& s, const std::string& newDir);

}  // namespace cl::gui
