#include "tuning/loop_response.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace cl::gui::tuning {

namespace {

// One run of the discrete loop; r(k) the reference, ff the constant feed-forward.
template <class Ref>
TimeResponse run(const freq::LoopModel& m, int samples, Ref r, double ff) {
  TimeResponse out;
  const auto n = static_cast<std::size_t>(std::max(samples, 1));
  out.t.resize(n);
  out.r.resize(n);
  out.y.resize(n);
  out.e.resize(n);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(m.phi.rows()), next(m.phi.rows());
  const double T = m.T;
  const double kdGain = m.kd > 0 ? m.kd / (m.filter + T) : 0.0;
  const double a = m.filter / (m.filter + T);
  double integ = 0, deriv = 0, ePrev = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double rk = r(k);
    const double yk = m.c.dot(x);
    const double ek = rk - yk;
    integ += T * ek;
    deriv = a * deriv + kdGain * (ek - ePrev);
    ePrev = ek;
    const double u = m.kp * ek + m.ki * integ + deriv + ff;
    next.noalias() = m.phi * x;
    next += m.gamma.col(0) * u;
    x.swap(next);
    out.t[k] = static_cast<double>(k) * T;
    out.r[k] = rk;
    out.y[k] = yk;
    out.e[k] = ek;
  }
  return out;
}

}  // namespace

int responseSamples(const freq::LoopModel& m, double crossoverHz) {
  if (!(crossoverHz > 0) || !(m.T > 0)) return 2000;
  return static_cast<int>(std::clamp(std::ceil(3.0 / (crossoverHz * m.T)), 200.0, 20000.0));
}

TimeResponse stepResponse(const freq::LoopModel& m, int samples) {
  return run(m, samples, [](std::size_t) { return 1.0; }, 0.0);
}

TimeResponse rampResponse(const freq::LoopModel& m, double rate, int samples) {
  const double T = m.T;
  return run(m, samples, [rate, T](std::size_t k) { return rate * static_cast<double>(k) * T; }, m.ffVel * rate);
}

}  // namespace cl::gui::tuning
