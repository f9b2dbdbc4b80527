// TUNE.json -> TuneSpec: every key checked, with its place in the file, before
// anything runs. The variables are resolved against each scenario of the set.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "sim/run_budget.h"
#include "tune/loop_figures.h"
#include "tune/tune.h"

namespace cl::tune {

namespace {

std::string resolve(const std::string& baseDir, const std::string& name) {
  std::filesystem::path p(name);
  if (p.is_relative() && !baseDir.empty()) p = std::filesystem::path(baseDir) / p;
  return p.lexically_normal().string();
}

std::vector<TuneScenario> readScenarios(const JsonNode& root, const std::string& baseDir) {
  JsonNode list = root.at("scenarios");
  if (!list.isArray() || list.size() == 0) list.fail("scenarios must be a non-empty array of scenario files");
  std::vector<TuneScenario> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    JsonNode item = list.at(i);
    const std::string name = item.string();
    const std::string file = resolve(baseDir, name);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) item.fail("scenario file '" + name + "' not found (" + file + ")");
    auto doc = JsonDoc::load(file);
    TuneScenario ts{file, io::readScenario(*doc), doc->json()};
    out.push_back(std::move(ts));
  }
  return out;
}

void checkBound(const JsonNode& n, double v, const TuneVariable& var, const ParamTarget& t, const std::string& file) {
  if (!t.desc->inRange(v))
    n.fail(std::string(n.pointer().ends_with("min") ? "min" : "max") + " " + sim::roughNumber(v, 6) + " of " + var.key +
           " is outside the parameter's range " + t.desc->rangeText() + " (in " + file + ")");
}

TuneVariable readVariable(const JsonNode& item, const std::vector<TuneScenario>& set) {
  item.requireObject();
  item.allowOnly({"key", "min", "max", "log"});
  TuneVariable v;
  JsonNode key = item.at("key");
  v.key = key.string();
  v.loc = key.loc();
  for (const auto& ts : set) {
    try {
      v.targets.push_back(resolveTarget(ts.loaded.scenario, ts.written, v.key));
    } catch (const InputError& e) {
      key.fail(e.message() + " (in " + ts.file + ")");
    }
  }
  JsonNode mn = item.at("min"), mx = item.at("max");
  v.min = mn.number();
  v.max = mx.number();
  if (item.has("log")) v.log = item.at("log").boolean();
  if (!(v.min < v.max)) mx.fail("max (" + sim::roughNumber(v.max, 6) + ") must be greater than min (" + sim::roughNumber(v.min, 6) + ")");
  if (v.log && !(v.min > 0)) mn.fail("a log-scale variable needs min > 0, not " + sim::roughNumber(v.min, 6));
  for (std::size_t i = 0; i < set.size(); ++i) {
    checkBound(mn, v.min, v, v.targets[i], set[i].file);
    checkBound(mx, v.max, v, v.targets[i], set[i].file);
  }
  return v;
}

template <class E>
E readChoice(const JsonNode& n, const std::vector<std::pair<const char*, E>>& names, const std::string& what) {
  const std::string s = n.string();
  std::string known;
  for (const auto& [name, value] : names) {
    if (s == name) return value;
    known += (known.empty() ? "" : ", ") + std::string(name);
  }
  n.fail("unknown " + what + " '" + s + "' (known: " + known + ")");
}

const std::vector<std::pair<const char*, Objective>> kObjectives = {
    {"peak", Objective::Peak}, {"ise", Objective::Ise}, {"rms", Objective::Rms}, {"mean", Objective::Mean}};
const std::vector<std::pair<const char*, Algorithm>> kAlgorithms = {{"bobyqa", Algorithm::Bobyqa},
                                                                    {"neldermead", Algorithm::NelderMead},
                                                                    {"crs2", Algorithm::Crs2},
                                                                    {"isres", Algorithm::Isres},
                                                                    {"cobyla", Algorithm::Cobyla}};

