// The first tests of the engine: the analytic laws of seed 001 section II.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "sim_fixtures.h"

using namespace cl;

namespace {

// Mean over the samples of [from, to) of a trace column.
double meanOf(const std::vector<double>& v, std::size_t from, std::size_t to) {
  double s = 0;
  for (std::size_t k = from; k < to; ++k) s += v[k];
  return s / static_cast<double>(to - from);
}

}  // namespace

// seed 001 eq 2: the following error of a type-1 axis under P control is f / K_v,
// K_v = kp * K. With the ZOH plant the discrete loop keeps the DC velocity gain, so the
// steady error is exact; 0.5 % is the issue's tolerance.
TEST(AnalyticLaws, Eq2FollowingErrorIsFeedOverVelocityGain) {
  const double f = 40.0, kp = 5.0, K = 10.0;
  auto ls = test::scenario(R"({"type": "line", "from": [0, 0], "to": [200, 0]})", f,
                           test::type1Axes(0.045, K, 0.065, 11.5, kp));
  SimResult r = simulate(ls.scenario, *ls.path);
  const auto& ex = r.trace.err[0];
  double ess = ex[ex.size() - 100];
  EXPECT_NEAR(ess, f / (kp * K), 0.005 * f / (kp * K));
}

// seed 001 eq 1: mismatched velocity gains on a straight line give a steady contour
// error (f_x f_y / f)(K_y - K_x)/(K_x K_y). With SPEC's sign (eps = e . n, n the left
// normal) the error is (f_x f_y / f)(K_x - K_y)/(K_x K_y): the opposite sign of the
// paper's printed form, same magnitude.
TEST(AnalyticLaws, Eq1MismatchedGainsOnALine) {
  const double f = 44.0, kp = 5.0, Kx = 10.0, Ky = 11.5;
  const double ang = 30.0 * std::numbers::pi / 180.0;
  const double L = 150.0;
  std::string path = R"({"type": "line", "from": [0, 0], "to": [)" + std::to_string(L * std::cos(ang)) + ", " +
                     std::to_string(L * std::sin(ang)) + "]}";
  auto ls = test::scenario(path, f, test::type1Axes(0.045, Kx, 0.065, Ky, kp));
  SimResult r = simulate(ls.scenario, *ls.path);
  const double fx = f * std::cos(ang), fy = f * std::sin(ang);
  const double kvx = kp * Kx, kvy = kp * Ky;
  const double expected = (fx * fy / f) * (kvx - kvy) / (kvx * kvy);
  const auto& e = r.trace.epsRealSigned;
  double steady = meanOf(e, e.size() - 600, e.size() - 500);
  EXPECT_NEAR(steady, expected, 0.005 * std::fabs(expected)) << "expected " << expected;
  EXPECT_LT(expected, 0.0);  // x is faster: the tool runs left of the path
}

// seed 001 eq 6 in our plant's form: a constant load d (in input units, here the
// type-1 Coulomb friction D_f sgn(v)) on each axis under P control gives the steady
// contour error (d_y f_x - d_x f_y) / (kp f). The paper's denominator carries
// tau (1 - exp(-T/tau)) from its discrete disturbance injection; ours enters at the
// plant input, where that factor is 1 (docs/plants.md).
TEST(AnalyticLaws, Eq6SteadyErrorFromDisturbance) {
  const double f = 30.0, kp = 5.0, K = 10.0, dx = 0.2, dy = 0.5;
  const double ang = 45.0 * std::numbers::pi / 180.0;
  std::string path = R"({"type": "line", "from": [0, 0], "to": [100, 100]})";
  auto ls = test::scenario(path, f, test::type1Axes(0.045, K, 0.045, K, kp, dx, dy));
  SimResult r = simulate(ls.scenario, *ls.path);
  const double fx = f * std::cos(ang), fy = f * std::sin(ang);
  const double expected = (dy * fx - dx * fy) / (kp * f);
  const auto& e = r.trace.epsRealSigned;
  double steady = meanOf(e, e.size() - 600, e.size() - 500);
  EXPECT_NEAR(steady, expected, 0.005 * std::fabs(expected)) << "expected " << expected;
}

