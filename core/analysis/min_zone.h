// The minimum-zone circle (ISO 230-4 / ISO 12181 "MZC"): the pair of concentric
// circles of least radial separation that enclose every point.
//
// Method (docs/ballbar.md): about a centre c the radii are r_i = |p_i - c|; moving
// the centre by d changes them to r_i - u_i . d + O(|d|^2 / r) (u_i the unit vector
// from c to p_i). The best zone of the linearised problem is a discrete Chebyshev
// (minimax) fit of r_i by a + d_x cos(phi_i) + d_y sin(phi_i); {1, cos, sin} is a
// Haar system on the circle, so the fit is characterised by 4 points of alternating
// sign in angular order (outer, inner, outer, inner) and found exactly by the
// Stiefel/Remez exchange, which raises the levelled deviation at every step. The
// centre is moved by d and the fit repeated until d vanishes; the final centre then
// satisfies the alternation (crossing) criterion of the exact problem.
#pragma once

#include <cstddef>

namespace cl::analysis {

struct MinZoneCircle {
  double cx = 0, cy = 0;
  double rIn = 0, rOut = 0;  // inner and outer radius, mm
  double width() const { return rOut - rIn; }
  std::size_t support[4] = {0, 0, 0, 0};  // the alternating points (outer, inner, outer, inner order by angle)
  int iterations = 0;
  bool ok = false;  // false for fewer than 4 points or degenerate data
};

// (cx0, cy0): a starting centre (the least-squares centre is a good one).
MinZoneCircle minZoneCircle(const double* x, const double* y, std::size_t n, double cx0, double cy0);

}  // namespace cl::analysis
