#include "capture/export_gains.h"

#include <charconv>
#include <cmath>

#include "control/axis_controller.h"
#include "control/contour_controller.h"
#include "control/pid.h"
#include "plant/imperfections.h"
#include "plant/axis_plant.h"

namespace cl::capture {

namespace {

// Shortest round-trip text, locale-proof.
std::string num(double v) {
  char b[40];
  auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

}  // namespace

HalPid halPid(const AxisSpec& axis, double T, const std::string& outputIn, const std::string& units) {
  const std::string& type = axis.controller.type;
  if (type != "p" && type != "pd" && type != "pid")
    throw InputError({}, "export: axis " + axis.name + " has controller '" + type +
                             "'; LinuxCNC's pid takes p, pd or pid");
  if (units != "mm" && units != "inch") throw InputError({}, "export: --units is mm or inch");
  // The gains through the controller's own description (p has no ki/kd: they stay 0).
  const PidController::Gains g =
      PidController::fromValues(axis.controller.values, *findModel(axisControllerDescs(), type));
  const double kp = g.kp, ki = g.ki, kd = g.kd, vff = g.velocityFf, aff = g.accelFf;
  auto plant = makePlant(axis.plant, PlantContext{T});
  const double gv = plant->steadyInputForVelocity(1.0), ga = plant->inputForAcceleration(1.0);

  HalPid p;
  p.output = outputIn.empty() ? (axis.plant.type == "type1" ? "velocity" : "drive") : outputIn;
  double scale = 1.0;  // HAL output units per u
  const double len = units == "inch" ? 25.4 : 1.0;  // mm per machine unit
  if (p.output == "velocity") {
    if (axis.plant.type != "type1")
      throw InputError({}, "export: --output velocity needs a type1 plant (axis " + axis.name + " is " +
                               axis.plant.type + "); use --output drive");
    const double K = axis.plant.values.get("gain_per_s");
    scale = K / len;  // u -> K u mm/s -> machine units/s
    p.outputUnit = units == "inch" ? "in/s" : "mm/s";
    p.notes.push_back("output: velocity command for a drive in velocity mode; our type-1 drive moves at K u = " +
                      num(K) + " u mm/s, so every gain is ours times K" +
                      (units == "inch" ? std::string(" (and / 25.4 for in/s)") : std::string()));
  } else if (p.output == "drive") {
    p.outputUnit = "u";
    p.notes.push_back("output: our drive-input units u (scale the DAC / amplifier so 1 output = 1 u)");
  } else {
    throw InputError({}, "export: --output is velocity or drive");
  }
  // Error in machine units: e_mm = len e_unit, so the error gains carry len.
  const double eScale = scale * len;
  p.P = kp * eScale;
  p.I = ki * eScale;
  p.D = kd * eScale;
  // Feed-forward on the commanded position's derivatives (ours: on the reference
  // velocity and acceleration in mm/s, mm/s^2).
  p.FF0 = 0.0;
  p.FF1 = vff * gv * eScale;
  p.FF2 = aff * ga * eScale;
  const double sat = plant->inputLimit();
  p.maxOutput = std::isfinite(sat) ? sat * scale : 0.0;
  p.deadband = imperfectionParams(axis.imperfections).resolution / len * 0.5;
  if (ki > 0 && std::isfinite(g.integralLimit)) p.maxErrorI = g.integralLimit / ki / len;
  p.notes.push_back("error e in " + std::string(units == "inch" ? "inch" : "mm") + " (machine units), period " +
                    num(T) + " s; ours: kp " + num(kp) + " u/mm, ki " + num(ki) + " u/(mm s), kd " + num(kd) +
                    " u s/mm");
  p.notes.push_back("P = kp * " + num(eScale) + ", I = ki * " + num(eScale) + ", D = kd * " + num(eScale) +
                    " (both use e[k] - e[k-1] over the period and a rectangle integral)");
  if (vff != 0 || aff != 0)
    p.notes.push_back("FF1 = velocity_ff * " + num(gv) + " u/(mm/s) * " + num(eScale) + ", FF2 = accel_ff * " +
                      num(ga) + " u/(mm/s^2) * " + num(eScale));
  if (g.filter > 0)
    p.notes.push_back("our derivative filter (" + num(g.filter) +
                      " s) has no pid counterpart: LinuxCNC's D acts on the raw difference");
  if (p.maxErrorI > 0)
    p.notes.push_back("integral limit: setp pid.N.maxerrorI " + num(p.maxErrorI) + " (integral_limit / ki)");
  return p;
}

std::string linuxcncIni(const Scenario& s, int axis, const HalPid& p, const std::string& units) {
  std::string o;
  o += "# contourlab-cli export linuxcnc: axis " + s.axes[axis].name + " of \"" + s.name + "\"\n";
  o += "# units: position in " + std::string(units == "inch" ? "inch" : "mm") + ", time in s, pid output in " +
       p.outputUnit + "\n";
  for (const auto& n : p.notes) o += "# " + n + "\n";
  o += "[JOINT_" + std::to_string(axis) + "]\n";
  auto line = [&](const char* k, double v) { o += std::string(k) + " = " + num(v) + "\n"; };
  line("P", p.P);
  line("I", p.I);
  line("D", p.D);
  line("FF0", p.FF0);
  line("FF1", p.FF1);
  line("FF2", p.FF2);
  line("BIAS", p.bias);
  line("DEADBAND", p.deadband);
  line("MAX_OUTPUT", p.maxOutput);
  return o;
}

Json gainsJson(const Scenario& s) {
  Json axes = Json::object();
  for (int a = 0; a < s.naxes(); ++a) {
    const AxisSpec& ax = s.axes[a];
    Json j = Json::object();
    j["controller"] = writeParams(ax.controller, *findModel(axisControllerDescs(), ax.controller.type));
    try {
      HalPid p = halPid(ax, s.T(), "", "mm");
      j["linuxcnc_pid"] = Json{{"P", p.P},   {"I", p.I},     {"D", p.D},
                               {"FF0", p.FF0}, {"FF1", p.FF1}, {"FF2", p.FF2},
                               {"BIAS", p.bias}, {"DEADBAND", p.deadband}, {"MAX_OUTPUT", p.maxOutput},
                               {"output", p.output}, {"output_unit", p.outputUnit}, {"units", "mm"}};
    } catch (const InputError& e) {
      j["linuxcnc_pid"] = Json{{"unavailable", e.message()}};
    }
    axes[ax.name] = j;
  }
  Json cc = writeParams(s.contourController, *findModel(contourControllerDescs(), s.contourController.type));
  return Json{{"scenario", s.name}, {"sampling_time_s", s.T()}, {"axes", axes}, {"contour_controller", cc},
              {"estimator", s.estimator}};
}

}  // namespace cl::capture
