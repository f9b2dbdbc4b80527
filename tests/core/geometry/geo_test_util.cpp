#include "geo_test_util.h"

#include <algorithm>
#include <cmath>

namespace cl::geo::test {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::unique_ptr<Curve> nurbsCircle(const Vec3& c, double r) {
  std::vector<Vec3> pts = {{r, 0, 0}, {r, r, 0}, {0, r, 0}, {-r, r, 0}, {-r, 0, 0},
                           {-r, -r, 0}, {0, -r, 0}, {r, -r, 0}, {r, 0, 0}};
  for (Vec3& p : pts) p += c;
  double s = std::sqrt(0.5);
  std::vector<double> w = {1, s, 1, s, 1, s, 1, s, 1};
  std::vector<double> k = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
  return makeNurbs(2, pts, w, k);
}

std::vector<NamedCurve> curveZoo() {
  std::vector<NamedCurve> z;
  auto add = [&](std::string n, std::unique_ptr<Curve> c) { z.push_back({std::move(n), std::move(c)}); };
  add("line3d", makeLine({1, -2, 0.5}, {11, 6, -3}));
  ArcSpec arc;
  arc.center = {2, 1, 0};
  arc.radius = 8;
  arc.start = 0.3;
  arc.sweep = -2.0;  // clockwise
  add("arc_cw", makeArc(arc));
  ArcSpec circ;
  circ.center = {-1, 4, 0};
  circ.radius = 5;
  circ.start = 1.0;
  circ.sweep = 2 * 2 * kPi;  // two turns
  add("circle_2turns", makeArc(circ));
  ArcSpec tilt;  // G18-like plane, tilted a little more
  tilt.center = {0, 0, 3};
  tilt.e1 = Vec3(0, 0, 1);
  tilt.e2 = Vec3(1, 0, 0);
  tilt.radius = 4;
  tilt.start = -0.5;
  tilt.sweep = 4.0;
  add("arc_zx", makeArc(tilt));
  ArcSpec hel;
  hel.center = {0, 0, 0};
  hel.radius = 10;
  hel.sweep = 2 * kPi * 20;  // 20 turns
  hel.rise = 20 * 0.8;       // pitch 0.8 mm
  add("helix_20turns", makeArc(hel));
  // LinuxCNC's spiral arcs: radius linear in the angle about the programmed centre.
  ArcSpec sp;
  sp.center = {2, 1, 0};
  sp.radius = 10.0;
  sp.endRadius = 10.02;  // 0.2 %: what LinuxCNC accepts within 0.0283 mm
  sp.start = 0.3;
  sp.sweep = 1.5 * kPi;
  add("spiral_growing", makeArc(sp));
  ArcSpec sp2;
  sp2.center = {0, 0, 1};
  sp2.radius = 6.0;
  sp2.endRadius = 2.0;  // strongly shrinking, clockwise, three turns, with a rise
  sp2.start = -1.0;
  sp2.sweep = -6.0 * kPi;
  sp2.rise = 4.0;
  add("spiral_helix_3turns", makeArc(sp2));
  add("parabola_seed002", makeParabola(1.0 / 15.0, 15, -15, 0, 30));
  add("parabola_reversed", makeParabola(-0.4, 2, 1, 6, -3));
  add("involute_3turns", makeInvolute({1, 2, 0}, 5, 0, 6 * kPi, 0.4));
  add("involute_inwards", makeInvolute({0, 0, 0}, 2, 4 * kPi, 0.5 * kPi));
  add("bezier_seed002_closed", makeBezier({{0, 0, 0}, {50, -200, 0}, {150, 200, 0}, {0, 0, 0}}));
  add("bezier3d_deg5", makeBezier({{0, 0, 0}, {3, 5, 1}, {8, -2, 4}, {12, 6, -2}, {15, 1, 0}, {20, 4, 3}}));
  std::vector<Vec3> wiggle;
  for (int i = 0; i < 12; ++i) wiggle.emplace_back(i * 2.0, (i % 2 ? 3.0 : -3.0) * (1 + 0.1 * i), 0.0);
  add("bezier_deg11", makeBezier(wiggle));
  std::vector<Vec3> bp;
  for (int i = 0; i < 10; ++i) bp.emplace_back(3.0 * std::cos(0.9 * i) * (1 + 0.2 * i), 3.0 * std::sin(0.9 * i) * (1 + 0.2 * i), 0.0);
  add("bspline_cubic", makeBSpline(3, bp));
  std::vector<double> unif;
  for (int i = 0; i < 14; ++i) unif.push_back(i);  // 10 points, degree 3: unclamped uniform
  add("bspline_unclamped", makeBSpline(3, bp, unif));
  add("bspline_c0_corner", makeBSpline(2, {{0, 0, 0}, {2, 3, 0}, {4, 0, 0}, {6, 3, 0}, {8, 0, 0}},
                                       {0, 0, 0, 1, 1, 2, 2, 2}));
  add("nurbs_circle", nurbsCircle({3, -2, 0}, 7));
  std::vector<Vec3> np;
  std::vector<double> nw;
  for (int i = 0; i < 8; ++i) {
    np.emplace_back(i * 1.5, std::sin(i * 1.3) * 4, std::cos(i * 0.7) * 2);
    nw.push_back(0.5 + 0.3 * (i % 3));
  }
  add("nurbs3d", makeNurbs(3, np, nw, {}));
  add("polyline_zigzag", makePolyline({{0, 0, 0}, {4, 3, 0}, {8, 0, 0}, {8, 6, 0}, {2, 6, 0}, {6, 2, 0}}));
  std::vector<std::unique_ptr<Curve>> parts;
  parts.push_back(makeLine({0, 0, 0}, {10, 0, 0}));
  ArcSpec ca;
  ca.center = {10, 5, 0};
  ca.radius = 5;
  ca.start = -kPi / 2;
  ca.sweep = kPi;
  parts.push_back(makeArc(ca));
  parts.push_back(makeBezier({{10, 10, 0}, {5, 14, 0}, {0, 6, 0}, {-4, 10, 0}}));
  parts.push_back(makePolyline({{-4, 10, 0}, {-4, 2, 0}, {0, 0, 0}}));
  add("composite_closed", makeComposite(std::move(parts)));
  return z;
}

BruteForce::BruteForce(const Curve& c, double step) : c_(c) {
  double L = c.length();
  std::size_t n = static_cast<std::size_t>(std::clamp(L / step, 20000.0, 400000.0));
  // Uniform in arc length (paramAt), so the spacing is known in mm; corners are
  // added so that a nearest corner is sampled exactly.
  for (std::size_t i = 0; i <= n; ++i) us_.push_back(i == n ? c.u1() : c.paramAt(L * static_cast<double>(i) / n));
  for (double k : c.corners()) us_.push_back(k);
  std::sort(us_.begin(), us_.end());
  for (std::size_t i = 0; i < us_.size(); ++i) {
    pts_.push_back(c.point(us_[i]));
    if (i) hmax_ = std::max(hmax_, (pts_[i] - pts_[i - 1]).norm());
  }
}

Nearest BruteForce::operator()(const Vec3& q) const {
  std::vector<double> d(us_.size());
  double dmin = 1e300;
  for (std::size_t i = 0; i < us_.size(); ++i) {
    d[i] = (pts_[i] - q).norm();
    dmin = std::min(dmin, d[i]);
  }
  Nearest best{us_[0], pts_[0], d[0]};
  auto f = [&](double u) { return (c_.point(u) - q).norm(); };
  for (std::size_t i = 0; i < us_.size(); ++i) {
    bool localMin = (i == 0 || d[i] <= d[i - 1]) && (i + 1 == us_.size() || d[i] <= d[i + 1]);
    if (!localMin || d[i] > dmin + 2 * hmax_) continue;
    double a = us_[i == 0 ? 0 : i - 1], b = us_[i + 1 == us_.size() ? i : i + 1];
    const double g = (std::sqrt(5.0) - 1) / 2;
    double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = f(x1), f2 = f(x2);
    for (int it = 0; it < 200 && b - a > 1e-15 * (1 + std::fabs(a)); ++it) {
      if (f1 < f2) {
        b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = f(x1);
      } else {
        a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = f(x2);
      }
    }
    for (double u : {us_[i], 0.5 * (a + b)}) {
      double du = f(u);
      if (du < best.distance) best = {u, c_.point(u), du};
    }
  }
  return best;
}

Nearest bruteNearest(const Curve& c, const Vec3& q, double step) { return BruteForce(c, step)(q); }

double adaptiveIntegral(const std::function<double(double)>& f, double a, double b, double tol) {
  static const double xk[8] = {0.991455371120812639, 0.949107912342758525, 0.864864423359769073,
                               0.741531185599394440, 0.586087235467691130, 0.405845151377397167,
                               0.207784955007898468, 0.0};
  static const double wk[8] = {0.022935322010529225, 0.063092092629978553, 0.104790010322250184,
                               0.140653259715525919, 0.169004726639267903, 0.190350578064785410,
                               0.204432940075298892, 0.209482141084727828};
  static const double wg[4] = {0.129484966168869693, 0.279705391489276668, 0.381830050505118945,
                               0.417959183673469388};
  std::function<double(double, double, double, int)> rec = [&](double lo, double hi, double t, int depth) {
    double m = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
    double k = wk[7] * f(m), gsum = wg[3] * f(m);
    for (int i = 0; i < 7; ++i) {
      double fa = f(m - h * xk[i]), fb = f(m + h * xk[i]);
      k += wk[i] * (fa + fb);
      if (i % 2 == 1) gsum += wg[i / 2] * (fa + fb);
    }
    k *= h;
    gsum *= h;
    if (std::fabs(k - gsum) <= t || depth > 40) return k;
    return rec(lo, m, 0.5 * t, depth + 1) + rec(m, hi, 0.5 * t, depth + 1);
  };
  return rec(a, b, tol, 0);
}

double referenceLength(const Curve& c, double u) {
  std::vector<double> cuts{c.u0()};
  for (double k : c.corners())
    if (k < u) cuts.push_back(k);
  cuts.push_back(u);
  auto speed = [&](double v) {
    Vec3 p, d1, d2;
    c.eval(v, p, d1, d2);
    return d1.norm();
  };
  double s = 0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) s += adaptiveIntegral(speed, cuts[i], cuts[i + 1], 1e-13);
  return s;
}

std::vector<Vec3> queryPoints(const Curve& c, std::mt19937& rng, int nNear, int nFar, double near) {
  std::uniform_real_distribution<double> U(0, 1), S(-1, 1);
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (int i = 0; i <= 200; ++i) {
    Vec3 p = c.point(c.u0() + (c.u1() - c.u0()) * i / 200.0);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Vec3 size = (hi - lo).cwiseMax(Vec3::Constant(1.0));
  bool flat = c.dim() == 2;
  std::vector<Vec3> out;
  for (int i = 0; i < nNear; ++i) {
    Vec3 p = c.point(c.u0() + (c.u1() - c.u0()) * U(rng));
    Vec3 off(S(rng), S(rng), flat && i % 2 ? 0.0 : S(rng));
    out.push_back(p + off * near * U(rng));
  }
  for (int i = 0; i < nFar; ++i) {
    Vec3 r(U(rng), U(rng), U(rng));
    out.push_back(lo - size + 3.0 * r.cwiseProduct(size));
  }
  out.push_back(Vec3(1e4, -2e4, flat ? 0.0 : 5e3));
  return out;
}

}  // namespace cl::geo::test
