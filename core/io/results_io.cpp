#include "io/results_io.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <sstream>

namespace cl::io {

namespace {

// Numbers go through std::to_chars / std::from_chars, never printf/strtod: those
// follow the C locale, which Qt sets from the environment (a German desktop would
// write "0,0037").
double round10(double v) {
  if (!std::isfinite(v) || v == 0) return v;
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 10);
  double out = v;
  std::from_chars(buf, r.ptr, out);
  return out;
}


Json statsJson(const ErrorStats& e) {
  return Json{{"peak_mm", round10(e.peak)},
              {"mean_mm", round10(e.mean)},
              {"rms_mm", round10(e.rms)},
              {"ise_mm2", round10(e.ise)}};
}

}  // namespace

// Ten significant digits as printf("%.10g") prints them. Most values take the
// digits from one long-double multiplication (tenDigits below, several times faster
// than any string conversion); the rest (near a rounding tie, tiny or huge
// magnitudes) come from the shortest round-trip form (std::to_chars without a
// precision) rounded to 10. That equals rounding the exact binary value unless the
// shortest form has 11 digits ending in 5 (a tie in decimal that may not be one in
// binary): then the exact conversion decides. With 12 or more shortest digits no
// 10-digit rounding boundary (11 digits) can lie between the value and its shortest
// form, which is the shortest of all round-tripping strings; with 10 or fewer the
// form is its own 10-digit rounding. (All this for normal doubles; the rest take the
// exact path.) tests/core/sim/test_number_format.cpp compares with to_chars.
namespace {

// Powers of ten that are exact doubles (10^22 is the last one).
constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// The 10 significant digits of a (> 0) with its decimal exponent e, without a string
// conversion: s = a * 10^(9-e) as an unevaluated sum hi + lo (the product's exact
// residual by fma, or the quotient's exact remainder), so s is known to ~1e-16
// relative, then rounded to the integer of 10 digits. Returns false, leaving the
// caller to the exact conversion, where 10^|9-e| is not an exact double or where s
// lies within 1e-7 of a rounding tie.
bool tenDigits(double a, char* d, int& n, int& e) {
  std::uint64_t bits;
  std::memcpy(&bits, &a, sizeof bits);
  const int e2 = static_cast<int>((bits >> 52) & 0x7ff) - 1023;
  e = (e2 * 78913) >> 18;  // floor(e2 log10 2) <= floor(log10 a)
  double hi = 0.0, lo = 0.0;
  auto scale = [&](int ex) {
    const int k = 9 - ex;
    if (k > 22 || k < -22) return false;
    if (k >= 0) {
      hi = a * kPow10[k];
      lo = std::fma(a, kPow10[k], -hi);
    } else {
      hi = a / kPow10[-k];
      lo = std::fma(-hi, kPow10[-k], a) / kPow10[-k];
    }
    return true;
  };
  if (!scale(e)) return false;
  if (hi > 1e10 || (hi == 1e10 && lo >= 0)) {  // e was one too small
    if (!scale(++e)) return false;
  }
  if (hi < 1e9 || (hi == 1e9 && lo < 0) || hi > 1e10) return false;
  auto m = static_cast<std::int64_t>(hi);  // truncation; hi >= 1e9 > 0
  double frac = (hi - static_cast<double>(m)) + lo;
  if (frac < 0) {
    --m;
    frac += 1.0;
  } else if (frac >= 1.0) {
    ++m;
    frac -= 1.0;
  }
  if (std::fabs(frac - 0.5) < 1e-7) return false;
  if (frac > 0.5) ++m;
  if (m >= 10000000000LL) {  // 9.9999999996 -> 10
    m = 1000000000LL;
    ++e;
  }
  // Two independent 5-digit halves in 32-bit arithmetic (short dependency chains).
  auto five = [](std::uint32_t v, char* out) {
    for (int i = 4; i >= 0; --i) {
      out[i] = static_cast<char>('0' + v % 10u);
      v /= 10u;
    }
  };
  const auto um = static_cast<std::uint64_t>(m);
  five(static_cast<std::uint32_t>(um / 100000u), d);
  five(static_cast<std::uint32_t>(um % 100000u), d + 5);
  n = 10;
  return true;
}

// Writes the number at o (at most 32 characters); returns the end.
char* putNumber(char* o, double v) {
  if (v == 0) {
    if (std::signbit(v)) *o++ = '-';
    *o++ = '0';
    return o;
  }
  // Subnormal and near-subnormal values carry fewer bits than the argument needs.
  if (!(std::fabs(v) >= 1e-290) || !std::isfinite(v))
    return std::to_chars(o, o + 32, v, std::chars_format::general, 10).ptr;
  const bool neg = v < 0;
  char d[24];
  int n = 0;
  int e = 0;
  if (!tenDigits(std::fabs(v), d, n, e)) {
    char buf[48];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
    // buf holds [-]d[.ddd]e(+|-)XX
    const char* p = buf;
    if (neg) ++p;
    n = 0;
    for (; p < r.ptr && *p != 'e'; ++p)
      if (*p != '.') d[n++] = *p;
    e = 0;
    {
      const char* q = p + 1;
      const bool eneg = *q == '-';
      ++q;
      for (; q < r.ptr; ++q) e = e * 10 + (*q - '0');
      if (eneg) e = -e;
    }
    if (n > 10) {
      if (n == 11 && d[10] == '5') return std::to_chars(o, o + 32, v, std::chars_format::general, 10).ptr;
      const bool up = d[10] >= '5';
      n = 10;
      if (up) {
        int i = 9;
        while (i >= 0 && d[i] == '9') d[i--] = '0';
        if (i >= 0) {
          ++d[i];
        } else {  // 9.999999999x -> 10
          d[0] = '1';
          for (int j = 1; j < 10; ++j) d[j] = '0';
          ++e;
        }
      }
    }
  }
  while (n > 1 && d[n - 1] == '0') --n;
  int m = 0;
  if (neg) o[m++] = '-';
  if (e < -4 || e >= 10) {  // %g: scientific, exponent of at least two digits
    o[m++] = d[0];
    if (n > 1) {
      o[m++] = '.';
      for (int i = 1; i < n; ++i) o[m++] = d[i];
    }
    o[m++] = 'e';
    o[m++] = e < 0 ? '-' : '+';
    const int ae = e < 0 ? -e : e;
    if (ae >= 100) o[m++] = static_cast<char>('0' + ae / 100);
    o[m++] = static_cast<char>('0' + (ae / 10) % 10);
    o[m++] = static_cast<char>('0' + ae % 10);
  } else if (e >= 0) {
    for (int i = 0; i <= e; ++i) o[m++] = i < n ? d[i] : '0';
    if (n > e + 1) {
      o[m++] = '.';
      for (int i = e + 1; i < n; ++i) o[m++] = d[i];
    }
  } else {
    o[m++] = '0';
    o[m++] = '.';
    for (int i = 0; i < -e - 1; ++i) o[m++] = '0';
    for (int i = 0; i < n; ++i) o[m++] = d[i];
  }
  return o + m;
}

}  // namespace

