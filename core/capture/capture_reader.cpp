#include "capture/capture_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace cl::capture {

namespace {

constexpr std::string_view kKeys[kColumns] = {"t", "xr", "yr", "zr", "x", "y", "z", "ux", "uy", "uz"};

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

// Walks the text line by line without copying it.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t e = text_.find('\n', pos_);
    if (e == std::string_view::npos) e = text_.size();
    line = text_.substr(pos_, e - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = e + 1;
    ++lineNo_;
    return true;
  }
  int lineNo() const { return lineNo_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int lineNo_ = 0;
};

bool blank(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return c == ' ' || c == '\t'; });
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return s;
}

// Header names split at `delim`.
std::vector<std::string> splitHeader(std::string_view line, char delim) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (true) {
    std::size_t e = line.find(delim, i);
    out.emplace_back(trim(line.substr(i, e == std::string_view::npos ? std::string_view::npos : e - i)));
    if (e == std::string_view::npos) break;
    i = e + 1;
  }
  return out;
}

struct Layout {
  char delim = ',';          // 0 = any run of blanks
  int slot[kColumns];        // file column of each capture column, -1 = absent
  int maxCol = -1;           // largest file column needed
  std::vector<signed char> dest;  // per file column: capture column or -1
};

class Parser {
 public:
  Parser(std::string_view text, const CaptureSpec& spec) : text_(text), spec_(spec), lines_(text) {
    out_.file = spec.file;
  }

