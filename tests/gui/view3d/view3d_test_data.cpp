#include "view3d_test_data.h"

#include <cmath>
#include <numbers>

namespace cl::gui::view3d_test {

std::array<double, 3> helixPoint(const HelixSpec& h, double u) {
  const double a = 2 * std::numbers::pi * h.turns * u;
  return {h.radius * std::cos(a), h.radius * std::sin(a), h.pitch * h.turns * u};
}

double helixError(const HelixSpec& h, double u) { return h.errMax * u; }

std::array<double, 3> helixActual(const HelixSpec& h, double u) {
  const double a = 2 * std::numbers::pi * h.turns * u;
  const double r = h.radius + helixError(h, u);
  return {r * std::cos(a), r * std::sin(a), h.pitch * h.turns * u};
}

View3DData helixData(const HelixSpec& h) {
  View3DData d;
  d.reference.reserve(h.samples);
  d.actual.reserve(h.samples);
  d.nearest.reserve(h.samples);
  d.error.reserve(h.samples);
  for (std::size_t i = 0; i < h.samples; ++i) {
    const double u = h.samples > 1 ? static_cast<double>(i) / static_cast<double>(h.samples - 1) : 0;
    d.reference.push_back(helixPoint(h, u));
    d.nearest.push_back(helixPoint(h, u));
    d.actual.push_back(helixActual(h, u));
    d.error.push_back(helixError(h, u));
  }
  return d;
}

}  // namespace cl::gui::view3d_test
