// The L1 inputs of the neuro-contouring net, chosen from the signals of seed 000
// eq 20: the reference r_a(t), the axis outputs c_a(t) and c_a(t-1), and the net's
// own outputs. Eq 20 as printed lists u_1^N(t) twice; the second is u_2^N. A net
// cannot read its own output of this sample before computing it, so the fed-back
// outputs are those of the previous sample, u_a^N(t-1).
//
// Scaling. The paper feeds positions in mm straight in; on a path tens of mm long
// that drives every hidden neuron (eq 5) into saturation, where f' = 0 and the
// hidden layer stops learning. Positions are therefore taken relative to the first
// reference point of the pass (the path start) and divided by `position_scale_mm`;
// tracking and contour errors (sets with errors) are divided by `error_scale_mm`.
// Fed-back outputs u^N(t-1) stay in the plant's input units (N for the mass plants
// of Table 1, a few N at most).
//
// Sets (per axis a = 1..n, n = 2 or 3):
//   paper         [r_a, c_a(t), c_a(t-1)]_a, [u_a^N(t-1)]_a           (eq 20; 8 for 2 axes)
//   errors        [e_a(t), e_a(t-1)]_a, eps(t), [u_a^N(t-1)]_a        (7 for 2 axes)
//   paper_errors  paper, then [e_a(t)]_a and eps(t)                   (11 for 2 axes)
// `errors` does not depend on where the path lies, so a net trained on one path
// has a meaning on another (seed 000 Fig. 8 reuses a trained net).
#pragma once

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <vector>

#include "estimate/contour_estimator.h"
#include "estimate/sample.h"

namespace cl::neuro {

enum class InputSet { Paper, Errors, PaperErrors };

const std::vector<std::string>& inputSetNames();  // in enum order
std::string_view inputSetName(InputSet set);
// Throws std::invalid_argument for an unknown name.
InputSet inputSetFromName(std::string_view name);
int inputCount(InputSet set, int naxes);

// How the net's inputs are normalised: positions and errors are divided by these.
struct NetScales {
  double positionMm = 10.0;
  double errorMm = 0.1;
};

// What the inputs need besides the current sample.
struct InputHistory {
  Vec3 origin = Vec3::Zero();   // first reference point of the pass
  Vec3 prevPos = Vec3::Zero();  // c(t-1)
  Vec3 prevErr = Vec3::Zero();  // e(t-1)
  Vec3 prevNet = Vec3::Zero();  // u^N(t-1)
};

// Writes the inputs of `set` into z (z.size() == inputCount(set, naxes)); no allocation.
void fillInputs(InputSet set, int naxes, const SampleState& s, const ContourEstimate& e, const InputHistory& h,
                const NetScales& sc, Eigen::VectorXd& z);

}  // namespace cl::neuro
