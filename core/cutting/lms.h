// Least-squares models of K_T and K_R (seed 003 section 3.1):
//   LMS A, eq 8: K = c0 + c1 RD + c2 AD + c3 f + c4 RD AD + c5 f RD + c6 f AD
//                    + c7 RD^2 + c8 AD^2 + c9 f^2;
//   LMS B adds the tool diameter and the cutting speed. The paper does not print
//   its form; we add them as linear terms c10 D + c11 V (12 terms), see
//   docs/cutting.md.
// Coefficients are stored in our units (mm, mm/tooth, m/min -> K_T in N/mm^2).
#pragma once

#include <array>
#include <vector>

#include "cutting/coefficient_model.h"

namespace cl::cutting {

enum class LmsKind { A, B };

class LmsModel final : public CoefficientModel {
 public:
  static constexpr int kMaxTerms = 12;
  static int termCount(LmsKind kind) { return kind == LmsKind::A ? 10 : 12; }
  // "1", "rd", "ad", "f", "rd*ad", "f*rd", "f*ad", "rd^2", "ad^2", "f^2", "d", "v"
  static const char* termName(int term);
  // All 12 term values at `in` (LMS A uses the first 10).
  static std::array<double, kMaxTerms> termValues(const ModelInputs& in);

  // kt/kr: termCount(kind) coefficients each.
  LmsModel(LmsKind kind, std::vector<double> kt, std::vector<double> kr, int rank = 0, int samples = 0);
  static LmsModel fromJson(const JsonNode& root);

  std::string_view method() const override { return kind_ == LmsKind::A ? "lms-a" : "lms-b"; }
  Coefficients predict(const ModelInputs& in) const override;
  Json toJson() const override;

  LmsKind kind() const { return kind_; }
  const std::vector<double>& kt() const { return kt_; }
  const std::vector<double>& kr() const { return kr_; }
  int rank() const { return rank_; }        // rank of the fit's design matrix (0 if not fitted)
  int samples() const { return samples_; }  // tests it was fitted on (0 if not fitted)

 private:
  LmsKind kind_;
  std::vector<double> kt_, kr_;
  int rank_ = 0;
  int samples_ = 0;
};

// Fits K_T and K_R over the samples. Each input is first mapped to [-1, 1] over the
// samples' range, the normalised design matrix is solved by a complete orthogonal
// decomposition (minimum-norm least squares: Table 1 runs only two axial depths and
// two diameters, so AD^2 is a combination of 1 and AD and the matrix is rank
// deficient), and the result is expanded back to coefficients in our units.
// Throws InputError when there are no samples.
LmsModel fitLms(LmsKind kind, const std::vector<FitSample>& samples);

}  // namespace cl::cutting
