// Neuro-contouring controller of Lee, Joo & Jeon (seed 000 sections 2.2-2.3): a
// three-layer perceptron (mlp.h, eqs 5-6) whose outputs are added to each axis's PID
// output (eqs 3-4, u_a = u_a^H + u_a^N), trained online every sample by
// back-propagation with momentum (eqs 11-17) on
//   E = E_x + E_y (+ E_z) + beta E_c,  E_a = (r_a - c_a)^2 / 2,  E_c = eps^2 / 2   (eqs 7-10).
//
// The output deltas (eqs 14-15) are
//   delta_a = dE/dc_a = -(r_a - c_a) + beta eps deps/dc_a,
// with the contour-error gradient of the selected estimator. Every model gives
// eps ~ e . K_r (e = r - c, K_r its direction gains), so deps/dc = -K_r; for the
// knot-point model K_r = (-sin theta, cos theta) and deps/dc = (sin theta, -cos theta),
// exactly what seed 000 reads from its eq 2. (Eqs 14-15 as printed drop the beta of
// eq 7; the gradient of eq 7 has it, and so does our delta.)
// dc_a/du_a is replaced by its sign (eq 16): +1 (`sign_mode` fixed: a larger input
// moves every plant of the project forward), or estimated online from successive
// changes, sign((c_a(t) - c_a(t-1)) (u_a(t-1) - u_a(t-2))), kept when that product
// is zero (`sign_mode` estimated).
//
// Timing: the error seen at sample t is the plant's answer to earlier inputs, so the
// step at t back-propagates through the forward pass of t-d (its inputs and hidden
// outputs; d = `jacobian_delay`, 1 as in the paper: the input of t-1 is the latest
// one the error at t can depend on), then the net computes u^N(t) from the inputs of t.
//
// Learning rate: with dc/du replaced by a sign, a step changes the output threshold
// xi_k by eta |e_k| and u^N by eta e_k (1 + sum_j o_j^2) per sample, so the learning
// loop is an integral controller of gain eta / T (1 + sum_j o_j^2) in N/(mm s) next
// to the PID. The PID-mass loop m/1000 s^3 + (B + K_d) s^2 + K_p s + K_I is stable
// only for K_I < 1000 (B + K_d) K_p / m (Routh): 222 (X) and 154 (Y) N/(mm s) for
// Table 1. The paper's eta = 0.05 at T = 1 ms gives 50 (1 + sum o^2), up to 300:
// beyond the bound, the first pass oscillates (peak 21 mm on the line). eta = 0.001
// keeps the learning loop an order below the PID's own K_I = 20.
//
// Passes: reset(ctx, keepLearned = true) keeps the weights and forgets the signal
// history and the last momentum step (the path restarts); keepLearned = false starts
// from the initial net (random from `seed`, or `weights_file`).
//
// Safety: a parameter or an output that is NaN or beyond its bound stops the run with
// UnstableError ("unstable: neuro weights exceeded 1e+06 in pass 7 at t = 0.532 s").
// With eta = 0 nothing is learned and a fresh net outputs exactly 0, so the run is the
// PID loop bit for bit.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "control/contour_controller.h"
#include "control/neuro/mlp.h"
#include "control/neuro/neuro_inputs.h"
#include "control/neuro/neuro_weights.h"

namespace cl::neuro {

enum class SignMode { Fixed, Estimated };

struct NeuroSettings {
  int hidden = 5;                  // L2 (Table 1: 5)
  InputSet inputs = InputSet::Paper;
  double eta = 0.001;              // learning rate, N/mm per sample (section 3: 0.05, see docs/neuro.md)
  double momentum = 0.15;          // alpha of eqs 11, 17 (section 3: 0.15)
  double beta = 1.0;               // weight of E_c in eq 7 (the paper gives none)
  std::uint64_t seed = 1;
  double initRange = 0.5;          // initial v, xi_hidden uniform in +-initRange
  NetScales scales;
  SignMode signMode = SignMode::Fixed;
  int delay = 1;                   // samples between the net's output and the error it is blamed for
  double weightLimit = 1e6;        // |parameter| bound
  double outputLimit = 1e6;        // |u^N| bound, plant input units
  std::string weightsFile;         // initial net from a file ("" = random)

  static NeuroSettings fromValues(const ParamValues& v);
};

class NeuroController final : public ContourController {
 public:
  explicit NeuroController(const NeuroSettings& s);

  std::string_view type() const override { return "neuro"; }
  void reset(const ContourControllerContext& ctx, bool keepLearned) override;
  // The estimate only enters through beta E_c.
  bool needsEstimate() const override { return settings_.beta > 0; }
  // The net's output u^N as the output-side correction (eqs 3-4); learns first.
  ContourCorrection correct(const SampleState& s, const ContourEstimate& e) override;
  void endPass(int pass) override;

  const NeuroSettings& settings() const { return settings_; }
  const Mlp& net() const { return net_; }
  // The current net with its input set and scaling (for saveWeights).
  NeuroWeights weights() const;
  // Replaces the initial net of the next fresh reset (and the current one).
  // Throws InputError if its input set, scaling or hidden size differ from the settings.
  void setInitialWeights(const NeuroWeights& w, const std::string& where = "");

  int pass() const { return pass_; }
  const Vec3& jacobianSign() const { return sign_; }
  // E of eq 7 at the last sample that learned.
  double lastCost() const { return lastCost_; }

 private:
  void startFresh(int naxes);
  void learnFrom(const SampleState& s, const ContourEstimate& e);
  [[noreturn]] void unstable(const char* what, double value, double limit, double t) const;

  NeuroSettings settings_;
  std::optional<NeuroWeights> initial_;  // loaded weights_file or setInitialWeights
  bool initialLoaded_ = false;
  int naxes_ = 2;
  int pass_ = 0;
  Mlp net_;
  // Forward passes of the last d + 1 samples (sample t in slot t mod (d + 1)).
  std::vector<MlpActivations> ring_;
  MlpActivations& slot(int t) { return ring_[static_cast<std::size_t>(t) % ring_.size()]; }
  Eigen::VectorXd dEdu_, grad_;
  InputHistory hist_;
  Vec3 sign_ = Vec3::Ones();
  Vec3 prevU_ = Vec3::Zero(), prevPrevU_ = Vec3::Zero();  // total inputs u(t-1), u(t-2)
  int samples_ = 0;    // samples of this pass so far
  int completed_ = 0;  // passes finished since the last fresh start
  double lastCost_ = 0.0;
};

}  // namespace cl::neuro
