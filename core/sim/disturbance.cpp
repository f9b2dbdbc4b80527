#include "sim/disturbance.h"

#include <cmath>
#include <numbers>

#include "cutting/cutting_disturbance.h"

namespace cl::sim {

Disturbance::Disturbance(const Scenario& s, double /*T*/) {
  const DisturbanceParams p = s.disturbanceParams();
  d0_ = p.force;
  kc_ = p.kc;
  gamma_ = p.exponent;
  start_ = p.start;
  gain_ = p.inputGain;
  double phi = p.angleDeg * std::numbers::pi / 180.0;
  cosPhi_ = std::cos(phi);
  sinPhi_ = std::sin(phi);
  active_ = d0_ > 0 || kc_ > 0;
  if (!s.cutting.is_null()) {
    // Validated with its place in the file by the scenario reader; built here again
    // from the plain JSON (messages then name the key only).
    auto doc = JsonDoc::fromJson(Json{{"disturbance", Json{{"cutting", s.cutting}}}}, "");
    cutting_ = std::make_unique<CuttingDisturbance>(doc->root().at("disturbance").at("cutting"), s.baseDir);
  }
}

Disturbance::~Disturbance() = default;
Disturbance::Disturbance(Disturbance&&) noexcept = default;

Vec3 Disturbance::force(const SampleState& st) {
  Vec3 d = Vec3::Zero();
  if ((!active_ && !cutting_) || st.t < start_) return d;
  double vx = st.refVel.x(), vy = st.refVel.y();
  double f = std::hypot(vx, vy);
  if (f <= 0) return d;  // no cutting while the reference stands still
  double c = vx / f, s = vy / f;
  if (active_) {
    // seed 001 eq 5: the load opposes the motion, turned by phi from the tangent.
    double dc = (d0_ + (kc_ > 0 ? kc_ * std::pow(f, gamma_) : 0.0)) * gain_;
    d.x() = dc * (c * cosPhi_ - s * sinPhi_);
    d.y() = dc * (s * cosPhi_ + c * sinPhi_);
  }
  if (cutting_) {
    // seed 003: the force of the cut on the tool; as a load on the drives it enters
    // with the opposite sign (a pull along the feed helps the axis).
    Eigen::Vector2d F = cutting_->force(st.t, Eigen::Vector2d(c, s), f);
    d.x() -= gain_ * F.x();
    d.y() -= gain_ * F.y();
  }
  return d;
}

}  // namespace cl::sim