  CaptureData run() {
    std::vector<std::string> header;
    std::string_view line;
    int headerLine = 0;
    double periodFromFile = 0.0;
    switch (spec_.format) {
      case Format::Halsampler:
        lay_.delim = 0;
        break;
      case Format::Halscope: {
        if (!lines_.next(line)) fail(1, 1, "empty halscope file");
        long long ns = 0;
        constexpr std::string_view pre = "# Sampling period is ";
        std::string_view rest = line.substr(std::min(line.size(), pre.size()));
        auto r = std::from_chars(rest.data(), rest.data() + rest.size(), ns);
        if (line.rfind(pre, 0) != 0 || r.ec != std::errc() || std::string_view(r.ptr, static_cast<std::size_t>(rest.data() + rest.size() - r.ptr)) != " ns" ||
            ns <= 0)
          fail(1, 1, "a halscope log starts with '# Sampling period is N ns'");
        periodFromFile = static_cast<double>(ns) * 1e-9;
        if (!lines_.next(line)) fail(2, 1, "halscope log has no channel-name line");
        headerLine = 2;
        lay_.delim = ';';
        header = splitHeader(line, ';');
        break;
      }
      case Format::Csv:
      case Format::Trace:
        while (lines_.next(line)) {
          if (blank(line) || line.front() == '#') continue;
          headerLine = lines_.lineNo();
          lay_.delim = line.find('\t') != std::string_view::npos   ? '\t'
                       : line.find(';') != std::string_view::npos ? ';'
                                                                   : ',';
          if (spec_.format == Format::Trace) lay_.delim = ',';
          header = splitHeader(line, lay_.delim);
          break;
        }
        if (header.empty()) fail(1, 1, "no header line (the first line names the columns)");
        break;
    }
    T_ = spec_.samplingTime > 0 ? spec_.samplingTime : periodFromFile;
    if (spec_.format == Format::Halscope && periodFromFile > 0) T_ = periodFromFile;
    resolveColumns(header, headerLine);
    readRows();
    finish();
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(int line, int col, const std::string& msg) const {
    throw InputError(SourceLoc{spec_.file, line, col}, msg);
  }
  [[noreturn]] void failSpec(const SourceLoc& loc, const std::string& msg) const {
    throw InputError(loc.file.empty() ? spec_.columnsLoc : loc, msg);
  }

  void resolveColumns(const std::vector<std::string>& header, int headerLine) {
    std::array<ColumnRef, kColumns> cols = spec_.columns;
    const bool anyGiven = std::any_of(cols.begin(), cols.end(), [](const ColumnRef& c) { return c.given; });
    if (spec_.format == Format::Trace && anyGiven)
      failSpec(spec_.columnsLoc, "format \"trace\" reads trace.csv by its own column names; leave out \"columns\"");
    if (!anyGiven) {
      if (header.empty())
        failSpec(spec_.columnsLoc, "a headerless capture (halsampler) needs \"columns\" with indices");
      // The conventional names (SPEC section 10), where the header has them.
      for (int c = 0; c < kColumns; ++c) {
        if (std::find(header.begin(), header.end(), kKeys[c]) == header.end()) continue;
        cols[c].given = true;
        cols[c].name = std::string(kKeys[c]);
      }
    }
    for (int c = 0; c < kColumns; ++c) {
      lay_.slot[c] = -1;
      const ColumnRef& r = cols[c];
      if (!r.given) continue;
      if (r.byIndex) {
        if (r.index < 0) failSpec(r.loc, "column index must be >= 0");
        if (!header.empty() && r.index >= static_cast<int>(header.size()))
          failSpec(r.loc, "column " + std::string(kKeys[c]) + ": index " + std::to_string(r.index) +
                              " but the header has " + std::to_string(header.size()) + " columns");
        lay_.slot[c] = r.index;
      } else {
        if (header.empty())
          failSpec(r.loc, "column " + std::string(kKeys[c]) + ": a headerless halsampler file has no names; give a 0-based index");
        auto it = std::find(header.begin(), header.end(), r.name);
        if (it == header.end()) {
          if (!anyGiven) continue;
          failSpec(r.loc, "column " + std::string(kKeys[c]) + ": no column named '" + r.name + "' in the header of " +
                              spec_.file);
        }
        lay_.slot[c] = static_cast<int>(it - header.begin());
      }
    }
    // Which axes: commanded and actual must come in pairs.
    const SourceLoc where = anyGiven ? spec_.columnsLoc : SourceLoc{spec_.file, std::max(headerLine, 1), 1};
    auto has = [&](int c) { return lay_.slot[c] >= 0; };
    if (!has(kXr) && !has(kYr) && !has(kZr))
      throw InputError(where, "no commanded position columns (xr, yr): the contour error needs the commanded path");
    if (!has(kX) && !has(kY) && !has(kZ))
      throw InputError(where, "no actual position columns (x, y)");
    for (int a = 0; a < 3; ++a) {
      const char* n = kKeys[kX + a].data();
      if (has(kXr + a) != has(kX + a))
        throw InputError(where, std::string("mismatched axes: ") + (has(kXr + a) ? "commanded " : "actual ") + n +
                                    " is given but " + (has(kXr + a) ? "actual " : "commanded ") + n +
                                    " is not (every axis needs both)");
    }
    if (!has(kX) || !has(kY))
      throw InputError(where, "mismatched axes: x and y (commanded and actual) are required");
    out_.naxes = has(kZ) ? 3 : 2;
    out_.hasU = has(kUx) || has(kUy) || has(kUz);
    if (out_.hasU)
      for (int a = 0; a < out_.naxes; ++a)
        if (!has(kUx + a))
          throw InputError(where, std::string("mismatched axes: drive input ") + kKeys[kUx + a].data() +
                                      " is missing while another axis has one");
    if (!has(kT) && !(T_ > 0))
      throw InputError(where, "no time column \"t\" and no sampling_time_s: the capture needs one of them");
    if (spec_.format == Format::Halsampler && has(kT) && !(T_ > 0))
      throw InputError(where, "halsampler: the \"t\" column is the sample number; give sampling_time_s too");
    for (int c = 0; c < kColumns; ++c) lay_.maxCol = std::max(lay_.maxCol, lay_.slot[c]);
    lay_.dest.assign(static_cast<std::size_t>(lay_.maxCol + 1), -1);
    for (int c = 0; c < kColumns; ++c)
      if (lay_.slot[c] >= 0) {
        if (lay_.dest[lay_.slot[c]] >= 0)
          failSpec(cols[c].loc, std::string("columns ") + kKeys[lay_.dest[lay_.slot[c]]].data() + " and " +
                                    kKeys[c].data() + " name the same file column");
        lay_.dest[lay_.slot[c]] = static_cast<signed char>(c);
      }
  }

  void readRows() {
    // One reservation from the text size: no per-row allocation.
    const std::size_t guess = static_cast<std::size_t>(std::count(text_.begin(), text_.end(), '\n')) + 1;
    auto reserve = [&](std::vector<double>& v) { v.reserve(guess); };
    reserve(out_.t);
    out_.line.reserve(guess);
    for (int a = 0; a < out_.naxes; ++a) {
      reserve(out_.ref[a]);
      reserve(out_.pos[a]);
      if (out_.hasU) reserve(out_.u[a]);
    }
    double row[kColumns] = {};
    int tCol = 1;
    const bool timeCol = lay_.slot[kT] >= 0;
    std::string_view line;
    double prevT = -std::numeric_limits<double>::infinity();
    while (lines_.next(line)) {
      if (line.empty() || blank(line)) continue;
      if (line.front() == '#') continue;  // halscope "# Position:", comments
      const int ln = lines_.lineNo();
      const char* p = line.data();
      const char* end = p + line.size();
      const char* lineStart = p;
      int col = 0;
      while (col <= lay_.maxCol) {
        if (lay_.delim == 0)
          while (p < end && (*p == ' ' || *p == '\t')) ++p;
        const char* f = p;
        if (f >= end && lay_.delim == 0) break;
        const int d = lay_.dest[static_cast<std::size_t>(col)];
        // Blanks around a number, but never the delimiter itself (TAB files).
        auto blankChar = [&](char ch) { return ch == ' ' || ch == '\r' || (ch == '\t' && lay_.delim != '\t'); };
        if (d >= 0) {
          while (p < end && blankChar(*p)) ++p;
          if (p < end && *p == '+') ++p;
          double v = 0;
          auto r = std::from_chars(p, end, v);
          if (r.ec != std::errc())
            fail(ln, static_cast<int>(p - lineStart) + 1,
                 std::string("column ") + kKeys[d].data() + ": not a number");
          if (!std::isfinite(v))
            fail(ln, static_cast<int>(p - lineStart) + 1,
                 std::string("column ") + kKeys[d].data() + ": value is not finite (NaN or inf)");
          if (d == kT) tCol = static_cast<int>(p - lineStart) + 1;
          row[d] = v;
          p = r.ptr;
          while (p < end && blankChar(*p)) ++p;
          if (p < end && lay_.delim != 0 && *p != lay_.delim)
            fail(ln, static_cast<int>(p - lineStart) + 1,
                 std::string("column ") + kKeys[d].data() + ": unexpected text after the number");
        } else if (lay_.delim == 0) {
          while (p < end && *p != ' ' && *p != '\t') ++p;
        } else {
          while (p < end && *p != lay_.delim) ++p;
        }
        ++col;
        if (col > lay_.maxCol) break;
        if (lay_.delim != 0) {
          if (p >= end) break;
          ++p;  // the delimiter
        }
      }
      if (col <= lay_.maxCol)
        fail(ln, static_cast<int>(line.size()) + 1,
             "row has " + std::to_string(col) + " columns, the capture needs " + std::to_string(lay_.maxCol + 1));
      const std::size_t k = out_.t.size();
      double t;
      if (!timeCol) t = static_cast<double>(k) * T_;
      else if (spec_.format == Format::Halsampler) t = row[kT] * T_;
      else t = row[kT] * spec_.timeScale;
      if (t < prevT)
        fail(ln, timeCol ? tCol : 1,
             "time goes backwards (" + num(t) + " s after " + num(prevT) + " s); the rows must be in time order");
      prevT = t;
      out_.t.push_back(t);
      out_.line.push_back(ln);
      for (int a = 0; a < out_.naxes; ++a) {
        out_.ref[a].push_back(row[kXr + a] * spec_.lengthScale);
        out_.pos[a].push_back(row[kX + a] * spec_.lengthScale);
        if (out_.hasU) out_.u[a].push_back(row[kUx + a]);
      }
    }
    if (out_.t.size() < 2) fail(lines_.lineNo(), 1, "the capture has fewer than two samples");
  }

  void warn(int line, std::string msg) {
    ++warnCount_;
    if (out_.warnings.size() < CaptureData::kMaxWarnings)
      out_.warnings.push_back(Warning{SourceLoc{spec_.file, line, 1}, std::move(msg)});
  }

  void finish() {
    const std::size_t n = out_.t.size();
    // trace.csv always has zr and z; a planar run writes them as 0.
    if (spec_.format == Format::Trace && out_.naxes == 3) {
      auto zero = [](const std::vector<double>& v) { return std::all_of(v.begin(), v.end(), [](double x) { return x == 0; }); };
      if (zero(out_.ref[2]) && zero(out_.pos[2])) {
        out_.naxes = 2;
        out_.ref[2].clear();
        out_.pos[2].clear();
        out_.u[2].clear();
      }
    }
    if (T_ > 0) {
      out_.nominalT = T_;
    } else {
      std::vector<double> dt(n - 1);
      for (std::size_t k = 1; k < n; ++k) dt[k - 1] = out_.t[k] - out_.t[k - 1];
      std::nth_element(dt.begin(), dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2), dt.end());
      out_.nominalT = dt[dt.size() / 2];
    }
    if (!(out_.nominalT > 0))
      fail(out_.line[0], 1, "the time stamps do not advance (median step is 0)");
    for (std::size_t k = 1; k < n; ++k) {
      const double dt = out_.t[k] - out_.t[k - 1];
      if (dt == 0) warn(out_.line[k], "duplicate time stamp " + num(out_.t[k]) + " s (same as the row before)");
      else if (dt > 1.5 * out_.nominalT)
        warn(out_.line[k], "gap of " + num(dt) + " s before this row (sampling period " + num(out_.nominalT) + " s)");
    }
    if (warnCount_ > out_.warnings.size())
      out_.warnings.push_back(Warning{SourceLoc{spec_.file, 0, 0},
                                      std::to_string(warnCount_ - out_.warnings.size()) + " more time-stamp warnings"});
  }

  std::string_view text_;
  const CaptureSpec& spec_;
  Lines lines_;
  Layout lay_;
  CaptureData out_;
  double T_ = 0.0;
  std::size_t warnCount_ = 0;
};

}  // namespace

std::string_view columnKey(int c) { return kKeys[c]; }

CaptureData parseCapture(std::string_view text, const CaptureSpec& spec) { return Parser(text, spec).run(); }

CaptureData readCapture(const CaptureSpec& spec) {
  std::ifstream in(spec.file, std::ios::binary);
  if (!in) throw InputError(spec.columnsLoc, "cannot read the capture data file '" + spec.file + "'");
  std::string text;
  in.seekg(0, std::ios::end);
  text.resize(static_cast<std::size_t>(in.tellg()));
  in.seekg(0);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  return parseCapture(text, spec);
}

}  // namespace cl::capture
