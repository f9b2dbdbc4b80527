#include "gcode/dxf_check.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>

#include "util/error.h"

namespace cl::gcode {

namespace {

std::string_view trim(std::string_view s, std::size_t& lead) {
  lead = 0;
  while (lead < s.size() && (s[lead] == ' ' || s[lead] == '\t')) ++lead;
  std::size_t e = s.size();
  while (e > lead && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  return s.substr(lead, e - lead);
}

bool isInt(std::string_view s) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  long long v = 0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size();
}

bool isReal(std::string_view s) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  double v = 0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(v);
}

// Group code ranges of the DXF reference for real and integer values.
bool realCode(long c) {
  return (c >= 10 && c <= 59) || (c >= 110 && c <= 149) || (c >= 210 && c <= 239) || (c >= 460 && c <= 469) ||
         (c >= 1010 && c <= 1059);
}
bool intCode(long c) {
  return (c >= 60 && c <= 99) || (c >= 170 && c <= 179) || (c >= 270 && c <= 289) || (c >= 370 && c <= 389) ||
         (c >= 400 && c <= 409) || (c >= 1060 && c <= 1071);
}

}  // namespace

void checkDxfText(const std::string& path, const std::string& text) {
  auto fail = [&](int line, int col, const std::string& msg) { throw InputError(SourceLoc{path, line, col}, msg); };
  if (text.empty()) fail(0, 0, "empty file: not a DXF drawing");
  if (text.rfind("AutoCAD Binary DXF", 0) == 0)
    fail(1, 1, "binary DXF is not supported: save the drawing as ASCII DXF");
  std::size_t pos = 0;
  int line = 0;
  auto next = [&](std::string_view& out) {
    if (pos >= text.size()) return false;
    const void* nl = std::memchr(text.data() + pos, '\n', text.size() - pos);
    std::size_t e = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - text.data()) : text.size();
    out = std::string_view(text).substr(pos, e - pos);
    pos = e + 1;
    ++line;
    return true;
  };
  // dxflib sizes its arrays from the counts an entity declares (LWPOLYLINE 90
  // vertices, SPLINE 72 knots / 73 control points / 74 fit points, LEADER 76
  // vertices) before it reads them: a declared 2e13 vertices was a 2 GB allocation.
  // Each counted item takes at least one group (two lines), so a count above half
  // the file's lines is a lie, refused here with its place.
  std::size_t lines = 1;
  for (char ch : text) lines += ch == '\n';
  const long long maxCount = static_cast<long long>(lines / 2);
  std::string entity;
  std::string_view codeLine, valueLine;
  while (next(codeLine)) {
    std::size_t lead = 0;
    std::string_view code = trim(codeLine, lead);
    if (code.empty() && pos >= text.size()) break;  // a final empty line
    if (!isInt(code))
      fail(line, static_cast<int>(lead) + 1,
           "not a DXF file or damaged: group code '" + std::string(code.substr(0, 40)) + "' is not an integer");
    long c = std::strtol(std::string(code).c_str(), nullptr, 10);
    int codeLineNo = line;
    if (!next(valueLine)) fail(codeLineNo, 1, "truncated DXF: group code " + std::string(code) + " has no value");
    std::string_view value = trim(valueLine, lead);
    if (realCode(c) && !isReal(value))
      fail(line, static_cast<int>(lead) + 1,
           "bad number '" + std::string(value.substr(0, 40)) + "' for DXF group code " + std::to_string(c));
    if (intCode(c) && !isInt(value))
      fail(line, static_cast<int>(lead) + 1,
           "bad integer '" + std::string(value.substr(0, 40)) + "' for DXF group code " + std::to_string(c));
    if (c == 0 && value == "EOF") {
      // dxflib reads on past EOF to the end of the file, unchecked (a SPLINE there
      // once declared 8.9e18 control points): after EOF only padding may follow
      // (blank lines, NUL, DOS ^Z).
      for (std::size_t i = std::min(pos, text.size()); i < text.size(); ++i) {
        const char ch = text[i];
        if (ch == '\n') ++line;
        if (ch != '\n' && ch != '\r' && ch != ' ' && ch != '\t' && ch != '\0' && ch != '\x1a')
          fail(line + 1, 1, "text after '0 / EOF': the drawing ends at EOF (line " + std::to_string(line) + ")");
      }
      return;
    }
    if (c == 0) entity = std::string(value.substr(0, 16));
    const bool counted = (entity == "LWPOLYLINE" && c == 90) || (entity == "SPLINE" && c >= 72 && c <= 74) ||
                         (entity == "LEADER" && c == 76);
    if (counted) {
      long long n = 0;
      std::string_view v = value;
      if (!v.empty() && v[0] == '+') v.remove_prefix(1);
      std::from_chars(v.data(), v.data() + v.size(), n);
      if (n < 0 || n > maxCount)
        fail(line, static_cast<int>(lead) + 1,
             entity + " declares " + std::string(value.substr(0, 24)) + " items (group code " + std::to_string(c) +
                 ") but the file has only " + std::to_string(lines) + " lines");
    }
  }
  fail(line, 1, "truncated DXF: the file ends without '0 / EOF'");
}

}  // namespace cl::gcode