void appendNumber(std::string& out, double v) {
  char buf[40];
  out.append(buf, putNumber(buf, v));
}

namespace {

const char* const kTraceHeader = "t,xr,yr,zr,x,y,z,ex,ey,ez,ux,uy,uz,eps_real,eps_real_signed";

// One row without the model columns and the newline; axes beyond naxes are 0.
// Written into a local buffer and appended once (a row is at most 15 x 33 bytes).
void appendRow(std::string& buf, int naxes, double t, const double* ref, const double* pos, const double* err,
               const double* u, double epsReal, double epsSigned) {
  char row[15 * 33 + 8];
  char* p = putNumber(row, t);
  for (const double* v : {ref, pos, err, u})
    for (int a = 0; a < 3; ++a) {
      *p++ = ',';
      if (a < naxes) p = putNumber(p, v[a]);
      else *p++ = '0';
    }
  *p++ = ',';
  p = putNumber(p, epsReal);
  *p++ = ',';
  p = putNumber(p, epsSigned);
  buf.append(row, p);
}

constexpr std::size_t kFlushBytes = 1 << 16;

}  // namespace

void writeTraceCsv(std::ostream& os, const Trace& tr) {
  std::string line = kTraceHeader;
  for (const auto& m : tr.models) line += ",eps_" + m.name;
  line += '\n';
  os << line;
  const std::size_t n = tr.size();
  std::string buf;
  buf.reserve(kFlushBytes + 1024);
  for (std::size_t k = 0; k < n; ++k) {
    double ref[3], pos[3], err[3], u[3];
    for (int a = 0; a < tr.naxes; ++a) {
      ref[a] = tr.ref[a][k];
      pos[a] = tr.pos[a][k];
      err[a] = tr.err[a][k];
      u[a] = tr.u[a][k];
    }
    appendRow(buf, tr.naxes, tr.t[k], ref, pos, err, u, tr.epsReal[k], tr.epsRealSigned[k]);
    for (const auto& m : tr.models) {
      buf += ',';
      appendNumber(buf, m.eps[k]);
    }
    buf += '\n';
    if (buf.size() > kFlushBytes) {
      os << buf;
      buf.clear();
    }
  }
  os << buf;
}

TraceCsvWriter::TraceCsvWriter(std::ostream& os, int naxes) : os_(os), naxes_(naxes) {
  os_ << kTraceHeader << '\n';
  buf_.reserve(kFlushBytes + 1024);
}

void TraceCsvWriter::row(const sim::TraceRow& r) {
  const SampleState& st = *r.state;
  double err[3];
  for (int a = 0; a < naxes_; ++a) err[a] = st.ref[a] - r.truePos[a];  // as the recorded trace
  appendRow(buf_, naxes_, r.t, st.ref.data(), r.truePos, err, r.applied, r.epsReal, r.epsRealSigned);
  buf_ += '\n';
  if (buf_.size() > kFlushBytes) {
    os_ << buf_;
    buf_.clear();
  }
}

void TraceCsvWriter::finish() {
  os_ << buf_;
  buf_.clear();
}

