// The two-direction analysis on radial deviations built in closed form: each
// diagnosed term is recovered from its own shape, the figures G, G(b), H, F follow
// from the construction, and a shape the model does not know is called a poor fit.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "analysis/ballbar.h"

using namespace cl::analysis;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double R = 50, V = 5;  // mm, mm/s

double sgn(double v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

// dr(theta, direction) in mm -> samples on the circle about (cx, cy).
struct Synth {
  double cx = 10, cy = -4;
  std::vector<double> p[2], q[2];
  BallbarReport run(const std::function<double(double, int, double, double)>& dr, int n = 36000) {
    std::vector<BallbarRunInput> in;
    for (int r = 0; r < 2; ++r) {
      const int d = r == 0 ? 1 : -1;
      p[r].clear();
      q[r].clear();
      for (int k = 0; k < n; ++k) {
        const double t = d * 2 * kPi * (k + 0.5) / n;  // in the direction of travel
        const double x = cx + R * std::cos(t), y = cy + R * std::sin(t);
        const double rad = R + dr(t, d, x, y);
        p[r].push_back(cx + rad * std::cos(t));
        q[r].push_back(cy + rad * std::sin(t));
      }
      in.push_back({d, p[r].data(), q[r].data(), p[r].size()});
    }
    BallbarSettings st;
    st.feed = V;
    return analyseBallbar(Circle2{cx, cy, R}, in, st);
  }
};

double value(const BallbarReport& r, const std::string& key) {
  const Diagnosis* d = r.find(key);
  EXPECT_NE(d, nullptr) << key;
  return d ? d->value : NAN;
}

// Every diagnosis except those named reads (near) zero.
void othersZero(const BallbarReport& r, const std::vector<std::string>& except) {
  for (const Diagnosis& d : r.diagnostics) {
    bool skip = d.key.find("period") != std::string::npos;
    for (const auto& e : except) skip = skip || d.key == e;
    if (skip) continue;
    const double tol = d.unit == "ms" ? 0.005 : (d.unit == "um" ? 0.02 : 0.5);
    EXPECT_NEAR(d.value, 0.0, tol) << d.key;
  }
}

}  // namespace

TEST(BallbarDiagnosis, ServoMismatchIsTheReversingEllipse) {
  // X lags Y by dtau: dr = (v dtau / 2) sin 2theta counter-clockwise, the opposite
  // clockwise (docs/ballbar.md).
  const double dtau = 0.0025, A = V * dtau / 2;
  Synth s;
  BallbarReport r = s.run([&](double t, int d, double, double) { return d * A * std::sin(2 * t); });
  EXPECT_NEAR(value(r, "servo_mismatch_ms"), 2.5, 1e-6);
  othersZero(r, {"servo_mismatch_ms"});
  EXPECT_NEAR(r.runs[0].data.fig.circularDeviation, 2 * A, 1e-8);
  EXPECT_NEAR(r.runs[0].data.fig.radialDevMax, A, 1e-8);
  EXPECT_NEAR(r.runs[1].data.fig.radialDevMin, -A, 1e-8);
  EXPECT_NEAR(r.Gb, 2 * A, 1e-8);
  EXPECT_NEAR(r.H, 2 * A, 2 * A * 1e-4);  // 0.1 deg bins at the peaks of sin 2theta
  EXPECT_NEAR(r.find("servo_mismatch_ms")->shareOfG, 1.0, 1e-6);
  EXPECT_FALSE(r.fit.poor);
}

TEST(BallbarDiagnosis, SquarenessAndScaleDoNotReverse) {
  // x_act = x + alpha y -> dr = (alpha R / 2) sin 2theta; y scaled by s_y -> dr = R s_y sin^2 theta.
  const double alpha = 30e-6, sy = 40e-6;
  Synth s;
  BallbarReport r = s.run([&](double t, int, double, double) {
    return alpha * R / 2 * std::sin(2 * t) + R * sy * std::sin(t) * std::sin(t);
  });
  EXPECT_NEAR(value(r, "squareness_um_per_m"), 30, 1e-6);
  EXPECT_NEAR(value(r, "scale_mismatch_ppm"), -40, 1e-6);  // s_x - s_y
  EXPECT_NEAR(value(r, "radius_error_um"), 1000 * R * sy / 2, 1e-6);
  othersZero(r, {"squareness_um_per_m", "scale_mismatch_ppm", "radius_error_um"});
  EXPECT_NEAR(r.H, 0.0, 1e-9);
}

