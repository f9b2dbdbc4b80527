// The ballbar figures moved to the core (core/analysis/circle_fit.h); the names
// stay available to the widgets under cl::gui.
#pragma once

#include "analysis/circle_fit.h"

namespace cl::gui {

using analysis::BallbarData;
using analysis::BallbarFigures;
using analysis::Circle2;
using analysis::ballbar;
using analysis::fitCircle;
using analysis::nominalCircle;

}  // namespace cl::gui