Json metricsJson(const Scenario& s, const Metrics& m) {
  Json j = Json::object();
  j["scenario"] = s.name;
  j["samples"] = m.samples;
  if (m.feedSamples != m.samples) j["feed_samples"] = m.feedSamples;
  j["contour_error"] = statsJson(m.contour);
  Json est = Json::object();
  for (const auto& e : m.estimators)
    est[e.name] = Json{{"peak_diff_mm", round10(e.peakDiff)}, {"ise_diff_mm2", round10(e.iseDiff)}};
  j["estimators"] = est;
  Json it = Json::array();
  for (const auto& p : m.iterations) {
    Json e = statsJson(p.contour);
    e["pass"] = p.pass;
    it.push_back(e);
  }
  j["iterations"] = it;
  static const char* names[3] = {"x", "y", "z"};
  Json te = Json::object(), ef = Json::object();
  for (int a = 0; a < static_cast<int>(s.axes.size()); ++a) {
    te[names[a]] = statsJson(m.tracking[a]);
    ef[names[a]] = Json{{"rms", round10(m.effortRms[a])}, {"peak", round10(m.effortPeak[a])}};
  }
  j["tracking_error"] = te;
  j["effort"] = ef;
  j["path"] = Json{{"length_mm", round10(m.pathLength)},
                   {"duration_s", round10(m.duration)},
                   {"max_chord_error_mm", round10(m.maxChordError)}};
  if (!s.paper.is_null()) j["paper"] = s.paper;
  return j;
}

const Json* metricAt(const Json& metrics, const std::string& dotted) {
  const Json* cur = &metrics;
  std::size_t i = 0;
  while (i <= dotted.size()) {
    std::size_t j = dotted.find('.', i);
    std::string tok = dotted.substr(i, j == std::string::npos ? std::string::npos : j - i);
    if (cur->is_object()) {
      auto it = cur->find(tok);
      if (it == cur->end()) return nullptr;
      cur = &*it;
    } else if (cur->is_array()) {
      // 1-based pass numbers read better in presets: iterations.1 is the first pass.
      char* end = nullptr;
      long idx = std::strtol(tok.c_str(), &end, 10);
      if (end == tok.c_str() || *end || idx < 1 || static_cast<std::size_t>(idx) > cur->size()) return nullptr;
      cur = &(*cur)[static_cast<std::size_t>(idx - 1)];
    } else {
      return nullptr;
    }
    if (j == std::string::npos) break;
    i = j + 1;
  }
  return cur;
}

namespace {
std::string fmt(double v) {  // as %.4g, locale-proof
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v, std::chars_format::general, 4);
  return std::string(b, r.ptr);
}
}  // namespace

void printSummary(std::ostream& os, const Scenario& s, const Json& m) {
  os << "scenario: " << s.name << "\n";
  os << "samples: " << m["samples"].get<std::size_t>() << "  duration: " << fmt(m["path"]["duration_s"].get<double>())
     << " s  path length: " << fmt(m["path"]["length_mm"].get<double>()) << " mm\n";
  const Json& c = m["contour_error"];
  os << "real contour error   peak " << fmt(c["peak_mm"].get<double>()) << " mm   mean "
     << fmt(c["mean_mm"].get<double>()) << " mm   rms " << fmt(c["rms_mm"].get<double>()) << " mm   ISE "
     << fmt(c["ise_mm2"].get<double>()) << " mm^2\n";
  if (!m["estimators"].empty()) {
    os << "estimator            E_peak (mm)   E_ISE (mm^2)\n";
    for (auto it = m["estimators"].begin(); it != m["estimators"].end(); ++it) {
      std::string name = it.key();
      name.resize(20, ' ');
      os << name << " " << std::setw(12) << fmt(it.value()["peak_diff_mm"].get<double>()) << "  "
         << std::setw(13) << fmt(it.value()["ise_diff_mm2"].get<double>()) << "\n";
    }
  }
  if (m["iterations"].size() > 1) {
    os << "pass   peak (mm)   ISE (mm^2)\n";
    for (const auto& p : m["iterations"])
      os << std::setw(4) << p["pass"].get<int>() << "   " << std::setw(9) << fmt(p["peak_mm"].get<double>())
         << "   " << std::setw(10) << fmt(p["ise_mm2"].get<double>()) << "\n";
  }
  if (s.paper.is_object() && s.paper.contains("values")) {
    os << "paper: " << s.paper.value("source", std::string("(source not given)")) << "\n";
    os << "metric                                   paper        ours        ours/paper\n";
    for (auto it = s.paper["values"].begin(); it != s.paper["values"].end(); ++it) {
      std::string key = it.key();
      double pv = it.value().get<double>();
      const Json* ours = metricAt(m, key);
      std::string k = key;
      k.resize(40, ' ');
      os << k << " " << std::setw(10) << fmt(pv) << "  ";
      if (ours && ours->is_number()) {
        double ov = ours->get<double>();
        os << std::setw(10) << fmt(ov) << "  " << std::setw(10) << (pv != 0 ? fmt(ov / pv) : std::string("-"));
      } else {
        os << std::setw(10) << "(n/a)";
      }
      os << "\n";
    }
  }
}

}  // namespace cl::io