TEST(BallbarDiagnosis, BacklashIsAStepAtTheReversalsOfItsAxis) {
  // The table trails by b/2 against the motion: X steps at 0 and 180 deg, Y at 90 and
  // 270. After a reversal the drive crosses the gap first (table standing), so the
  // step runs as R (1 - cos phi) - b/2 over the angle phi travelled since.
  const double bx = 0.006, by = 0.003;
  auto step = [](double phi, double b) { return std::min(1.0, R * (1 - std::cos(phi)) / b) - 0.5; };
  Synth s;
  BallbarReport r = s.run([&](double t, int d, double, double) {
    double a = std::fmod(t + 4 * kPi, 2 * kPi);
    const double t0 = d > 0 ? a : 2 * kPi - a;
    const double t90 = d > 0 ? a - kPi / 2 : 2.5 * kPi - a;
    const double phiX = std::fmod(t0, kPi), phiY = std::fmod(t90 + 2 * kPi, kPi);
    return bx * d * sgn(std::sin(t)) * std::cos(t) * step(phiX, bx) -
           by * d * sgn(std::cos(t)) * std::sin(t) * step(phiY, by);
  });
  EXPECT_NEAR(value(r, "backlash_x_um"), 6, 0.01);
  EXPECT_NEAR(value(r, "backlash_y_um"), 3, 0.01);
  othersZero(r, {"backlash_x_um", "backlash_y_um"});
}

TEST(BallbarDiagnosis, CyclicErrorFindsAmplitudeAndPeriod) {
  const double A = 0.0015, L = 4.0;
  Synth s;
  s.cx = 0;  // the error follows the absolute x
  BallbarReport r = s.run([&](double t, int, double x, double) {
    return A * std::sin(2 * kPi * x / L + 0.3) * std::cos(t);
  });
  EXPECT_NEAR(value(r, "cyclic_x_um"), 1.5, 0.03);
  EXPECT_NEAR(value(r, "cyclic_x_period_mm"), 4.0, 0.01);
  EXPECT_NEAR(value(r, "cyclic_y_um"), 0.0, 0.05);
}

TEST(BallbarDiagnosis, ReversalSpikeHeight) {
  // An outward bump of 2 um decaying over 1 deg after each X reversal.
  const double h = 0.002;
  Synth s;
  BallbarReport r = s.run([&](double t, int d, double, double) {
    double a = std::fmod(t + 4 * kPi, 2 * kPi);
    double out = 0;
    for (double rev : {0.0, kPi, 2 * kPi}) {
      const double since = d > 0 ? a - rev : rev - a;
      if (since >= 0 && since < 5 * kPi / 180) out += h * std::exp(-since / (kPi / 180));
    }
    return out;
  });
  EXPECT_NEAR(value(r, "reversal_spike_x_um"), 2.0, 0.2);
  EXPECT_LT(std::fabs(value(r, "reversal_spike_y_um")), 0.2);
}

TEST(BallbarDiagnosis, AShapeOutsideTheModelIsAPoorFit) {
  Synth s;
  BallbarReport r = s.run([&](double t, int, double, double) { return 0.005 * std::cos(3 * t); });
  EXPECT_TRUE(r.fit.poor);
  EXPECT_FALSE(r.fit.note.empty());
  // cos 3theta is orthogonal to every smooth term; only the cyclic search (periods
  // of the binned residual) can take a little of it.
  EXPECT_LE(r.fit.residualRmsUm, 5 / std::sqrt(2.0) + 1e-6);
  EXPECT_GT(r.fit.residualRmsUm, 0.85 * 5 / std::sqrt(2.0));
}

TEST(BallbarDiagnosis, BadInput) {
  std::vector<double> p(100, 1.0), q(100, 0.0);
  std::vector<BallbarRunInput> in = {{1, p.data(), q.data(), p.size()}};
  EXPECT_THROW(analyseBallbar(Circle2{0, 0, 0}, in, {}), std::invalid_argument);
  EXPECT_THROW(analyseBallbar(Circle2{0, 0, 1}, {}, {}), std::invalid_argument);
}
