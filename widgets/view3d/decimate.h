// Screen-space decimation of long 3-D polylines (issue 8: a 1,000,000-sample path must
// stay interactive). Plain C++: no Qt, no VTK, so it is tested without a display.
//
// The rule is Douglas–Peucker with a per-point tolerance: a sample is kept when it lies
// farther than its tolerance from the chord between the kept neighbours, or when its
// scalar (the contour error that colours the tube) differs from the value interpolated
// along that chord by more than `valueTol`. The caller picks the tolerances from the
// camera: a fraction of a pixel for samples on screen, a coarser one off screen.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace cl::gui::view3d {

// Reused work space: decimating again with the same object allocates nothing once it
// has grown to the largest input seen.
struct DecimateScratch {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> stack;
};

// xyz: n points, x y z interleaved. invTol: n values, 1 / (geometric tolerance) of each
// point (0 = never keep for geometry). value: n scalars or nullptr; invValueTol: 1 /
// scalar tolerance (0 = ignore the scalar). `keep` receives the kept indices in
// increasing order; the first and the last point are always kept, and so is every
// `blockSize`-th point (blocks bound the work of one split on adversarial input).
void decimatePolyline(const double* xyz, const float* invTol, const double* value,
                      double invValueTol, std::size_t n, std::vector<std::uint32_t>& keep,
                      DecimateScratch& scratch, std::size_t blockSize = std::size_t{1} << 15);

}  // namespace cl::gui::view3d
