// Helpers shared by the G-code tests.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "gcode/gcode.h"

namespace cl::gcode::testing {

inline Program run(const std::string& text, const GcodeOptions& o = {}) { return readGcode(text, "p.ngc", o); }

// The formatted error of running `text`, or "" when it runs.
inline std::string err(const std::string& text, const GcodeOptions& o = {}) {
  try {
    run(text, o);
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "";
}

inline ::testing::AssertionResult near3(const Vec3& a, const Vec3& b, double tol = 1e-9) {
  if ((a - b).norm() <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "[" << a.transpose() << "] vs [" << b.transpose() << "]";
}

}  // namespace cl::gcode::testing
