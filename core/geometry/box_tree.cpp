#include "geometry/box_tree.h"

#include <algorithm>

namespace cl::geo::detail {

namespace {

// Rounds outwards so the float box still contains the double box, after a small
// margin for the rounding of the curve evaluation itself (~1e-16 relative).
float down(double v) {
  v -= 1e-13 * (1.0 + std::fabs(v));
  float f = static_cast<float>(v);
  if (static_cast<double>(f) > v) f = std::nextafter(f, -INFINITY);
  return f;
}

float up(double v) {
  v += 1e-13 * (1.0 + std::fabs(v));
  float f = static_cast<float>(v);
  if (static_cast<double>(f) < v) f = std::nextafter(f, INFINITY);
  return f;
}

}  // namespace

void BoxTree::storeBox(Node& n, const Vec3& lo, const Vec3& hi) {
  for (int k = 0; k < 3; ++k) {
    // NaN or infinite boxes (pieces without a proven bound) become "everywhere".
    n.lo[k] = std::isfinite(lo[k]) ? down(lo[k]) : -INFINITY;
    n.hi[k] = std::isfinite(hi[k]) ? up(hi[k]) : INFINITY;
  }
}

bool BoxTree::rootBox(Vec3& lo, Vec3& hi) const {
  if (nodes_.empty()) return false;
  for (int k = 0; k < 3; ++k) {
    lo[k] = nodes_[0].lo[k];
    hi[k] = nodes_[0].hi[k];
  }
  return true;
}

}  // namespace cl::geo::detail
