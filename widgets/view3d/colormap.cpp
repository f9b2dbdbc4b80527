#include "colormap.h"

#include <algorithm>
#include <array>

namespace cl::gui::view3d {

namespace {
// Stops chosen so that neighbouring stops differ clearly in hue and the ends are not
// too dark on the light background of the view.
constexpr std::array<Rgb, 5> kStops{{{0.17, 0.29, 0.80},
                                     {0.05, 0.65, 0.85},
                                     {0.30, 0.75, 0.25},
                                     {0.97, 0.72, 0.10},
                                     {0.85, 0.10, 0.10}}};
}  // namespace

Rgb errorColour(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const double x = t * static_cast<double>(kStops.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(x), kStops.size() - 2);
  const double f = x - static_cast<double>(i);
  const Rgb& a = kStops[i];
  const Rgb& b = kStops[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

}  // namespace cl::gui::view3d