void readConstraints(const JsonNode& c, TuneSpec& spec) {
  c.requireObject();
  c.allowOnly({"phase_margin_deg", "gain_margin_db", "effort_peak", "match_axes"});
  TuneConstraints& k = spec.constraints;
  for (const char* key : {"phase_margin_deg", "gain_margin_db"}) {
    if (!c.has(key)) continue;
    JsonNode n = c.at(key);
    const double v = n.number();
    if (!marginsAvailable())
      n.failKey(std::string(key) + " needs the frequency analysis of the axes (core/frequency), which this build lacks");
    if (std::string(key) == "phase_margin_deg") {
      if (!(v > 0 && v < 180)) n.fail("phase_margin_deg must be between 0 and 180 degrees");
      k.phaseMarginDeg = v;
      k.phaseLoc = n.keyLoc();
    } else {
      if (!(v > 0 && v < 200)) n.fail("gain_margin_db must be between 0 and 200 dB");
      k.gainMarginDb = v;
      k.gainLoc = n.keyLoc();
    }
  }
  if (c.has("effort_peak")) {
    JsonNode n = c.at("effort_peak");
    k.effortLoc = n.keyLoc();
    if (n.json().is_string()) {
      if (n.string() != "saturation") n.fail("effort_peak is a limit in plant-input units or \"saturation\"");
      k.effortPeak = true;
      for (const auto& ts : spec.scenarios)
        for (const auto& a : ts.loaded.scenario.axes)
          if (!a.plant.values.has("saturation"))
            n.fail("effort_peak \"saturation\": axes." + a.name + ".plant has no saturation (in " + ts.file + ")");
    } else {
      const double v = n.number();
      if (!(v > 0)) n.fail("effort_peak must be > 0 (plant-input units)");
      k.effortPeak = true;
      k.effortLimit = v;
    }
  }
  if (c.has("match_axes")) {
    JsonNode n = c.at("match_axes");
    k.matchLoc = n.keyLoc();
    if (n.json().is_boolean()) {
      if (n.boolean()) k.matchAxes = 0.01;
    } else {
      const double v = n.number();
      if (!(v > 0 && v < 1)) n.fail("match_axes is true (1 %) or a relative tolerance between 0 and 1");
      k.matchAxes = v;
    }
  }
}

}  // namespace

std::vector<std::string> TuneConstraints::names() const {
  std::vector<std::string> n;
  if (phaseMarginDeg) n.push_back("phase_margin_deg");
  if (gainMarginDb) n.push_back("gain_margin_db");
  if (effortPeak) n.push_back("effort_peak");
  if (matchAxes) n.push_back("match_axes");
  return n;
}

const char* objectiveName(Objective o) {
  for (const auto& [n, v] : kObjectives)
    if (v == o) return n;
  return "?";
}
const char* algorithmName(Algorithm a) {
  for (const auto& [n, v] : kAlgorithms)
    if (v == a) return n;
  return "?";
}

TuneSpec readTune(const JsonDoc& doc) {
  JsonNode root = doc.root();
  root.requireObject();
  root.allowOnly({"name", "description", "scenarios", "variables", "objective", "constraints", "algorithm",
                  "max_evaluations", "seed", "starts", "threads"});
  TuneSpec spec;
  spec.file = doc.fileName();
  spec.scenarios = readScenarios(root, doc.baseDir());

  JsonNode vars = root.at("variables");
  if (!vars.isArray() || vars.size() == 0) vars.fail("variables must be a non-empty array of {key, min, max, log?}");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < vars.size(); ++i) {
    TuneVariable v = readVariable(vars.at(i), spec.scenarios);
    if (!seen.insert(v.key).second) vars.at(i).at("key").fail("variable '" + v.key + "' is listed twice");
    spec.variables.push_back(std::move(v));
  }

  spec.objective = readChoice(root.at("objective"), kObjectives, "objective");
  if (root.has("constraints")) readConstraints(root.at("constraints"), spec);
  spec.algorithm = spec.constraints.any() ? Algorithm::Cobyla : Algorithm::Bobyqa;  // COBYLA takes constraints
  if (root.has("algorithm")) {
    spec.algorithm = readChoice(root.at("algorithm"), kAlgorithms, "algorithm");
    spec.algorithmLoc = root.at("algorithm").loc();
  }
  if (root.has("max_evaluations")) {
    JsonNode n = root.at("max_evaluations");
    const long long m = n.integer();
    if (m < 1 || m > 1000000) n.fail("max_evaluations must be from 1 to 1000000");
    spec.maxEvaluations = static_cast<int>(m);
  }
  if (root.has("seed")) {
    JsonNode n = root.at("seed");
    const long long s = n.integer();
    if (s < 0 || s > 0xffffffffLL) n.fail("seed must be from 0 to 4294967295");
    spec.seed = static_cast<std::uint32_t>(s);
  }
  if (root.has("starts")) {
    JsonNode n = root.at("starts");
    const long long s = n.integer();
    if (s < 1 || s > 256) n.fail("starts must be from 1 to 256");
    spec.starts = static_cast<int>(s);
  }
  if (root.has("threads")) {
    JsonNode n = root.at("threads");
    const long long t = n.integer();
    if (t < 0 || t > 1024) n.fail("threads must be from 0 (all cores) to 1024");
    spec.threads = static_cast<int>(t);
  }
  return spec;
}

TuneSpec readTuneFile(const std::string& fileName) {
  auto doc = JsonDoc::load(fileName);
  return readTune(*doc);
}

}  // namespace cl::tune
