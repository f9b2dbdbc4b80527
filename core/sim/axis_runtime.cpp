#include "sim/axis_runtime.h"

namespace cl::sim {

AxisRuntime::AxisRuntime(const AxisSpec& spec, double T) {
  PlantContext pctx{T};
  plant_ = makePlant(spec.plant, pctx);
  AxisControllerContext cctx;
  cctx.T = T;
  cctx.ffVelGain = plant_->steadyInputForVelocity(1.0);
  cctx.ffAccGain = plant_->inputForAcceleration(1.0);
  const ParamValues& im = spec.imperfections;
  if (!imperfectionParams(im).ideal()) {
    auto wrapped = makeImperfectPlant(std::move(plant_), im, pctx);
    imperfect_ = wrapped.get();
    plant_ = std::move(wrapped);
  }
  ctrl_ = makeAxisController(spec.controller, cctx);
  limit_ = plant_->inputLimit();
  ctrl_->setOutputLimit(limit_);
}

void AxisRuntime::reset(double x0) {
  plant_->reset(x0);
  ctrl_->reset();
}

}  // namespace cl::sim
