// Measured frequency response (core/frequency/measure.h): PRBS and chirp excitations
// run on the simulator's own nonlinear axis; on a linear plant the estimate matches
// the exact discrete loop of loop.h within 1 % and 1 degree (the brief's bound; the
// periodic excitations make it exact to rounding), and friction shows in the coherence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "frequency/loop.h"
#include "frequency/measure.h"
#include "io/scenario_io.h"

using namespace cl;
using cplx = std::complex<double>;

namespace {

Scenario scenario(const std::string& xPlant, const std::string& xCtrl) {
  const std::string text = R"({"name": "m", "sampling_time_s": 0.001,
    "path": {"type": "line", "from": [0, 0], "to": [10, 10]}, "feed": {"rate_mm_s": 20},
    "axes": {"x": {"plant": )" + xPlant + R"(, "controller": )" + xCtrl + R"(},
             "y": {"plant": {"type": "type1"}, "controller": {"type": "p", "kp": 5}}}})";
  return io::readScenarioText(text).scenario;
}

const char* kLinearPlant = R"({"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10, "current_lag_s": 0.002})";
const char* kPid = R"({"type": "pid", "kp": 5, "ki": 10, "kd": 0.1, "derivative_filter_s": 0.002})";

struct Worst {
  double mag = 0, deg = 0;
  int bins = 0;
};

Worst compare(const freq::LoopResponse& r, const freq::LoopModel& m, double fLo, double fHi) {
  Worst w;
  const double pmax = *std::max_element(r.power.begin(), r.power.end());
  for (std::size_t k = 0; k < r.fHz.size(); ++k) {
    if (r.fHz[k] < fLo || r.fHz[k] > fHi || r.power[k] < 1e-4 * pmax) continue;
    const cplx e = m.open(2 * std::numbers::pi * r.fHz[k]);
    w.mag = std::max(w.mag, std::abs(std::abs(r.L[k]) / std::abs(e) - 1.0));
    w.deg = std::max(w.deg, std::abs(std::arg(r.L[k] / e)) * 180.0 / std::numbers::pi);
    ++w.bins;
  }
  return w;
}

}  // namespace

TEST(MeasuredResponse, PrbsIsMaximumLength) {
  for (int n = 3; n <= 16; ++n) {
    const std::vector<double> w = freq::prbsExcitation(n, 1, 1.0);
    const std::size_t len = w.size();
    ASSERT_EQ(len, (std::size_t{1} << n) - 1);
    // 2^(n-1) ones, and the circular autocorrelation is -1 at every nonzero lag.
    EXPECT_EQ(std::count(w.begin(), w.end(), 1.0), 1 << (n - 1)) << "order " << n;
    if (n <= 10) {
      for (std::size_t lag = 1; lag < len; lag += 1 + len / 37) {
        double acc = 0;
        for (std::size_t i = 0; i < len; ++i) acc += w[i] * w[(i + lag) % len];
        EXPECT_EQ(acc, -1.0) << "order " << n << " lag " << lag;
      }
    }
  }
}

TEST(MeasuredResponse, PrbsOnALinearAxisMatchesTheExactLoop) {
  const Scenario s = scenario(kLinearPlant, kPid);
  const freq::LoopModel m = freq::loopModel(s, 0);
  const int order = 11;
  const std::size_t len = (std::size_t{1} << order) - 1;
  const auto rec = freq::runExcitedAxis(s, 0, freq::prbsExcitation(order, 6, 0.5));
  freq::WelchOptions opt;
  opt.segment = len;
  opt.skip = 2 * len;
  const freq::LoopResponse r = freq::estimateLoop(rec.w, rec.uc, rec.u, s.T(), opt);
  const Worst w = compare(r, m, 0.0, 500.0);
  EXPECT_GT(w.bins, 1000);
  EXPECT_LT(w.mag, 0.01);
  EXPECT_LT(w.deg, 1.0);
  for (double c : r.coherence) EXPECT_GT(c, 0.999);
  // T = 1 - S agrees with the exact closed loop, too.
  const double f = r.fHz[40];
  EXPECT_NEAR(std::abs(r.Tc[40] - m.closed(2 * std::numbers::pi * f)), 0.0, 0.01 * std::abs(m.closed(2 * std::numbers::pi * f)));
  std::printf("PRBS: %d bins, worst |L| error %.2e, phase %.2e deg\n", w.bins, w.mag, w.deg);
}

TEST(MeasuredResponse, ChirpOnALinearAxisMatchesTheExactLoop) {
  const Scenario s = scenario(kLinearPlant, kPid);
  const freq::LoopModel m = freq::loopModel(s, 0);
  const std::size_t n = 4096;
  const auto rec = freq::runExcitedAxis(s, 0, freq::chirpExcitation(n, 5, s.T(), 0.5, 200.0, 0.5));
  freq::WelchOptions opt;
  opt.segment = n;
  opt.skip = 2 * n;
  const freq::LoopResponse r = freq::estimateLoop(rec.w, rec.uc, rec.u, s.T(), opt);
  const Worst w = compare(r, m, 1.0, 150.0);
  EXPECT_GT(w.bins, 400);
  EXPECT_LT(w.mag, 0.01);
  EXPECT_LT(w.deg, 1.0);
  std::printf("chirp: %d bins, worst |L| error %.2e, phase %.2e deg\n", w.bins, w.mag, w.deg);
}

