#include "cutting/test_data.h"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "cutting/num_text.h"

namespace cl::cutting {

namespace {

enum Col { Test, Diameter, Flutes, Radial, Axial, Rpm, Feed, Fx, Fy, Milling, NCols };

constexpr std::array<std::string_view, NCols> kNames = {
    "test", "diameter_mm", "flutes", "radial_depth_mm", "axial_depth_mm",
    "spindle_rpm", "feed_mm_min", "fx_n", "fy_n", "milling"};
constexpr int kRequired = Milling;  // columns before this one are required

struct Cell {
  std::string_view text;  // trimmed
  int col = 1;            // 1-based column of the trimmed text (or of the cell if empty)
};

// Splits one line at commas; columns count bytes from 1.
std::vector<Cell> splitCells(std::string_view line) {
  std::vector<Cell> cells;
  std::size_t start = 0;
  while (true) {
    std::size_t end = line.find(',', start);
    std::size_t stop = end == std::string_view::npos ? line.size() : end;
    std::size_t a = start, b = stop;
    while (a < b && (line[a] == ' ' || line[a] == '\t')) ++a;
    while (b > a && (line[b - 1] == ' ' || line[b - 1] == '\t')) --b;
    cells.push_back(Cell{line.substr(a, b - a), static_cast<int>(a) + 1});
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return cells;
}

std::string expectedList() {
  std::string s;
  for (int c = 0; c < NCols; ++c) s += (c ? ", " : "") + std::string(kNames[static_cast<std::size_t>(c)]);
  return s;
}

class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(int line, int col, const std::string& msg) const {
    throw InputError(SourceLoc{file_, line, col}, msg);
  }

  double number(const Cell& c, Col col, int line) const {
    std::string_view name = kNames[static_cast<std::size_t>(col)];
    if (c.text.empty()) fail(line, c.col, std::string(name) + " is empty");
    std::string_view t = c.text;
    if (t.front() == '+') t.remove_prefix(1);
    double v = 0.0;
    auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v))
      fail(line, c.col, std::string(name) + ": '" + std::string(c.text) + "' is not a number");
    return v;
  }

  double positive(const Cell& c, Col col, int line, const char* unit) const {
    double v = number(c, col, line);
    if (!(v > 0.0))
      fail(line, c.col, std::string(kNames[static_cast<std::size_t>(col)]) + " = " + numText(v) +
                            " must be > 0 " + unit);
    return v;
  }

  std::string file_;
};

}  // namespace

TestSet parseTestsCsv(std::string_view text, const std::string& fileName) {
  Reader rd(fileName);
  TestSet set;
  set.fileName = fileName;
  std::array<int, NCols> index;  // column of each field in the rows, -1 if absent
  index.fill(-1);
  std::size_t nHeader = 0;
  bool haveHeader = false;
  int headerLine = 0;
  std::unordered_map<std::string, int> seenIds;

  // A UTF-8 byte-order mark (spreadsheets write one) is not part of the header.
  std::size_t pos = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  int lineNo = 0;
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    std::string_view line = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line[first] == '#') continue;

    std::vector<Cell> cells = splitCells(line);
    if (!haveHeader) {
      haveHeader = true;
      headerLine = lineNo;
      nHeader = cells.size();
      for (std::size_t i = 0; i < cells.size(); ++i) {
        int found = -1;
        for (int c = 0; c < NCols; ++c)
          if (cells[i].text == kNames[static_cast<std::size_t>(c)]) found = c;
        if (found < 0)
          rd.fail(lineNo, cells[i].col,
                  "unknown column '" + std::string(cells[i].text) + "' (expected: " + expectedList() + ")");
        if (index[static_cast<std::size_t>(found)] >= 0)
          rd.fail(lineNo, cells[i].col, "duplicate column '" + std::string(cells[i].text) + "'");
        index[static_cast<std::size_t>(found)] = static_cast<int>(i);
      }
      for (int c = 0; c < kRequired; ++c)
        if (index[static_cast<std::size_t>(c)] < 0)
          rd.fail(lineNo, 1, "missing column '" + std::string(kNames[static_cast<std::size_t>(c)]) + "' in the header");
      continue;
    }

    if (cells.size() > nHeader)
      rd.fail(lineNo, cells[nHeader].col,
              "row has " + std::to_string(cells.size()) + " cells, the header has " + std::to_string(nHeader));
    if (cells.size() < nHeader)
      rd.fail(lineNo, static_cast<int>(line.size()) + 1,
              "row has " + std::to_string(cells.size()) + " cells, the header has " + std::to_string(nHeader));
    auto cell = [&](Col c) -> const Cell& { return cells[static_cast<std::size_t>(index[static_cast<std::size_t>(c)])]; };

    CuttingTest t;
    t.line = lineNo;
    const Cell& id = cell(Test);
    if (id.text.empty()) rd.fail(lineNo, id.col, "test is empty");
    t.id = std::string(id.text);
    auto [it, fresh] = seenIds.emplace(t.id, lineNo);
    if (!fresh) rd.fail(lineNo, id.col, "duplicate test '" + t.id + "' (first on line " + std::to_string(it->second) + ")");

    CuttingConditions& c = t.cond;
    c.diameterMm = rd.positive(cell(Diameter), Diameter, lineNo, "mm");
    double flutes = rd.number(cell(Flutes), Flutes, lineNo);
    if (flutes != std::floor(flutes) || flutes < 1.0 || flutes > 1000.0)
      rd.fail(lineNo, cell(Flutes).col, "flutes = " + std::string(cell(Flutes).text) + " must be a whole number >= 1");
    c.flutes = static_cast<int>(flutes);
    c.radialDepthMm = rd.positive(cell(Radial), Radial, lineNo, "mm");
    if (c.radialDepthMm > c.diameterMm)
      rd.fail(lineNo, cell(Radial).col,
              "radial_depth_mm = " + numText(c.radialDepthMm) + " is larger than the diameter " + numText(c.diameterMm));
    c.axialDepthMm = rd.positive(cell(Axial), Axial, lineNo, "mm");
    c.spindleRpm = rd.positive(cell(Rpm), Rpm, lineNo, "rpm");
    c.feedMmMin = rd.positive(cell(Feed), Feed, lineNo, "mm/min");
    t.fxN = rd.number(cell(Fx), Fx, lineNo);
    t.fyN = rd.number(cell(Fy), Fy, lineNo);
    if (index[Milling] >= 0) {
      const Cell& m = cell(Milling);
      if (m.text == "down") c.mode = MillingMode::Down;
      else if (m.text == "up") c.mode = MillingMode::Up;
      else rd.fail(lineNo, m.col, "milling = '" + std::string(m.text) + "' must be down or up");
    }
    set.tests.push_back(std::move(t));
  }
  if (!haveHeader) rd.fail(0, 0, "no header line (expected: " + expectedList() + ")");
  if (set.tests.empty()) rd.fail(headerLine, 1, "no tests after the header");
  return set;
}

TestSet loadTestsCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLoc{path, 0, 0}, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseTestsCsv(ss.str(), path);
}

}  // namespace cl::cutting
