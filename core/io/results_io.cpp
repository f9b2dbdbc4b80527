#include "io/results_io.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

namespace cl::io {

namespace {

double round10(double v) {
  if (!std::isfinite(v) || v == 0) return v;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return std::strtod(buf, nullptr);
}

// Appends v with up to 10 significant digits (shortest form), fast.
void putNum(std::string& out, double v) {
  char buf[40];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 10);
  out.append(buf, r.ptr);
}

Json statsJson(const ErrorStats& e) {
  return Json{{"peak_mm", round10(e.peak)},
              {"mean_mm", round10(e.mean)},
              {"rms_mm", round10(e.rms)},
              {"ise_mm2", round10(e.ise)}};
}

}  // namespace

void writeTraceCsv(std::ostream& os, const Trace& tr) {
  std::string line = "t,xr,yr,zr,x,y,z,ex,ey,ez,ux,uy,uz,eps_real,eps_real_signed";
  for (const auto& m : tr.models) line += ",eps_" + m.name;
  line += '\n';
  os << line;
  const std::size_t n = tr.size();
  std::string buf;
  buf.reserve(1 << 16);
  for (std::size_t k = 0; k < n; ++k) {
    putNum(buf, tr.t[k]);
    auto col = [&](const std::vector<double>* v, int a) {
      buf += ',';
      if (a < tr.naxes) putNum(buf, v[a][k]);
      else buf += '0';
    };
    for (int a = 0; a < 3; ++a) col(tr.ref, a);
    for (int a = 0; a < 3; ++a) col(tr.pos, a);
    for (int a = 0; a < 3; ++a) col(tr.err, a);
    for (int a = 0; a < 3; ++a) col(tr.u, a);
    buf += ',';
    putNum(buf, tr.epsReal[k]);
    buf += ',';
    putNum(buf, tr.epsRealSigned[k]);
    for (const auto& m : tr.models) {
      buf += ',';
      putNum(buf, m.eps[k]);
    }
    buf += '\n';
    if (buf.size() > 60000) {
      os << buf;
      buf.clear();
    }
  }
  os << buf;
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
std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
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
