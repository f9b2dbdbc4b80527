#include "control/neuro/mlp.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace cl::neuro {

namespace {

// SplitMix64 (Steele, Lea & Flood 2014): fully specified, so a seed gives the same
// initial net on every platform and standard library.
std::uint64_t splitMix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// Uniform in [-1, 1) from the top 53 bits.
double uniformSym(std::uint64_t& state) {
  const double u = static_cast<double>(splitMix64(state) >> 11) * 0x1.0p-53;
  return 2.0 * u - 1.0;
}

// seed 000 eq 5: f(q) = (1 - e^-q) / (1 + e^-q) = tanh(q / 2).
inline double bipolar(double q) { return std::tanh(0.5 * q); }

}  // namespace

void Mlp::resize(int inputs, int hidden, int outputs) {
  if (inputs < 1 || hidden < 1 || outputs < 1) throw std::invalid_argument("Mlp: every layer needs a neuron");
  l1_ = inputs;
  l2_ = hidden;
  k_ = outputs;
  offXiH_ = Eigen::Index{l2_} * l1_;
  offW_ = offXiH_ + l2_;
  offXiO_ = offW_ + Eigen::Index{k_} * l2_;
  theta_.setZero(offXiO_ + k_);
  prevStep_.setZero(theta_.size());
}

void Mlp::randomize(std::uint64_t seed, double range) {
  std::uint64_t state = seed;
  theta_.setZero();
  for (Eigen::Index i = 0; i < offW_; ++i) theta_[i] = range * uniformSym(state);  // V and xi_hidden
  prevStep_.setZero();
}

void Mlp::prepare(MlpActivations& a) const {
  a.z.setZero(l1_);
  a.o.setZero(l2_);
  a.u.setZero(k_);
}

void Mlp::forward(MlpActivations& a) const {
  // eq 5: q = V z + xi_hidden, o = f(q); eq 6: u = W o + xi_out.
  a.o.noalias() = V() * a.z;
  for (int j = 0; j < l2_; ++j) a.o[j] = bipolar(a.o[j] + theta_[offXiH_ + j]);
  a.u.noalias() = W() * a.o;
  a.u += xiOut();
}

void Mlp::gradient(const MlpActivations& a, const Eigen::VectorXd& dEdu, Eigen::VectorXd& grad) const {
  const auto w = W();
  double* gV = grad.data();
  double* gXiH = grad.data() + offXiH_;
  double* gW = grad.data() + offW_;
  double* gXiO = grad.data() + offXiO_;
  for (int k = 0; k < k_; ++k) gXiO[k] = dEdu[k];  // eq 12 with du_k/dxi_k = 1
  for (int j = 0; j < l2_; ++j) {
    const double oj = a.o[j];
    double back = 0.0;  // sum_k dE/du_k w_kj (before this step's update)
    for (int k = 0; k < k_; ++k) {
      gW[Eigen::Index{j} * k_ + k] = dEdu[k] * oj;  // eqs 12-13
      back += dEdu[k] * w(k, j);
    }
    back *= 0.5 * (1.0 - oj * oj);  // f'(q_j) for f = tanh(q / 2)
    gXiH[j] = back;
    for (int i = 0; i < l1_; ++i) gV[Eigen::Index{i} * l2_ + j] = back * a.z[i];  // eq 17
  }
}

void Mlp::learn(const Eigen::VectorXd& grad, double eta, double alpha) {
  // eqs 11 and 17, parameter by parameter: the new step -eta g plus alpha times the last one.
  const Eigen::Index n = theta_.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double step = -eta * grad[i];
    theta_[i] += step + alpha * prevStep_[i];
    prevStep_[i] = step;
  }
}

double Mlp::maxAbsParameter() const {
  double m = 0.0;
  for (double p : theta_) {
    if (std::isnan(p)) return std::numeric_limits<double>::quiet_NaN();
    m = std::max(m, std::fabs(p));
  }
  return m;
}

void Mlp::setParameters(const Eigen::VectorXd& p) {
  if (p.size() != theta_.size()) throw std::invalid_argument("Mlp::setParameters: wrong size");
  theta_ = p;
  prevStep_.setZero();
}

}  // namespace cl::neuro