TEST(MeasuredResponse, FrictionLowersTheCoherence) {
  // Coulomb friction comparable to the excitation: the axis sticks part of the time and
  // the response is no longer linear. A periodic excitation repeats its (distorted)
  // response exactly, so the segments here are different stretches of one long PRBS
  // (Hann, half overlap): the distortion is then incoherent with the input and the
  // coherence drops, while on the linear plant it stays at 1.
  auto meanCoherence = [](const std::string& plant) {
    const Scenario s = scenario(plant, kPid);
    const auto rec = freq::runExcitedAxis(s, 0, freq::prbsExcitation(15, 1, 1.0));
    freq::WelchOptions opt;
    opt.segment = 1024;
    opt.overlap = 512;
    opt.skip = 2048;
    opt.hann = true;
    const freq::LoopResponse r = freq::estimateLoop(rec.w, rec.uc, rec.u, s.T(), opt);
    return std::accumulate(r.coherence.begin(), r.coherence.end(), 0.0) / static_cast<double>(r.coherence.size());
  };
  const double linear = meanCoherence(R"({"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10})");
  const double friction =
      meanCoherence(R"({"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10, "coulomb": 0.4, "static": 0.2})");
  std::printf("mean coherence: linear %.4f, with friction %.4f\n", linear, friction);
  EXPECT_GT(linear, 0.99);
  EXPECT_LT(friction, linear - 0.02);
}

TEST(MeasuredResponse, EstimatorRecoversAKnownFilterFromNoise) {
  // The estimator alone, on sample vectors: y_k = 0.5 x_k + 0.3 x_{k-1} - 0.2 x_{k-3}
  // driven by pseudo-random noise, Hann windows with half overlap.
  std::vector<double> x(1 << 16), y(x.size());
  std::uint64_t st = 12345;
  for (double& v : x) {
    st = st * 6364136223846793005ULL + 1442695040888963407ULL;
    v = static_cast<double>(st >> 11) / 9007199254740992.0 - 0.5;
  }
  for (std::size_t k = 0; k < x.size(); ++k)
    y[k] = 0.5 * x[k] + (k >= 1 ? 0.3 * x[k - 1] : 0.0) - (k >= 3 ? 0.2 * x[k - 3] : 0.0);
  freq::WelchOptions opt;
  opt.segment = 512;
  opt.overlap = 256;
  opt.hann = true;
  const double T = 1e-3;
  const freq::Response r = freq::estimateTransfer(x, y, T, opt);
  for (std::size_t k = 0; k < r.fHz.size(); k += 7) {
    const cplx z = std::polar(1.0, 2 * std::numbers::pi * r.fHz[k] * T);
    const cplx h = 0.5 + 0.3 / z - 0.2 / (z * z * z);
    EXPECT_NEAR(std::abs(r.H[k] - h), 0.0, 0.02) << r.fHz[k];
    EXPECT_GT(r.coherence[k], 0.98);
  }
}

TEST(MeasuredResponse, RecordedSetpointExcitationGivesTheClosedLoopAndThePlant) {
  // A capture whose commanded position carries a PRBS (a machine's own measurement):
  // an integrating plant y_k = y_{k-1} + b u_{k-1} under u = k (r - y) with k b = 1 - a
  // closes to y_k = a y_{k-1} + (1 - a) r_{k-1}. With a periodic excitation, whole
  // periods and a rectangular window the estimates are exact at every bin:
  // T(z) = (1 - a) z^-1 / (1 - a z^-1) and, from the same recording by the indirect
  // method, G(z) = b z^-1 / (1 - z^-1). The recording sits at 120 mm (detrended).
  const double T = 1e-3, a = 0.9, b = 0.05, k = (1 - a) / b;
  const std::vector<double> w = freq::prbsExcitation(9, 5, 0.2);
  const std::size_t n = w.size(), period = 511;
  std::vector<double> r(n), y(n), u(n);
  double yk = 0;
  for (std::size_t i = 0; i < n; ++i) {
    r[i] = 120.0 + w[i];
    y[i] = 120.0 + yk;
    u[i] = k * (w[i] - yk);
    yk = yk + b * u[i];  // the next sample
  }
  freq::WelchOptions opt;
  opt.segment = period;
  opt.skip = period;
  const freq::RecordedResponse m = freq::estimateRecorded(r, y, &u, T, opt);
  ASSERT_EQ(m.G.size(), m.fHz.size());
  double worstT = 0, worstG = 0;
  for (std::size_t i = 0; i < m.fHz.size(); ++i) {
    const std::complex<double> z = std::polar(1.0, 2 * std::numbers::pi * m.fHz[i] * T), zi = 1.0 / z;
    const std::complex<double> Te = (1 - a) * zi / (1.0 - a * zi), Ge = b * zi / (1.0 - zi);
    worstT = std::max(worstT, std::abs(m.T[i] / Te - 1.0));
    worstG = std::max(worstG, std::abs(m.G[i] / Ge - 1.0));
    EXPECT_NEAR(m.coherence[i], 1.0, 1e-9);
  }
  EXPECT_LT(worstT, 1e-9);
  EXPECT_LT(worstG, 1e-9);
  // Without the drive input only T.
  EXPECT_TRUE(freq::estimateRecorded(r, y, nullptr, T, opt).G.empty());
}
