// The three-layer perceptron of the neuro-contouring controller (seed 000 section
// 2.2, Fig. 4): L1 inputs z, L2 hidden neurons with the bipolar sigmoid of eq 5,
//   q_j = sum_i v_ji z_i + xi_j,   o_j = f(q_j) = (1 - e^{-q_j}) / (1 + e^{-q_j}),
// and K linear outputs (eq 6), one per axis,
//   u_k^N = sum_j w_kj o_j + xi_k.
// The paper calls f a hyperbolic tangent; as printed it is tanh(q / 2), which is
// what we use, so f'(q) = (1 - f(q)^2) / 2.
//
// All parameters live in one flat vector (V column-major, xi_hidden, W column-major,
// xi_out), so that the momentum update of eqs 11 and 17 and the bound check are
// single loops, and a gradient has the same layout. Nothing here allocates after
// resize(): forward() and gradient() write into buffers the caller owns.
#pragma once

#include <Eigen/Core>

#include <cstdint>

namespace cl::neuro {

// What one forward pass leaves behind for back-propagation (eqs 13, 17).
struct MlpActivations {
  Eigen::VectorXd z;  // inputs z_i
  Eigen::VectorXd o;  // hidden outputs o_j
  Eigen::VectorXd u;  // outputs u_k^N
};

class Mlp {
 public:
  Mlp() = default;
  Mlp(int inputs, int hidden, int outputs) { resize(inputs, hidden, outputs); }

  // Sets the shape; all parameters and the stored momentum step become 0.
  void resize(int inputs, int hidden, int outputs);
  int inputs() const { return l1_; }
  int hidden() const { return l2_; }
  int outputs() const { return k_; }
  Eigen::Index parameterCount() const { return theta_.size(); }

  // Input-to-hidden weights v_ji and hidden thresholds xi_j uniform in
  // [-range, range] from `seed` (SplitMix64, the same numbers on every platform);
  // hidden-to-output weights w_kj and output thresholds xi_k zero, so that a fresh
  // net adds nothing to the PID outputs until it has learned (and eta = 0 leaves the
  // PID loop exactly as it is).
  void randomize(std::uint64_t seed, double range);

  // Buffers of the right sizes for forward() and gradient().
  void prepare(MlpActivations& a) const;

  // eqs 5-6. a.z must hold the inputs; fills a.o and a.u.
  void forward(MlpActivations& a) const;

  // Gradient of a cost with dE/du_k = dEdu[k] with respect to every parameter, from
  // the activations of the forward pass that produced u (eqs 12-13 and 17):
  //   dE/dw_kj = dEdu_k o_j,           dE/dxi_k = dEdu_k,
  //   dE/dv_ji = f'(q_j) z_i sum_k dEdu_k w_kj,   dE/dxi_j = f'(q_j) sum_k dEdu_k w_kj.
  // `grad` must have parameterCount() entries.
  void gradient(const MlpActivations& a, const Eigen::VectorXd& dEdu, Eigen::VectorXd& grad) const;

  // One learning step as seed 000 prints it (eqs 11 and 17):
  //   p(t+1) = p(t) + dp(t) + alpha dp(t-1),   dp(t) = -eta dE/dp,
  // i.e. the momentum term is alpha times the previous gradient step (not the
  // previous total change, as in the heavy-ball form). The thresholds learn the same way.
  void learn(const Eigen::VectorXd& grad, double eta, double alpha);
  // Forgets dp(t-1) (at the start of a pass: the path restarts, the last step does not apply).
  void clearMomentum() { prevStep_.setZero(); }

  // Largest |parameter|; NaN if any parameter is NaN.
  double maxAbsParameter() const;

  // The flat parameter vector and views of its blocks.
  const Eigen::VectorXd& parameters() const { return theta_; }
  void setParameters(const Eigen::VectorXd& p);  // sizes must match
  Eigen::Map<const Eigen::MatrixXd> V() const { return {theta_.data(), l2_, l1_}; }
  Eigen::Map<const Eigen::VectorXd> xiHidden() const { return {theta_.data() + offXiH_, l2_}; }
  Eigen::Map<const Eigen::MatrixXd> W() const { return {theta_.data() + offW_, k_, l2_}; }
  Eigen::Map<const Eigen::VectorXd> xiOut() const { return {theta_.data() + offXiO_, k_}; }
  Eigen::Map<Eigen::MatrixXd> V() { return {theta_.data(), l2_, l1_}; }
  Eigen::Map<Eigen::VectorXd> xiHidden() { return {theta_.data() + offXiH_, l2_}; }
  Eigen::Map<Eigen::MatrixXd> W() { return {theta_.data() + offW_, k_, l2_}; }
  Eigen::Map<Eigen::VectorXd> xiOut() { return {theta_.data() + offXiO_, k_}; }

 private:
  int l1_ = 0, l2_ = 0, k_ = 0;
  Eigen::Index offXiH_ = 0, offW_ = 0, offXiO_ = 0;
  Eigen::VectorXd theta_;
  Eigen::VectorXd prevStep_;  // dp(t-1) of eqs 11 and 17
};

}  // namespace cl::neuro
