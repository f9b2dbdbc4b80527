// Cutting tests: conditions plus measured average forces, read from CSV like
// resources/data/cutting_tests_lee1998.csv (seed 003 Tables 2 and 3).
//
// Format: '#' lines are comments, blank lines are skipped, the first other line is
// the header. Required columns (any order): test, diameter_mm, flutes,
// radial_depth_mm, axial_depth_mm, spindle_rpm, feed_mm_min, fx_n, fy_n; optional:
// milling (down | up, default down). Every problem is an InputError at its
// FILE:LINE:COL.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "cutting/end_mill.h"
#include "util/error.h"

namespace cl::cutting {

struct CuttingTest {
  std::string id;  // the "test" cell (the paper's test number)
  int line = 0;    // line of the row in its file
  CuttingConditions cond;
  double fxN = 0.0;  // measured average Fx, N
  double fyN = 0.0;  // measured average Fy, N
};

struct TestSet {
  std::string fileName;
  std::vector<CuttingTest> tests;
};

TestSet parseTestsCsv(std::string_view text, const std::string& fileName);
// Reads a file; an unreadable file is an InputError naming it.
TestSet loadTestsCsv(const std::string& path);

}  // namespace cl::cutting
