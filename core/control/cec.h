// Multi-axis contour error controller (CEC) of seed 002 (section 2, Fig. 2): a PID
// on the contour error followed by a distributor that splits its output along the
// contour-error vector, for 2 or 3 axes:
//   c = PID(eps) d,   d = vec / eps (unit, tool -> path),  PID gains 7 / 50 / 0.5
// (seed 002 section 3). Meant for the `parametric` estimator (seed 002's vector),
// and usable with any model: d falls back to the model's direction gains where it
// has no vector.
//
// The paper's PID acts on the magnitude |vec|. We run it on the signed error
// (SPEC section 9: +-|vec|) by default (`signed`: true): while the tool stays on
// one side of the path the two are the same, but once it crosses the path the
// magnitude's integral keeps growing and, multiplied by the flipped direction,
// pushes the tool back across -- the signed form lets the integral unwind.
// `signed`: false gives the paper's form literally. Default inject = "output":
// in Fig. 2 the CEC runs beside the position controllers and its distributor
// drives the axes directly (with seed 002's position gains of 1 the two places
// give the same loop).
#pragma once

#include "control/contour_common.h"

namespace cl {

const ModelDesc& cecDesc();
std::unique_ptr<ContourController> makeCec(const ParamValues& v);

class ContourErrorController final : public InjectingController {
 public:
  explicit ContourErrorController(const ParamValues& v);
  std::string_view type() const override { return "cec"; }
  void reset(const ContourControllerContext& ctx, bool keepLearned) override;

 protected:
  Vec3 correction(const SampleState& s, const ContourEstimate& e) override;

 private:
  ParamValues values_;
  ContourPid pid_;
  bool signed_ = true;
};

}  // namespace cl
