// The colour scale of the contour-error tube: blue (no error) through cyan, green and
// amber to red (the largest error of the run). Plain C++ so tests can predict the
// colour a pixel of the tube should have.
#pragma once

namespace cl::gui::view3d {

struct Rgb {
  double r = 0, g = 0, b = 0;  // 0 ... 1
};

// t = error / largest error, clamped to [0, 1].
Rgb errorColour(double t);

// Number of entries of the lookup table built from errorColour.
inline constexpr int kColourSteps = 256;

}  // namespace cl::gui::view3d
