// Bracketed root finding for event location inside one sub-step (zero velocity,
// breakaway). Illinois variant of regula falsi: superlinear on smooth functions,
// never leaves the bracket, with a bisection step whenever the bracket fails to
// halve, so it always terminates.
#pragma once

#include <cmath>

namespace cl::plant {

// Needs fa and fb of opposite signs (or one of them zero). Returns t in [a, b] with
// f(t) == 0 or the bracket narrower than tol.
template <class F>
double findRoot(F&& f, double a, double b, double fa, double fb, double tol) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  int side = 0;
  double width = b - a;
  for (int it = 0; it < 200 && b - a > tol; ++it) {
    double c = (fa * b - fb * a) / (fa - fb);
    if (!(c > a && c < b) || (it % 4 == 3 && b - a > 0.5 * width)) c = 0.5 * (a + b);
    if (it % 4 == 3) width = b - a;
    const double fc = f(c);
    if (fc == 0.0) return c;
    if ((fc > 0) == (fb > 0)) {
      b = c;
      fb = fc;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = c;
      fa = fc;
      if (side == +1) fb *= 0.5;
      side = +1;
    }
  }
  return 0.5 * (a + b);
}

inline int signOf(double x) { return (x > 0) - (x < 0); }

}  // namespace cl::plant
