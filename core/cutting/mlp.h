// The neural-network model of the cutting coefficients (seed 003 sections 3.2-3.3
// and 4.2): a three-layer perceptron with inputs D, RD, AD, f, V and outputs K_T,
// K_R. Every neuron computes U = sum W O + theta (eq 9) and O = f(U) (eq 10) with
// the modified sigmoid f(x) = 2 / (1 + exp(-x / a)) - 1 (eq 11), whose slope a is
// learned with the weights (section 3.3, second change); training is back-propagation
// of J = sum (T - O)^2 / 2 (eqs 14-20) with the two-step momentum of eqs 23-24.
// Inputs are mapped to [-1, 1] and targets to [-0.8, 0.8] over the training set,
// since the output neurons are sigmoids too (eq 13).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "cutting/coefficient_model.h"

namespace cl::cutting {

struct MlpOptions {
  int hidden = 30;          // neurons in the hidden layer (the paper: 25, 30, 35)
  double eta = 4.0;         // epsilon of eqs 16 and 23 (on the mean gradient over the tests)
  double alpha1 = 0.9;      // eq 23, weight of the previous change
  double alpha2 = -0.05;    // eq 23, weight of the change before that
  double slopeInit = 1.0;   // a of eq 11 at the start
  bool learnSlope = true;   // learn a by back-propagation (section 3.3)
  int maxEpochs = 50000;    // passes over the training set
  double targetRms = 2e-3;  // stop when the RMS error of the scaled outputs is below this
  std::uint64_t seed = 1;   // initial weights: uniform in [-0.5, 0.5] from this seed
};

struct MlpTrainReport {
  int epochs = 0;
  bool converged = false;       // reached targetRms before maxEpochs
  double finalRms = 0.0;        // RMS error of the scaled outputs
  std::vector<double> history;  // RMS after epoch 1, 2, 4, 8, ... and the last epoch
  std::vector<int> historyEpochs;
};

class MlpModel final : public CoefficientModel {
 public:
  static constexpr int kInputs = 5;
  static constexpr int kOutputs = 2;
  static constexpr int kMaxHidden = 256;

  // Random initial weights; input/output scaling from the samples.
  MlpModel(const MlpOptions& opt, const std::vector<FitSample>& samples);
  static MlpModel fromJson(const JsonNode& root);

  std::string_view method() const override { return "nn"; }
  Coefficients predict(const ModelInputs& in) const override;
  Json toJson() const override;

  int hidden() const { return hidden_; }
  // Back-propagation over `samples` (section 3.3); returns the learning curve.
  MlpTrainReport train(const std::vector<FitSample>& samples, const MlpOptions& opt);

 private:
  MlpModel() = default;
  void scaleInputs(const ModelInputs& in, double* x) const;

  int hidden_ = 0;
  std::array<double, kInputs> inCentre_{}, inHalf_{};
  std::array<double, kOutputs> outCentre_{}, outHalf_{};
  // Parameters, layer 1 (hidden) then layer 2 (output): W row-major by neuron,
  // theta, and the slope a of each neuron's sigmoid.
  std::vector<double> w1_, th1_, a1_, w2_, th2_, a2_;
};

// Validates options (hidden in [1, 256], positive eta, ...); throws InputError.
void checkOptions(const MlpOptions& opt);

// Builds and trains one net; `report` receives the learning curve if not null.
MlpModel fitMlp(const std::vector<FitSample>& samples, const MlpOptions& opt, MlpTrainReport* report = nullptr);

}  // namespace cl::cutting
