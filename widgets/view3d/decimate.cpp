#include "decimate.h"

#include <algorithm>

namespace cl::gui::view3d {

namespace {

// Squared "excess" of point i over the chord a-b: > 1 means the point must stay.
// Distances are measured to the chord as a segment (not the infinite line) so that a
// path that turns back on itself keeps its turning point.
inline double excess2(const double* xyz, const float* invTol, const double* value,
                      double invValueTol, std::uint32_t a, std::uint32_t b, std::uint32_t i) {
  const double* pa = xyz + 3 * std::size_t{a};
  const double* pb = xyz + 3 * std::size_t{b};
  const double* p = xyz + 3 * std::size_t{i};
  const double dx = pb[0] - pa[0], dy = pb[1] - pa[1], dz = pb[2] - pa[2];
  const double qx = p[0] - pa[0], qy = p[1] - pa[1], qz = p[2] - pa[2];
  const double len2 = dx * dx + dy * dy + dz * dz;
  double t;
  if (len2 > 0.0) {
    t = std::clamp((qx * dx + qy * dy + qz * dz) / len2, 0.0, 1.0);
  } else {
    // A chord of zero length (the tool stood still): interpolate by sample index.
    t = static_cast<double>(i - a) / static_cast<double>(b - a);
  }
  const double rx = qx - t * dx, ry = qy - t * dy, rz = qz - t * dz;
  const double k = invTol[i];
  double e = (rx * rx + ry * ry + rz * rz) * k * k;
  if (value != nullptr && invValueTol > 0.0) {
    const double dv = (value[i] - (value[a] + t * (value[b] - value[a]))) * invValueTol;
    e = std::max(e, dv * dv);
  }
  return e;
}

}  // namespace

void decimatePolyline(const double* xyz, const float* invTol, const double* value,
                      double invValueTol, std::size_t n, std::vector<std::uint32_t>& keep,
                      DecimateScratch& scratch, std::size_t blockSize) {
  keep.clear();
  if (n == 0) {
    return;
  }
  if (n == 1) {
    keep.push_back(0);
    return;
  }
  blockSize = std::max<std::size_t>(blockSize, 2);
  auto& stack = scratch.stack;
  const std::size_t last = n - 1;
  for (std::size_t start = 0; start < last; start += blockSize) {
    const std::size_t end = std::min(start + blockSize, last);
    stack.clear();
    stack.emplace_back(static_cast<std::uint32_t>(start), static_cast<std::uint32_t>(end));
    // Iterative Douglas–Peucker. The left half is pushed last so it is finished first:
    // the start point of each accepted chord is then emitted in increasing order.
    while (!stack.empty()) {
      const auto [a, b] = stack.back();
      stack.pop_back();
      double worst = 1.0;
      std::uint32_t worstAt = 0;
      for (std::uint32_t i = a + 1; i < b; ++i) {
        const double e = excess2(xyz, invTol, value, invValueTol, a, b, i);
        if (e > worst) {
          worst = e;
          worstAt = i;
        }
      }
      if (worstAt != 0) {
        stack.emplace_back(worstAt, b);
        stack.emplace_back(a, worstAt);
      } else {
        keep.push_back(a);
      }
    }
  }
  keep.push_back(static_cast<std::uint32_t>(last));
}

}  // namespace cl::gui::view3d
