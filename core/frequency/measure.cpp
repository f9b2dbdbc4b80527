#include "frequency/measure.h"

#include <algorithm>

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

#include "sim/axis_runtime.h"

namespace cl::freq {

namespace {
using cplx = std::complex<double>;
constexpr double kPi = std::numbers::pi;
}  // namespace

CrossSpectrum crossSpectrum(const std::vector<double>& x, const std::vector<double>& y, double T,
                            const WelchOptions& opt) {
  if (x.size() != y.size()) throw std::invalid_argument("crossSpectrum: x and y differ in length");
  const std::size_t n = opt.segment;
  if (n < 4 || opt.overlap >= n) throw std::invalid_argument("crossSpectrum: bad segment / overlap");
  if (x.size() < opt.skip + n) throw std::invalid_argument("crossSpectrum: fewer samples than one segment");
  const std::size_t hop = n - opt.overlap, half = n / 2;
  CrossSpectrum c;
  c.fHz.resize(half);
  c.sxx.assign(half, 0.0);
  c.syy.assign(half, 0.0);
  c.sxy.assign(half, cplx(0.0));
  for (std::size_t k = 0; k < half; ++k) c.fHz[k] = static_cast<double>(k + 1) / (static_cast<double>(n) * T);
  std::vector<double> win(n, 1.0);
  if (opt.hann)
    for (std::size_t i = 0; i < n; ++i) win[i] = 0.5 - 0.5 * std::cos(2 * kPi * static_cast<double>(i) / static_cast<double>(n));
  Eigen::FFT<double> fft;
  std::vector<double> xs(n), ys(n);
  std::vector<cplx> X, Y;
  for (std::size_t s0 = opt.skip; s0 + n <= x.size(); s0 += hop) {
    for (std::size_t i = 0; i < n; ++i) {
      xs[i] = x[s0 + i] * win[i];
      ys[i] = y[s0 + i] * win[i];
    }
    fft.fwd(X, xs);
    fft.fwd(Y, ys);
    for (std::size_t k = 0; k < half; ++k) {
      const cplx a = X[k + 1], b = Y[k + 1];
      c.sxx[k] += std::norm(a);
      c.syy[k] += std::norm(b);
      c.sxy[k] += std::conj(a) * b;
    }
    ++c.segments;
  }
  return c;
}

Response estimateTransfer(const std::vector<double>& x, const std::vector<double>& y, double T,
                          const WelchOptions& opt) {
  const CrossSpectrum c = crossSpectrum(x, y, T, opt);
  Response r;
  r.fHz = c.fHz;
  const std::size_t m = c.fHz.size();
  r.H.resize(m);
  r.coherence.resize(m);
  r.power = c.sxx;
  for (std::size_t k = 0; k < m; ++k) {
    r.H[k] = c.sxx[k] > 0 ? c.sxy[k] / c.sxx[k] : cplx(0.0);
    const double d = c.sxx[k] * c.syy[k];
    r.coherence[k] = d > 0 ? std::norm(c.sxy[k]) / d : 0.0;
  }
  return r;
}

RecordedResponse estimateRecorded(const std::vector<double>& r, const std::vector<double>& y,
                                  const std::vector<double>* u, double T, const WelchOptions& opt) {
  // Detrended by the mean of each signal: a recording sits at some position, and the
  // DC bin is not used.
  auto centred = [](const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m += x;
    m /= static_cast<double>(std::max<std::size_t>(v.size(), 1));
    std::vector<double> c(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) c[i] = v[i] - m;
    return c;
  };
  // T is the H1 estimate r -> y; G = S_ry / S_ru = T / H1(r -> u).
  const std::vector<double> rc = centred(r);
  const Response ty = estimateTransfer(rc, centred(y), T, opt);
  RecordedResponse out;
  out.fHz = ty.fHz;
  out.T = ty.H;
  out.coherence = ty.coherence;
  out.power = ty.power;
  if (u) {
    const Response tu = estimateTransfer(rc, centred(*u), T, opt);
    out.G.resize(out.fHz.size());
    for (std::size_t k = 0; k < out.G.size(); ++k)
      out.G[k] = std::abs(tu.H[k]) > 0 ? out.T[k] / tu.H[k] : cplx(0.0);
  }
  return out;
}

LoopResponse estimateLoop(const std::vector<double>& w, const std::vector<double>& uc, const std::vector<double>& u,
                          double T, const WelchOptions& opt) {
  const CrossSpectrum cu = crossSpectrum(w, u, T, opt);
  const CrossSpectrum cc = crossSpectrum(w, uc, T, opt);
  LoopResponse r;
  r.fHz = cu.fHz;
  const std::size_t m = r.fHz.size();
  r.L.resize(m);
  r.S.resize(m);
  r.Tc.resize(m);
  r.coherence.resize(m);
  r.power = cu.sxx;
  for (std::size_t k = 0; k < m; ++k) {
    const bool ok = cu.sxx[k] > 0 && std::abs(cu.sxy[k]) > 0;
    r.L[k] = ok ? -cc.sxy[k] / cu.sxy[k] : cplx(0.0);
    r.S[k] = ok ? cu.sxy[k] / cu.sxx[k] : cplx(0.0);
    r.Tc[k] = 1.0 - r.S[k];
    const double d = cc.sxx[k] * cc.syy[k];
    r.coherence[k] = d > 0 ? std::norm(cc.sxy[k]) / d : 0.0;
  }
  return r;
}

std::vector<double> chirpExcitation(std::size_t periodSamples, std::size_t periods, double T, double f0, double f1,
                                    double amp) {
  std::vector<double> w(periodSamples * periods);
  const double Tp = static_cast<double>(periodSamples) * T;
  for (std::size_t i = 0; i < periodSamples; ++i) {
    const double t = static_cast<double>(i) * T;
    w[i] = amp * std::sin(2 * kPi * (f0 * t + 0.5 * (f1 - f0) * t * t / Tp));
  }
  for (std::size_t p = 1; p < periods; ++p)
    for (std::size_t i = 0; i < periodSamples; ++i) w[p * periodSamples + i] = w[i];
  return w;
}

std::vector<double> prbsExcitation(int order, std::size_t periods, double amp) {
  if (order < 3 || order > 20) throw std::invalid_argument("prbsExcitation: order must be in 3..20");
  // Fibonacci LFSR: bits s_1..s_n, output s_n, feedback the XOR of the tapped bits
  // into s_1. Taps of maximum-length sequences (Xilinx XAPP052's table).
  static const std::vector<std::vector<int>> taps = {
      {}, {}, {}, {3, 2}, {4, 3}, {5, 3}, {6, 5}, {7, 6}, {8, 6, 5, 4}, {9, 5}, {10, 7}, {11, 9},
      {12, 6, 4, 1}, {13, 4, 3, 1}, {14, 5, 3, 1}, {15, 14}, {16, 15, 13, 4}, {17, 14}, {18, 11},
      {19, 6, 2, 1}, {20, 17}};
  const std::size_t len = (std::size_t{1} << order) - 1;
  std::vector<double> w(len * periods);
  std::uint32_t reg = 1;  // bit i-1 holds s_i
  const auto& t = taps[static_cast<std::size_t>(order)];
  for (std::size_t i = 0; i < len; ++i) {
    w[i] = ((reg >> (order - 1)) & 1u) ? amp : -amp;
    std::uint32_t fb = 0;
    for (int b : t) fb ^= (reg >> (b - 1)) & 1u;
    reg = ((reg << 1) | fb) & ((std::uint32_t{1} << order) - 1);
  }
  for (std::size_t p = 1; p < periods; ++p)
    for (std::size_t i = 0; i < len; ++i) w[p * len + i] = w[i];
  return w;
}

AxisRecording runExcitedAxis(const Scenario& s, int index, const std::vector<double>& w) {
  const double T = s.T();
  sim::AxisRuntime ax(s.axes.at(static_cast<std::size_t>(index)), T);
  ax.reset(0.0);
  AxisRecording r;
  r.w = w;
  r.uc.resize(w.size());
  r.u.resize(w.size());
  r.y.resize(w.size());
  for (std::size_t k = 0; k < w.size(); ++k) {
    const double y = ax.measured();
    const double uc = ax.control(AxisControlInput{-y, 0.0, 0.0});
    r.y[k] = y;
    r.uc[k] = uc;
    r.u[k] = ax.step(uc + w[k], 0.0);
  }
  return r;
}

}  // namespace cl::freq
