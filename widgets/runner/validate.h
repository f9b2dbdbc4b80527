// Checks a scenario edited in the GUI before it runs, with core's one validator
// (core/sim/validate.h): every block against its parameter description and the
// rules across blocks. Errors are InputError naming the block and key
// ("axes.x.controller.kp = -1 is out of range: ..."), shown in the status line.
#pragma once

#include "geometry/curve.h"
#include "sim/scenario.h"

namespace cl::gui {

void validateScenario(const Scenario& s);
// The same with the rules that need the built path (3-D path needs a z axis and
// 3-D estimators; the feed against the path).
void validateAgainstPath(const Scenario& s, const geo::Curve& path);

}  // namespace cl::gui
