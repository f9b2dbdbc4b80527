#include "plant/second_order_plant.h"

#include <algorithm>
#include <numbers>


namespace cl {

const ModelDesc& secondOrderDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "plant";
    m.type = "second_order";
    m.label = "Second-order drive (J, B, Kt)";
    m.doc = "J theta'' = Kt (u - d) - B theta' with a lead screw x = theta pitch / (2 pi); linear, "
            "advanced by its exact ZOH. The defaults give about 100 rad/s and damping 0.7 with kp = 5.";
    const double inf = std::numeric_limits<double>::infinity();
    m.params = {
        ParamDesc::real(&SecondOrderPlant::Params::inertia, "inertia_kg_m2", "Inertia J", "kg*m^2", 1e-3, 1e-8, 100,
                        "Motor, screw and table inertia reflected to the motor shaft."),
        ParamDesc::real(&SecondOrderPlant::Params::damping, "damping_nm_s", "Viscous damping B", "N*m*s/rad", 0.14, 0, 1e4,
                        "Viscous torque per rad/s of motor speed."),
        ParamDesc::real(&SecondOrderPlant::Params::torqueConstant, "torque_constant_nm", "Torque constant Kt", "N*m/u", 2.5, 0, 1e4,
                        "Motor torque per unit of controller output.")
            .exclusiveMin(),
        ParamDesc::real(&SecondOrderPlant::Params::pitch, "pitch_mm", "Lead-screw pitch", "mm/rev", 5.0, 0, 1000,
                        "Table travel per motor revolution.")
            .exclusiveMin(),
        ParamDesc::real(&SecondOrderPlant::Params::saturation, "saturation", "Input saturation", "u", 10.0, 0, inf,
                        "|u| limit of the drive; absent = none.")
            .exclusiveMin()
            .opt(),
    };
    return m;
  }();
  return d;
}

SecondOrderPlant::Params SecondOrderPlant::fromValues(const ParamValues& values) {
  return paramsFrom<Params>(secondOrderDesc(), values);
}

std::unique_ptr<AxisPlant> makeSecondOrderPlant(const ParamValues& values, const PlantContext& ctx) {
  return std::make_unique<SecondOrderPlant>(SecondOrderPlant::fromValues(values), ctx.T);
}

SecondOrderPlant::SecondOrderPlant(const Params& p, double T) : p_(p) {
  gain_ = p.pitch * p.torqueConstant / (2.0 * std::numbers::pi * p.inertia);
  beta_ = p.damping / p.inertia;
  Eigen::Matrix2d A;
  A << 0, 1, 0, -beta_;
  full_ = plant::Zoh<2, 1>::make(A, Eigen::Vector2d(0, gain_), T);
}

void SecondOrderPlant::step(double u, double d) {
  u = std::clamp(u, -p_.saturation, p_.saturation);
  z_ = full_.apply(z_, Eigen::Matrix<double, 1, 1>(u - d));
}

}  // namespace cl
