// Numbers as text for tables (Markdown, CSV) that people read.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace cl {

// `digits` significant digits in %g style; empty for NaN and infinities (a blank
// table cell, not "nan").
inline std::string formatSignificant(double v, int digits) {
  if (!std::isfinite(v)) return "";
  char b[48];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

}  // namespace cl