namespace {

// |H(e^{jwT})| of the sampled loop: ZOH type-1 plant K/(s(tau s + 1)) with P gain kp,
// u_k = kp (r_k - x_k). Exact for our discretisation.
double discreteGain(double tau, double K, double kp, double T, double w) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  M(0, 1) = 1;
  M(1, 1) = -1 / tau;
  M(1, 2) = K / tau;
  Eigen::Matrix3d E = (M * T).exp();
  Eigen::Matrix2d A = E.topLeftCorner<2, 2>();
  Eigen::Vector2d B = E.topRightCorner<2, 1>();
  // Closed loop: x_{k+1} = (A - B kp c) x_k + B kp r_k,  y = c x, c = [1 0].
  Eigen::RowVector2d c(1, 0);
  Eigen::Matrix2cd Acl = (A - B * kp * c).cast<std::complex<double>>();
  std::complex<double> z = std::exp(std::complex<double>(0, w * T));
  Eigen::Matrix2cd I = Eigen::Matrix2cd::Identity();
  Eigen::Vector2cd Bc = (B * kp).cast<std::complex<double>>();
  std::complex<double> H = (c.cast<std::complex<double>>() * (z * I - Acl).inverse() * Bc)(0);
  return std::abs(H);
}

}  // namespace

// seed 001 eq 8 (Poo): identical second-order axes on a circle have the steady radial
// error R (1 - 1/sqrt(1 + (2 xi w/wn)^2 - 2 (w/wn)^2 + (w/wn)^4)). Our loop is sampled
// (T = 1 ms), so the simulated radius follows the discrete loop's gain exactly
// (checked to 1e-6 relative) and eq 8 only to O(w T) + O((wn T)^2): the tolerance
// is 2 % of the error plus the difference between the two gains.
TEST(AnalyticLaws, Eq8RadialErrorOfIdenticalAxesOnACircle) {
  const double tau = 0.045, K = 10.0, kp = 5.0, T = 0.001, R = 10.0;
  const double kv = kp * K;
  const double wn = std::sqrt(kv / tau), xi = 1.0 / (2.0 * std::sqrt(kv * tau));
  // xi = 1/3 here, so below w/wn = sqrt(2 (1 - 2 xi^2)) the tool runs outside the circle
  // (negative radial error), above it inside; both sides are covered.
  for (double ratio : {0.05, 0.1, 0.2, 0.4, 0.7, 1.5}) {
    const double w = ratio * wn, f = w * R;
    // At least 2 s of motion so the transient has decayed below 1e-8 of its size.
    const int turns = 1 + static_cast<int>(std::ceil(w * 2.0 / (2 * std::numbers::pi)));
    std::string path = R"({"type": "circle", "center": [0, 0], "radius": 10, "start_deg": 0, "ccw": true, "turns": )" +
                       std::to_string(turns) + "}";
    auto ls = test::scenario(path, f, test::type1Axes(tau, K, tau, K, kp));
    SimResult r = simulate(ls.scenario, *ls.path);
    // Radial error R - |tool| over the last full turn, in steady state (transients
    // decay as exp(-xi wn t); the reference stops at the end, so the last sample is left out).
    std::vector<double> radial(r.trace.size());
    for (std::size_t k = 0; k < radial.size(); ++k)
      radial[k] = R - std::hypot(r.trace.pos[0][k], r.trace.pos[1][k]);
    std::size_t perTurn = static_cast<std::size_t>(2 * std::numbers::pi / w / T);
    double sim = meanOf(radial, radial.size() - 1 - perTurn, radial.size() - 1);
    const double q = ratio;
    const double eq8 = R * (1 - 1 / std::sqrt(1 + std::pow(2 * xi * q, 2) - 2 * q * q + std::pow(q, 4)));
    const double disc = R * (1 - discreteGain(tau, K, kp, T, w));
    EXPECT_NEAR(sim, disc, 1e-6 * R) << "w/wn = " << ratio;
    EXPECT_NEAR(sim, eq8, 0.02 * std::fabs(eq8) + std::fabs(disc - eq8)) << "w/wn = " << ratio;
    EXPECT_NEAR(disc, eq8, 0.05 * std::fabs(eq8) + 1e-4) << "sampling effect too large at w/wn = " << ratio;
  }
}
