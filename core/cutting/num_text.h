// Short number text for messages and CSV cells, independent of the C locale (the
// GUI's Qt may set a locale whose decimal mark is a comma).
#pragma once

#include <charconv>
#include <string>

namespace cl::cutting {

// `digits` significant digits, "%g" style: 4047.12, 0.5076, 1e-05.
inline std::string numText(double v, int digits = 6) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
  return std::string(buf, r.ptr);
}

// Rounds to `digits` significant digits (for JSON output that stays readable and
// does not echo the last bits of a floating-point sum).
inline double roundSig(double v, int digits = 6) {
  std::string s = numText(v, digits);
  double out = v;
  std::from_chars(s.data(), s.data() + s.size(), out);
  return out;
}

}  // namespace cl::cutting
