// Small scenario builders shared by the simulation tests.
#pragma once

#include <string>

#include "io/scenario_io.h"
#include "sim/simulation.h"

namespace cl::test {

// Two type-1 axes with P control (seed 001 semantics: velocity gain kp*K).
inline std::string type1Axes(double tauX, double kX, double tauY, double kY, double kp,
                             double coulombX = 0, double coulombY = 0) {
  auto axis = [&](double tau, double k, double c) {
    std::string s = R"({"plant": {"type": "type1", "time_constant_s": )" + std::to_string(tau) +
                    R"(, "gain_per_s": )" + std::to_string(k);
    if (c > 0) s += R"(, "coulomb": )" + std::to_string(c);
    s += R"(}, "controller": {"type": "pid", "kp": )" + std::to_string(kp) + R"(, "ki": 0, "kd": 0}})";
    return s;
  };
  return R"({"x": )" + axis(tauX, kX, coulombX) + R"(, "y": )" + axis(tauY, kY, coulombY) + "}";
}

inline io::LoadedScenario scenario(const std::string& path, double feed, const std::string& axes,
                                   const std::string& extra = "") {
  std::string text = R"({"name": "test", "sampling_time_s": 0.001, "path": )" + path +
                     R"(, "feed": {"rate_mm_s": )" + std::to_string(feed) + R"(}, "axes": )" + axes + extra + "}";
  return io::readScenarioText(text, "test.json");
}

}  // namespace cl::test
