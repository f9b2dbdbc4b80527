#include "control/neuro/neuro_inputs.h"

#include <stdexcept>

namespace cl::neuro {

const std::vector<std::string>& inputSetNames() {
  static const std::vector<std::string> names = {"paper", "errors", "paper_errors"};
  return names;
}

std::string_view inputSetName(InputSet set) { return inputSetNames()[static_cast<std::size_t>(set)]; }

InputSet inputSetFromName(std::string_view name) {
  const auto& names = inputSetNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<InputSet>(i);
  throw std::invalid_argument("unknown neuro input set '" + std::string(name) + "'");
}

int inputCount(InputSet set, int naxes) {
  switch (set) {
    case InputSet::Paper: return 4 * naxes;
    case InputSet::Errors: return 3 * naxes + 1;
    case InputSet::PaperErrors: return 5 * naxes + 1;
  }
  return 0;
}

void fillInputs(InputSet set, int naxes, const SampleState& s, const ContourEstimate& e, const InputHistory& h,
                const NetScales& sc, Eigen::VectorXd& z) {
  const double ip = 1.0 / sc.positionMm;
  const double ie = 1.0 / sc.errorMm;
  Eigen::Index i = 0;
  auto paperBlock = [&] {
    // seed 000 eq 20: x_r, c_1(t), c_1(t-1), y_r, c_2(t), c_2(t-1), then u_1^N, u_2^N.
    for (int a = 0; a < naxes; ++a) {
      z[i++] = (s.ref[a] - h.origin[a]) * ip;
      z[i++] = (s.pos[a] - h.origin[a]) * ip;
      z[i++] = (h.prevPos[a] - h.origin[a]) * ip;
    }
    for (int a = 0; a < naxes; ++a) z[i++] = h.prevNet[a];
  };
  switch (set) {
    case InputSet::Paper:
      paperBlock();
      break;
    case InputSet::Errors:
      for (int a = 0; a < naxes; ++a) {
        z[i++] = s.err[a] * ie;
        z[i++] = h.prevErr[a] * ie;
      }
      z[i++] = e.eps * ie;
      for (int a = 0; a < naxes; ++a) z[i++] = h.prevNet[a];
      break;
    case InputSet::PaperErrors:
      paperBlock();
      for (int a = 0; a < naxes; ++a) z[i++] = s.err[a] * ie;
      z[i++] = e.eps * ie;
      break;
  }
}

}  // namespace cl::neuro
