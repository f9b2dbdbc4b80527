// Helpers of the tune tests: TUNE.json files written into a fresh folder.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "tune/tune.h"

namespace cl::tune::testing {

inline std::string paperScenario(const std::string& name) {
  return std::string(CONTOURLAB_SOURCE_DIR) + "/resources/scenarios/papers/" + name;
}

// Writes `text` as DIR/name.tune.json in a folder of its own and returns its path.
inline std::string writeTune(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("contourlab_tune_test_" + name);
  std::filesystem::create_directories(dir);
  const auto file = dir / (name + ".tune.json");
  std::ofstream(file) << text;
  return file.string();
}

// The seed 001 Table 5 circle with the variables given (a JSON array text).
inline std::string circleTune(const std::string& variables, const std::string& extra = "") {
  return "{\"scenarios\": [\"" + paperScenario("seed001_table5_circle_ccc.json") + "\"],\n \"variables\": " +
         variables + ",\n \"objective\": \"peak\"" + extra + "}\n";
}

}  // namespace cl::tune::testing
