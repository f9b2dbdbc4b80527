// Synthetic results for the 3-D view tests and the benchmark: a helix about the Z axis
// whose tool positions leave the path radially outwards by an error that grows linearly
// from 0 at the start to errMax at the end (so the tube runs blue -> red).
#pragma once

#include "path_view_3d.h"

#include <array>
#include <cstddef>

namespace cl::gui::view3d_test {

struct HelixSpec {
  double radius = 10.0;  // mm
  double pitch = 5.0;    // mm per turn
  double turns = 2.0;
  std::size_t samples = 4000;
  double errMax = 0.01;  // mm
};

// u in [0, 1] along the helix.
std::array<double, 3> helixPoint(const HelixSpec& h, double u);
// Error of sample u (mm).
double helixError(const HelixSpec& h, double u);
// Tool position at u: the helix point pushed outwards by helixError.
std::array<double, 3> helixActual(const HelixSpec& h, double u);
View3DData helixData(const HelixSpec& h);

}  // namespace cl::gui::view3d_test
