#include "sim/scenario.h"

#include "gcode/path_import.h"
#include "geometry/path_json.h"

namespace cl {

const ModelDesc& simulationDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "scenario";
    m.type = "scenario";
    m.label = "Simulation";
    m.doc = "Top-level settings of a run.";
    m.params = {
        ParamDesc::real(&SimParams::samplingTime, "sampling_time_s", "Sampling time", "s", 0.001, 0, 1,
                        "Sampling period T of the controllers and the interpolator (seed 001 Table 2: 1 ms).")
            .exclusiveMin(),
        ParamDesc::integer(&SimParams::iterations, "iterations", "Passes", 1, 1, 100000,
                           "Passes over the path; learning controllers carry their weights from pass to pass "
                           "(seed 000 Tables 2-3)."),
        ParamDesc::real(&SimParams::settleTime, "settle_time_s", "Settle time", "s", 0, 0, 100,
                        "Extra time simulated after the reference reaches the end point (the reference "
                        "stays there)."),
        ParamDesc::real(&SimParams::divergenceLimit, "divergence_limit_mm", "Divergence limit", "mm", 100, 0, 1e6,
                        "A run stops as unstable when a tracking error exceeds this.")
            .exclusiveMin(),
    };
    return m;
  }();
  return d;
}

const ModelDesc& feedDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "feed";
    m.type = "feed";
    m.label = "Feed";
    m.doc = "Programmed feed and speed profile of the interpolator.";
    m.params = {
        ParamDesc::real(&FeedParams::rate, "rate_mm_s", "Feed", "mm/s", 10, 0, 1e5,
                        "Programmed feed along the path (G-code F words override it per move).")
            .exclusiveMin().tune().log().req(),
        ParamDesc::choice(&FeedParams::profile, "profile", "Profile",
                          {{"constant", motion::Profile::Constant},
                           {"trapezoid", motion::Profile::Trapezoid},
                           {"scurve", motion::Profile::SCurve}},
                          motion::Profile::Constant,
                          "constant: full feed from the first sample (as in the papers); trapezoid: "
                          "acceleration-limited, from rest to rest; scurve: jerk-limited."),
        ParamDesc::real(&FeedParams::accel, "accel_mm_s2", "Acceleration", "mm/s^2", 500, 0, 1e7,
                        "Acceleration limit (trapezoid, scurve).")
            .exclusiveMin().log(),
        ParamDesc::real(&FeedParams::jerk, "jerk_mm_s3", "Jerk", "mm/s^3", 1e4, 0, 1e10, "Jerk limit (scurve).")
            .exclusiveMin().log(),
        ParamDesc::choice(&FeedParams::interpolation, "interpolation", "Interpolation",
                          {{"arclength", motion::StepMode::ArcLength},
                           {"taylor1", motion::StepMode::Taylor1},
                           {"taylor2", motion::StepMode::Taylor2}},
                          motion::StepMode::ArcLength,
                          "arclength: knot k at arc length s(kT) exactly; taylor1/taylor2: parametric "
                          "interpolation by first/second-order Taylor steps of the curve parameter."),
        ParamDesc::real(&FeedParams::chordTolerance, "chord_tolerance_mm", "Chord tolerance", "mm", 0, 0, 10,
                        "If > 0, the feed is lowered where a step's chord error k ds^2/8 would exceed it."),
        ParamDesc::real(&FeedParams::cornerStopDeg, "corner_stop_deg", "Corner stop angle", "deg", 1, 0, 180,
                        "trapezoid/scurve: exact stop at tangent jumps larger than this."),
        ParamDesc::real(&FeedParams::rapid, "rapid_mm_s", "Rapid feed", "mm/s", 0, 0, 1e5,
                        "Feed of rapid moves when a G-code path simulates them (0 = the feed)."),
    };
    return m;
  }();
  return d;
}

const ModelDesc& disturbanceDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "disturbance";
    m.type = "disturbance";
    m.label = "Disturbance";
    m.doc = "External load on the axes besides friction (friction belongs to the plant models).";
    m.params = {
        ParamDesc::real(&DisturbanceParams::force, "cutting_force_n", "Cutting force", "N", 0, 0, 1e6,
                        "Constant cutting force D_c at a fixed angle to the path tangent (seed 001 eq 5)."),
        ParamDesc::real(&DisturbanceParams::kc, "kc", "K_c", "N/(mm/s)^gamma", 0, 0, 1e6,
                        "Feed-dependent cutting force D_c = K_c f^gamma, f the feed in mm/s (seed 001 eqs 3-5); "
                        "added to cutting_force_n."),
        ParamDesc::real(&DisturbanceParams::exponent, "exponent", "gamma", "", 0.73, 0, 3, "Feed exponent gamma (seed 001 eq 3: typically 0.73)."),
        ParamDesc::real(&DisturbanceParams::angleDeg, "angle_deg", "Angle to tangent", "deg", 0, -360, 360,
                        "Direction of the force against the direction of travel, measured counter-clockwise "
                        "from the path tangent (0 = straight against the motion)."),
        ParamDesc::real(&DisturbanceParams::start, "start_s", "Starts at", "s", 0, 0, 1e6, "Time the force is switched on."),
        ParamDesc::real(&DisturbanceParams::inputGain, "input_gain", "Input gain", "input/N", 1, 0, 1e6,
                        "Converts newtons into the plant's input units (1 for mass_friction; for type1 the "
                        "force is expressed directly in input units)."),
    };
    return m;
  }();
  return d;
}

SimParams Scenario::simParams() const { return paramsFrom<SimParams>(simulationDesc(), sim); }
FeedParams Scenario::feedParams() const { return paramsFrom<FeedParams>(feedDesc(), feed); }
DisturbanceParams Scenario::disturbanceParams() const {
  return paramsFrom<DisturbanceParams>(disturbanceDesc(), disturbance);
}

std::vector<const ModelDesc*> pathTypeDescs() {
  std::vector<const ModelDesc*> out;
  const auto files = io::importPathDescs();
  for (const ModelDesc* d : geo::pathDescs()) {
    const ModelDesc* pick = d;
    for (const ModelDesc* f : files)
      if (f->type == d->type) pick = f;  // the reader's full key list
    out.push_back(pick);
  }
  return out;
}

}  // namespace cl
