#include "gcode/csv_reader.h"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>

#include "gcode/spline_math.h"

namespace cl::gcode {

namespace {

struct Cell {
  std::string_view text;
  int col;  // 1-based column of the cell's first character
};

void splitCells(std::string_view line, std::vector<Cell>& cells) {
  cells.clear();
  std::size_t start = 0;
  while (true) {
    std::size_t comma = line.find(',', start);
    std::string_view raw = line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    std::size_t lead = 0;
    while (lead < raw.size() && (raw[lead] == ' ' || raw[lead] == '\t')) ++lead;
    std::size_t end = raw.size();
    while (end > lead && (raw[end - 1] == ' ' || raw[end - 1] == '\t' || raw[end - 1] == '\r')) --end;
    cells.push_back(Cell{raw.substr(lead, end - lead), static_cast<int>(start + lead) + 1});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

bool parseNumber(std::string_view s, double& v) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(v);
}

std::string lowerCopy(std::string_view s) {
  std::string o(s);
  if (o.size() >= 2 && o.front() == '"' && o.back() == '"') o = o.substr(1, o.size() - 2);
  for (char& c : o)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return o;
}

}  // namespace

Program readCsvText(const std::string& text, const std::string& file, const CsvOptions& opt) {
  auto fail = [&](int line, int col, const std::string& msg) { throw InputError(SourceLoc{file, line, col}, msg); };
  std::vector<Vec3> pts;
  std::vector<int> lines;
  std::vector<Cell> cells;
  std::array<int, 3> column{0, 1, -1};  // cell index of x, y, z (-1 = absent)
  std::size_t width = 0;                 // cells per row, fixed by the header or the first row
  bool first = true;
  std::size_t pos = 0;
  int lineNo = 0;
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    std::string_view line = std::string_view(text).substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    pos = nl == std::string::npos ? text.size() + 1 : nl + 1;
    ++lineNo;
    std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    splitCells(line, cells);
    if (first) {
      first = false;
      double dummy = 0;
      bool header = false;
      for (const Cell& c : cells) header = header || !parseNumber(c.text, dummy);
      if (header) {
        column = {-1, -1, -1};
        for (std::size_t i = 0; i < cells.size(); ++i) {
          std::string name = lowerCopy(cells[i].text);
          int k = name == "x" ? 0 : name == "y" ? 1 : name == "z" ? 2 : -1;
          if (k < 0) fail(lineNo, cells[i].col, "unknown column '" + std::string(cells[i].text) + "' (expected x, y and optionally z)");
          if (column[static_cast<std::size_t>(k)] >= 0) fail(lineNo, cells[i].col, "column '" + name + "' appears twice");
          column[static_cast<std::size_t>(k)] = static_cast<int>(i);
        }
        if (column[0] < 0 || column[1] < 0) fail(lineNo, 1, "the header needs columns x and y");
        width = cells.size();
        continue;
      }
      if (cells.size() < 2 || cells.size() > 3)
        fail(lineNo, 1, "a row needs 2 or 3 cells (x,y or x,y,z), this one has " + std::to_string(cells.size()));
      width = cells.size();
      if (width == 3) column[2] = 2;
    }
    if (cells.size() != width)
      fail(lineNo, cells.size() > width ? cells[width].col : 1,
           "this row has " + std::to_string(cells.size()) + " cells, expected " + std::to_string(width));
    Vec3 p = Vec3::Zero();
    static const char* names[] = {"x", "y", "z"};
    for (std::size_t k = 0; k < 3; ++k) {
      int ci = column[k];
      if (ci < 0) continue;
      const Cell& c = cells[static_cast<std::size_t>(ci)];
      if (c.text.empty()) fail(lineNo, c.col, std::string("empty cell in column ") + names[k]);
      if (!parseNumber(c.text, p[static_cast<Eigen::Index>(k)]))
        fail(lineNo, c.col, "bad number '" + std::string(c.text) + "' in column " + names[k]);
    }
    p *= opt.mmPerUnit;
    if (!pts.empty() && (p - pts.back()).norm() <= 1e-9) fail(lineNo, 1, "this point repeats the previous one");
    pts.push_back(p);
    lines.push_back(lineNo);
  }
  if (pts.size() < 2) fail(1, 1, "a CSV path needs at least 2 points, found " + std::to_string(pts.size()));
  if (opt.closed && (pts.front() - pts.back()).norm() > 1e-9) {
    pts.push_back(pts.front());
    lines.push_back(lines.front());
  }
  Program out;
  out.files.push_back(file);
  if (opt.spline) {
    Move m;
    m.kind = MoveKind::Spline;
    m.line = lines.front();
    m.from = pts.front();
    m.to = pts.back();
    out.splines.push_back(interpolateSpline(pts));
    out.moves.push_back(m);
    return out;
  }
  for (std::size_t i = 1; i < pts.size(); ++i) {
    Move m;
    m.kind = MoveKind::Line;
    m.line = lines[i];
    m.from = pts[i - 1];
    m.to = pts[i];
    out.moves.push_back(m);
  }
  return out;
}

Program readCsvPath(const std::string& path, const CsvOptions& opt) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLoc{path, 0, 0}, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return readCsvText(ss.str(), path, opt);
}

}  // namespace cl::gcode
