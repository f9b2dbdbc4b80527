// The name the window, the Results dock, Compare and the report give the shown
// scenario. A scenario's name describes the path it was written for ("... circle
// R = 10 mm at 62 mm/s"); once the path is switched to a line, a G-code file or
// a drawing, that name would be wrong, so the title then names the path and says
// which scenario it was edited from.
#pragma once

#include <QString>

#include "sim/scenario.h"

namespace cl::gui {

// "line", "G-code program part.ngc", "polyline (drawn), 5 points", ...
QString pathSummary(const Json& path);

// The scenario's name while its path is `namedPath` (the path it was loaded
// with); otherwise `<path summary> — edited from "<name>"`.
QString scenarioTitle(const Scenario& s, const Json& namedPath);

}  // namespace cl::gui
