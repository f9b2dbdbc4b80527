// Scenarios and helpers of the neuro-contouring tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "io/scenario_io.h"
#include "sim/simulation.h"

namespace cl::test {

// The X-Y axes of seed 000 Table 1: mass with friction, PID 5 / 20 / 0.01.
inline std::string seed000Axes(bool withZ = false) {
  std::string s =
      R"({"x": {"plant": {"type": "mass_friction", "mass_kg": 0.45, "viscous": 0.01, "coulomb_n": 3, "static_n": 1, "stribeck": 2},
               "controller": {"type": "pid", "kp": 5, "ki": 20, "kd": 0.01}},
         "y": {"plant": {"type": "mass_friction", "mass_kg": 0.65, "viscous": 0.01, "coulomb_n": 4, "static_n": 1.5, "stribeck": 2},
               "controller": {"type": "pid", "kp": 5, "ki": 20, "kd": 0.01}})";
  if (withZ)
    s += R"(, "z": {"plant": {"type": "mass_friction", "mass_kg": 0.8, "viscous": 0.01, "coulomb_n": 3, "static_n": 1, "stribeck": 2},
               "controller": {"type": "pid", "kp": 5, "ki": 20, "kd": 0.01}})";
  return s + "}";
}

inline const char* kCircle10 =
    R"({"type": "circle", "center": [0, 0], "radius": 10, "start_deg": 0, "ccw": true, "turns": 1})";
inline const char* kLine45 = R"({"type": "line", "from": [0, 0], "to": [50, 50]})";

// A scenario with the seed 000 axes; `contour` is the "contour" object or empty.
inline std::string neuroScenarioText(const std::string& path, double feed, const std::string& contour,
                                     int iterations = 1, const std::string& axes = seed000Axes(),
                                     const std::string& extra = "") {
  std::string text = R"({"name": "neuro test", "sampling_time_s": 0.001, "path": )" + path +
                     R"(, "feed": {"rate_mm_s": )" + std::to_string(feed) + R"(}, "axes": )" + axes +
                     R"(, "iterations": )" + std::to_string(iterations);
  if (!contour.empty()) text += R"(, "contour": )" + contour;
  return text + extra + "}";
}
inline io::LoadedScenario neuroScenario(const std::string& path, double feed, const std::string& contour,
                                        int iterations = 1, const std::string& axes = seed000Axes(),
                                        const std::string& extra = "") {
  return io::readScenarioText(neuroScenarioText(path, feed, contour, iterations, axes, extra), "neuro_test.json");
}

// {"estimator": "knot_point", "controller": {"type": "neuro", <params>}}
inline std::string neuro(const std::string& params = "") {
  return R"({"estimator": "knot_point", "controller": {"type": "neuro")" + (params.empty() ? "" : ", " + params) +
         "}}";
}

inline SimResult run(const io::LoadedScenario& ls) { return simulate(ls.scenario, *ls.path); }

inline io::LoadedScenario preset(const std::string& name) {
  return io::readScenarioFile(std::string(CONTOURLAB_SOURCE_DIR) + "/resources/scenarios/papers/" + name);
}

// A fresh folder under the system temp folder, removed at destruction.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag) {
    // Named after the running test: ctest runs tests in parallel processes.
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path = std::filesystem::temp_directory_path() /
           ("contourlab_neuro_" + tag + "_" + std::string(info ? info->name() : "none"));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

}  // namespace cl::test
