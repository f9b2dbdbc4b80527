// Shared fixtures of the cutting tests.
#pragma once

#include <string>

#include "cutting/test_data.h"

namespace cl::cutting::testing {

inline std::string sourcePath(const std::string& rel) { return std::string(CONTOURLAB_SOURCE_DIR) + "/" + rel; }

// The 18 published tests of seed 003 Tables 2 and 3 as shipped in resources/data.
inline const TestSet& lee1998Tests() {
  static const TestSet set = loadTestsCsv(sourcePath("resources/data/cutting_tests_lee1998.csv"));
  return set;
}

inline const CuttingTest& lee1998Test(int number) {
  for (const auto& t : lee1998Tests().tests)
    if (t.id == std::to_string(number)) return t;
  throw std::out_of_range("no test " + std::to_string(number));
}

// Runs `f` and returns the formatted InputError it throws ("" if none).
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "";
}

}  // namespace cl::cutting::testing
