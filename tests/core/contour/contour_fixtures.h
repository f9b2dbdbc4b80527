// Scenario text for the contour-controller tests.
#pragma once

#include <string>

#include "io/scenario_io.h"
#include "sim/simulation.h"

namespace cl::test {

// The X-Y axes of seed 001 Table 2 (type-1 drives, PD 5 / 0.1; no friction so that
// runs are linear) or of seed 002 Table 1 (P 1).
inline std::string seed001Axes() {
  return R"({"x": {"plant": {"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10.0},
                   "controller": {"type": "pid", "kp": 5, "ki": 0, "kd": 0.1}},
             "y": {"plant": {"type": "type1", "time_constant_s": 0.065, "gain_per_s": 11.5},
                   "controller": {"type": "pid", "kp": 5, "ki": 0, "kd": 0.1}}})";
}
inline std::string seed002Axes(bool withZ = false) {
  std::string s = R"({"x": {"plant": {"type": "type1", "time_constant_s": 0.035, "gain_per_s": 10.3},
                   "controller": {"type": "pid", "kp": 1, "ki": 0, "kd": 0}},
             "y": {"plant": {"type": "type1", "time_constant_s": 0.030, "gain_per_s": 10.0},
                   "controller": {"type": "pid", "kp": 1, "ki": 0, "kd": 0}})";
  if (withZ)
    s += R"(, "z": {"plant": {"type": "type1", "time_constant_s": 0.040, "gain_per_s": 10.0},
                   "controller": {"type": "pid", "kp": 1, "ki": 0, "kd": 0}})";
  return s + "}";
}

// `contour` is the JSON of the "contour" block or empty for none.
inline io::LoadedScenario scenario(const std::string& path, double feed, const std::string& axes,
                                   const std::string& contour = "", const std::string& extra = "") {
  std::string text = R"({"name": "test", "sampling_time_s": 0.001, "path": )" + path +
                     R"(, "feed": {"rate_mm_s": )" + std::to_string(feed) + R"(}, "axes": )" + axes;
  if (!contour.empty()) text += R"(, "contour": )" + contour;
  return io::readScenarioText(text + extra + "}", "test.json");
}

inline SimResult run(const io::LoadedScenario& ls) { return simulate(ls.scenario, *ls.path); }

}  // namespace cl::test
