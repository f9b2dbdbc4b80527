#include "sim/run_budget.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#if defined(__unix__)
#include <unistd.h>
#endif

#include "sim/reference_stage.h"

namespace cl::sim {

double traceBytesPerSample(int naxes, std::size_t nModels) {
  // t, refU, eps_real, eps_real_signed, nearest u, eps_control; ref, refVel, refAcc,
  // pos, meas, err, u per axis; one estimate per compared model; the metrics mask.
  return 8.0 * (6.0 + 7.0 * naxes + static_cast<double>(nModels)) + 1.0;
}

RunEstimate estimateRun(const Scenario& s, const ReferenceStage& ref, double bytesPerSample) {
  RunEstimate e;
  e.settleSamples = static_cast<double>(ref.settleSamples());
  // The settle count saturates at 1e18 in the reference stage; take the exact ratio here.
  const double settle = s.simParams().settleTime / s.T();
  if (std::isfinite(settle) && settle > e.settleSamples) e.settleSamples = std::round(settle);
  e.knotSamples = ref.estimatedSamples() - static_cast<double>(ref.settleSamples());
  e.passes = std::max(1, s.iterations());
  e.samples = (e.knotSamples + e.settleSamples) * e.passes;
  e.bytes = (e.knotSamples + e.settleSamples) * bytesPerSample;
  e.pathLength = ref.pathLength();
  e.duration = ref.duration();
  return e;
}

double defaultMemoryBudget() {
#if defined(__unix__) && defined(_SC_PHYS_PAGES)
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && size > 0) return 0.5 * static_cast<double>(pages) * static_cast<double>(size);
#endif
  return 4e9;
}

std::optional<double> parseSampleLimit(std::string_view text) {
  double v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v) || v < 1) return std::nullopt;
  return v;
}

std::string roughNumber(double v, int digits) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "more than 1e308" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
  std::string out(buf, r.ptr);
  // "6.3e+10" -> "6.3e10", "1e-05" -> "1e-5"
  const std::size_t ePos = out.find('e');
  if (ePos != std::string::npos) {
    std::string mant = out.substr(0, ePos), ex = out.substr(ePos + 1);
    bool neg = !ex.empty() && ex[0] == '-';
    if (!ex.empty() && (ex[0] == '+' || ex[0] == '-')) ex.erase(0, 1);
    while (ex.size() > 1 && ex[0] == '0') ex.erase(0, 1);
    out = mant + "e" + (neg ? "-" : "") + ex;
  }
  return out;
}

namespace {

bool isFilePath(const Json& path) {
  if (!path.is_object() || !path.contains("type") || !path["type"].is_string()) return false;
  const std::string t = path["type"].get<std::string>();
  return t == "gcode" || t == "dxf" || t == "csv";
}

// The key most responsible for a long reference: each factor compared with its
// ordinary size (T 1 ms, the default feed, a 1 m path); the largest ratio wins.
std::string blameReference(const Scenario& s, const RunEstimate& e) {
  const double T = s.T();
  const double feed = s.feedParams().rate;
  const ParamDesc* fd = feedDesc().find("rate_mm_s");
  const double normalFeed = fd ? fd->def : 10.0;
  const double tRatio = 1e-3 / T;
  const double lRatio = e.pathLength / 1000.0;
  // The speed the reference really moves at (G-code F words override the feed key).
  const double speed = e.duration > 0 ? e.pathLength / e.duration : feed;
  const double fRatio = speed > 0 ? normalFeed / speed : INFINITY;
  if (tRatio >= lRatio && tRatio >= fRatio) return "sampling_time_s";
  const bool fromFile = isFilePath(s.path);
  // A program's own F words set its speed: then the path (file) is to blame.
  if (fRatio >= lRatio) return fromFile ? "path" : "feed.rate_mm_s";
  if (!fromFile && s.path.is_object()) {
    if (s.path.contains("turns") && s.path["turns"].is_number() && s.path["turns"].get<double>() > 100 &&
        !(s.path.contains("radius") && s.path["radius"].is_number() && s.path["radius"].get<double>() > 1000))
      return "path.turns";
    if (s.path.contains("radius")) return "path.radius";
  }
  return "path";
}

}  // namespace

void checkRunBudget(const Scenario& s, const RunEstimate& e, const RunBudget& budget) {
  const double perPass = e.knotSamples + e.settleSamples;
  if (!(e.samples <= budget.maxSamples)) {
    std::string key;
    if (perPass <= budget.maxSamples) key = "iterations";
    else if (e.settleSamples > e.knotSamples) key = "settle_time_s";
    else key = blameReference(s, e);
    // Two digits, more where they would make the need look equal to the limit.
    const int digits = roughNumber(e.samples) == roughNumber(budget.maxSamples) ? 4 : 2;
    std::string msg = "the run would need " + roughNumber(e.samples, digits) + " samples";
    if (e.passes > 1) msg += ", " + roughNumber(perPass, digits) + " per pass times " + roughNumber(e.passes) + " passes";
    msg += " (limit " + roughNumber(budget.maxSamples) + ", raise with --max-samples)";
    throw RunBudgetError(key, msg);
  }
  const double maxBytes = budget.maxBytes > 0 ? budget.maxBytes : defaultMemoryBudget();
  if (!(e.bytes <= maxBytes)) {
    const std::string key = e.settleSamples > e.knotSamples ? "settle_time_s" : blameReference(s, e);
    // The limit depends on the machine; the message names the rule, not the number.
    throw RunBudgetError(key, "the run would need " + roughNumber(e.bytes / 1e9) +
                                  " GB of memory for its per-sample data (more than half of this machine's "
                                  "memory; without a trace and compared models it needs none)");
  }
}

SourceLoc locateScenarioKey(const JsonDoc& doc, const std::string& dotted) {
  std::vector<std::string> parts;
  for (std::size_t i = 0;;) {
    const std::size_t j = dotted.find('.', i);
    parts.push_back(dotted.substr(i, j == std::string::npos ? std::string::npos : j - i));
    if (j == std::string::npos) break;
    i = j + 1;
  }
  // The deepest written prefix of the key.
  const Json* cur = &doc.json();
  std::string pointer, found;
  bool any = false;
  for (const auto& p : parts) {
    if (!cur->is_object() || !cur->contains(p)) break;
    cur = &(*cur)[p];
    pointer += "/" + jsonPointerEscape(p);
    found = pointer;
    any = true;
  }
  if (any) {
    SourceLoc loc = doc.locOfValue(found);
    if (loc.line > 0) return loc;
  }
  return SourceLoc{doc.fileName(), 1, 1};
}

}  // namespace cl::sim
