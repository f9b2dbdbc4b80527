// Multi-axis contour error controller (CEC) of seed 002 (section 2, Fig. 2): a PID
// on the contour error followed by a distributor that splits its output along the
// contour-error vector, for 2 or 3 axes:
//   c = PID(eps) d,   d = vec / eps (unit, tool -> path),  PID gains 7 / 50 / 0.5
// (seed 002 section 3). Meant for the `parametric` estimator (seed 002's vector),
// and usable with any model: d falls back to the model's direction gains where it
// has no vector.
//
// The paper's PID acts on the magnitude |vec| (`signed`: false, the default): its
// integral only grows, so the push towards the path keeps building up while the
// run lasts -- which is what holds the tool on the path in seed 002's runs (and in
// ours: on the Table 2 and 3 paths it gives about half the mean error of the
// signed form). `signed`: true runs the PID on the signed error (SPEC section 9:
// +-|vec|), a linear controller whose integral unwinds when the tool crosses the
// path, the safer choice for long runs.
//
// Default inject = "output": in Fig. 2 the CEC runs beside the position
// controllers and its distributor drives the axes directly (with seed 002's
// position gains of 1 the two places give the same loop).
#pragma once

#include "control/contour_common.h"

namespace cl {

// Filled from cecDesc() (paramsFrom<CecParams>), which holds the defaults.
struct CecParams {
  double kp = 0, ki = 0, kd = 0;
  bool isSigned = false;
  Inject inject = Inject::Output;
};

const ModelDesc& cecDesc();
std::unique_ptr<ContourController> makeCec(const ParamValues& v);

class ContourErrorController final : public InjectingController {
 public:
  explicit ContourErrorController(const CecParams& p);
  // From values, missing keys taking the defaults of cecDesc().
  explicit ContourErrorController(const ParamValues& v);
  std::string_view type() const override { return "cec"; }
  void reset(const ContourControllerContext& ctx, bool keepLearned) override;

 protected:
  Vec3 correction(const SampleState& s, const ContourEstimate& e) override;

 private:
  CecParams params_;
  ContourPid pid_;
};

}  // namespace cl
