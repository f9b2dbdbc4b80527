// STUDY.json -> StudySpec, every value checked (with its place in the file) before
// anything runs. docs/studies.md describes the format.
#include <filesystem>
#include <system_error>
#include <set>

#include "control/contour_controller.h"
#include "estimate/contour_estimator.h"
#include "sim/simulation.h"
#include "sim/validate.h"
#include "study/study.h"

namespace cl::study {

namespace {

std::string resolve(const std::string& baseDir, const std::string& name) {
  std::filesystem::path p(name);
  if (p.is_relative() && !baseDir.empty()) p = std::filesystem::path(baseDir) / p;
  return p.lexically_normal().string();
}

std::vector<StudyPath> readPaths(const JsonNode& root, const StudySpec& spec, const std::string& baseDir) {
  std::vector<StudyPath> out;
  if (!root.has("paths")) {
    // The base scenario's own path.
    out.push_back({"base", spec.base.path, spec.base.scenario.path, 0.0});
    return out;
  }
  JsonNode list = root.at("paths");
  if (!list.isArray() || list.size() == 0) list.fail("paths must be a non-empty array of {label, path, feed_mm_s?}");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    JsonNode item = list.at(i);
    item.requireObject();
    item.allowOnly({"label", "path", "feed_mm_s"});
    StudyPath p;
    p.label = item.at("label").string();
    if (!seen.insert(p.label).second) item.at("label").fail("path label '" + p.label + "' is used twice");
    JsonNode pathNode = item.at("path");
    Scenario tmp;
    tmp.baseDir = baseDir;
    tmp.path = pathNode.json();
    p.curve = buildScenarioPath(tmp, &pathNode);
    p.path = pathNode.json();
    if (item.has("feed_mm_s")) {
      JsonNode f = item.at("feed_mm_s");
      p.feed = f.number();
      if (!(p.feed > 0)) f.fail("feed_mm_s must be > 0");
    }
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<std::string> readEstimators(const JsonNode& root, const StudySpec& spec) {
  if (!root.has("estimators")) return {spec.base.scenario.estimator};
  JsonNode list = root.at("estimators");
  if (!list.isArray() || list.size() == 0) list.fail("estimators must be a non-empty array of estimator names");
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    JsonNode item = list.at(i);
    std::string n = item.string();
    if (n != "none" && !findModel(estimatorDescs(), n))
      item.fail("unknown estimator '" + n + "' (known: none, " + listTypes(estimatorDescs()) + ")");
    if (!seen.insert(n).second) item.fail("estimator '" + n + "' is listed twice");
    out.push_back(n);
  }
  return out;
}

std::vector<std::pair<std::string, ParamValues>> readEstimatorParams(const JsonNode& root) {
  std::vector<std::pair<std::string, ParamValues>> out;
  if (!root.has("estimator_params")) return out;
  JsonNode all = root.at("estimator_params");
  all.requireObject();
  for (const auto& name : all.keys()) {
    const ModelDesc* d = findModel(estimatorDescs(), name);
    if (!d) all.at(name).failKey("unknown estimator '" + name + "' (known: " + listTypes(estimatorDescs()) + ")");
    out.emplace_back(name, readParams(all.at(name), *d, {}));
  }
  return out;
}

std::vector<StudyController> readControllers(const JsonNode& root, const StudySpec& spec) {
  if (!root.has("controllers")) {
    StudyController base;
    base.label = spec.base.scenario.contourController.type;
    base.config = spec.base.scenario.contourController;
    return {base};
  }
  JsonNode list = root.at("controllers");
  if (!list.isArray() || list.size() == 0)
    list.fail("controllers must be a non-empty array of {type, label?, parameters...}");
  std::vector<StudyController> out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    JsonNode item = list.at(i);
    item.requireObject();
    JsonNode typeNode = item.at("type");
    std::string type = typeNode.string();
    const ModelDesc* d = findModel(contourControllerDescs(), type);
    if (!d) typeNode.fail("unknown contour controller type '" + type + "' (known: " + listTypes(contourControllerDescs()) + ")");
    StudyController c;
    c.config = ModelConfig{type, readParams(item, *d, {"type", "label", "estimator", "estimator_params"})};
    c.label = item.has("label") ? item.at("label").string() : type;
    if (item.has("estimator")) {
      JsonNode e = item.at("estimator");
      c.estimator = e.string();
      if (c.estimator != "none" && !findModel(estimatorDescs(), c.estimator))
        e.fail("unknown estimator '" + c.estimator + "' (known: none, " + listTypes(estimatorDescs()) + ")");
    }
    if (item.has("estimator_params")) {
      JsonNode ep = item.at("estimator_params");
      if (c.estimator.empty() || c.estimator == "none")
        ep.failKey("estimator_params needs this controller's 'estimator'");
      c.estimatorParams = readParams(ep, *findModel(estimatorDescs(), c.estimator), {});
      c.hasEstimatorParams = true;
    }
    if (!seen.insert(c.label).second)
      (item.has("label") ? item.at("label") : typeNode).fail("controller label '" + c.label + "' is used twice (give each a 'label')");
    out.push_back(std::move(c));
  }
  return out;
}

void readSweep(const JsonNode& root, StudySpec& spec) {
  if (!root.has("sweep")) return;
  JsonNode sw = root.at("sweep");
  sw.requireObject();
  sw.allowOnly({"key", "values"});
  JsonNode key = sw.at("key");
  spec.sweepKey = key.string();
  JsonNode vals = sw.at("values");
  spec.sweepValues = vals.numbers();
  if (spec.sweepValues.empty()) vals.fail("sweep.values must list at least one number");
  // Every controller that declares the key must accept every value.
  bool anyHas = false;
  for (const auto& c : spec.controllers) {
    const ParamDesc* p = findModel(contourControllerDescs(), c.config.type)->find(spec.sweepKey);
    if (!p) continue;
    anyHas = true;
    if (p->kind != ParamKind::Real && p->kind != ParamKind::Integer)
      key.fail("sweep.key '" + spec.sweepKey + "' of controller '" + c.label + "' is not a number");
    for (std::size_t i = 0; i < spec.sweepValues.size(); ++i)
      if (!p->inRange(spec.sweepValues[i]))
        vals.at(i).fail("sweep value out of range for " + c.label + "." + spec.sweepKey + " (" + p->rangeText() + ")");
  }
  if (!anyHas) key.fail("no controller of the study has a parameter '" + spec.sweepKey + "'");
}

void readMetrics(const JsonNode& root, StudySpec& spec) {
  if (!root.has("metrics")) {
    spec.metrics = {{"contour_error.peak_mm", "peak (mm)"},
                    {"contour_error.mean_mm", "mean (mm)"},
                    {"contour_error.rms_mm", "RMS (mm)"},
                    {"contour_error.ise_mm2", "ISE (mm^2)"}};
    return;
  }
  JsonNode list = root.at("metrics");
  if (!list.isArray() || list.size() == 0) list.fail("metrics must be a non-empty array");
  for (std::size_t i = 0; i < list.size(); ++i) {
    JsonNode item = list.at(i);
    StudyMetric m;
    if (item.isObject()) {
      item.allowOnly({"key", "label"});
      m.key = item.at("key").string();
      m.label = item.has("label") ? item.at("label").string() : m.key;
    } else {
      m.key = item.string();
      m.label = m.key;
    }
    if (m.key.empty() || m.key.front() == '.' || m.key.back() == '.') item.fail("metric key must be a dotted path into metrics.json");
    spec.metrics.push_back(m);
  }
}

void readPaper(const JsonNode& root, StudySpec& spec) {
  if (!root.has("paper")) return;
  JsonNode p = root.at("paper");
  p.requireObject();
  p.allowOnly({"source", "note", "rows"});
  if (p.has("source")) spec.source = p.at("source").string();
  if (p.has("note")) spec.note = p.at("note").string();
  if (!p.has("rows")) return;
  JsonNode rows = p.at("rows");
  if (!rows.isArray()) rows.fail("paper.rows must be an array of {path?, estimator?, controller?, value?, values}");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    JsonNode r = rows.at(i);
    r.requireObject();
    r.allowOnly({"path", "estimator", "controller", "value", "values"});
    PaperEntry e;
    if (r.has("path")) e.path = r.at("path").string();
    if (r.has("estimator")) e.estimator = r.at("estimator").string();
    if (r.has("controller")) e.controller = r.at("controller").string();
    if (r.has("value")) {
      e.hasValue = true;
      e.value = r.at("value").number();
    }
    JsonNode v = r.at("values");
    v.requireObject();
    for (const auto& k : v.keys()) {
      bool known = false;
      for (const auto& m : spec.metrics) known = known || m.key == k;
      if (!known) v.at(k).failKey("paper value for '" + k + "', which is not one of the study's metrics");
      e.values.emplace_back(k, v.at(k).number());
    }
    spec.paper.push_back(std::move(e));
  }
}

// Where the keys of one case's scenario are in the study file: the estimator and
// the controller at the node that chose the estimator, the path at the path's
// entry, the compared models at their list (or the base), the rest at the base.
class StudyPlaces final : public ScenarioPlaces {
 public:
  StudyPlaces(const JsonNode& root, const JsonNode& path, const JsonNode& estimator, const JsonNode& controller,
              std::string label)
      : root_(root), path_(path), estimator_(estimator), controller_(controller), label_(std::move(label)) {}
  std::optional<SourceLoc> locate(const std::string& key) const override {
    auto starts = [&](const char* p) { return key.rfind(p, 0) == 0; };
    // A controller that needs an estimator: at the choice of the estimator.
    if (starts("contour.estimator") || key == "contour.controller.type") return estimator_.loc();
    if (starts("contour.controller")) return controller_.loc();
    if (starts("path") || starts("feed")) return path_.loc();
    if (starts("compare_estimators[") && root_.has("compare_estimators")) {
      const std::size_t i = std::stoul(key.substr(std::string("compare_estimators[").size()));
      return root_.at("compare_estimators").at(i).loc();
    }
    return root_.at("base").loc();
  }
  std::string pathName() const override { return "path '" + label_ + "'"; }
  std::string missingZ() const override { return "the base scenario has no 'z' axis"; }

 private:
  JsonNode root_, path_, estimator_, controller_;
  std::string label_;
};

// One scenario per case; each is checked by validate() before anything runs.
void expand(const JsonNode& root, StudySpec& spec) {
  const Scenario& b = spec.base.scenario;
  auto pathNode = [&](std::size_t pi) {
    return root.has("paths") ? root.at("paths").at(pi).at("path") : root.at("base");
  };
  // Where to point at for a bad (path, estimator, controller) combination.
  auto whereEstimator = [&](std::size_t ci, const std::string& est) {
    if (!spec.controllers[ci].estimator.empty()) return root.at("controllers").at(ci).at("estimator");
    if (root.has("estimators")) {
      JsonNode list = root.at("estimators");
      for (std::size_t i = 0; i < list.size(); ++i)
        if (list.at(i).string() == est) return list.at(i);
    }
    return root.at("base");
  };
  for (std::size_t pi = 0; pi < spec.paths.size(); ++pi) {
    const StudyPath& path = spec.paths[pi];
    for (std::size_t ci = 0; ci < spec.controllers.size(); ++ci) {
      const StudyController& ctl = spec.controllers[ci];
      const std::vector<std::string> ests =
          ctl.estimator.empty() ? spec.estimators : std::vector<std::string>{ctl.estimator};
      for (const std::string& est : ests) {
        const StudyPlaces places(root, pathNode(pi), whereEstimator(ci, est),
                                 root.has("controllers") ? root.at("controllers").at(ci) : root.at("base"), path.label);
        const bool swept = !spec.sweepKey.empty() &&
                           findModel(contourControllerDescs(), ctl.config.type)->find(spec.sweepKey) != nullptr;
        const std::size_t nv = swept ? spec.sweepValues.size() : 1;
        for (std::size_t vi = 0; vi < nv; ++vi) {
          StudyCase c;
          c.path = pi;
          c.controller = ci;
          c.estimator = est;
          c.swept = swept;
          c.value = swept ? spec.sweepValues[vi] : 0.0;
          Scenario s = b;
          s.path = path.path;
          if (path.feed > 0) s.feed.set("rate_mm_s", path.feed);
          s.estimator = est;
          if (est != b.estimator)
            s.estimatorParams = est == "none" ? ParamValues{} : defaultValues(*findModel(estimatorDescs(), est));
          for (const auto& [name, pv] : spec.estimatorParams)
            if (name == est) s.estimatorParams = pv;
          if (ctl.hasEstimatorParams) s.estimatorParams = ctl.estimatorParams;
          s.contourController = ctl.config;
          if (swept) s.contourController.values.set(spec.sweepKey, c.value);
          s.name = b.name + " [" + path.label + ", " + est + ", " + ctl.label +
                   (swept ? ", " + spec.sweepKey + " " + std::to_string(c.value) : std::string()) + "]";
          // The rules across blocks (core/sim/validate.h), located in the study file.
          ValidateOptions opt;
          opt.path = path.curve.get();
          validate(s, opt, places);
          c.scenario = std::move(s);
          spec.cases.push_back(std::move(c));
        }
      }
    }
  }
}

}  // namespace

StudySpec readStudy(const JsonDoc& doc) {
  JsonNode root = doc.root();
  root.requireObject();
  root.allowOnly({"name", "description", "base", "paths", "estimators", "estimator_params", "controllers", "sweep",
                  "compare_estimators", "metrics", "paper", "threads"});
  StudySpec spec;
  spec.file = doc.fileName();
  spec.name = root.has("name") ? root.at("name").string() : std::string("study");
  if (root.has("description")) spec.description = root.at("description").string();
  const std::string baseDir = doc.baseDir();

  JsonNode baseNode = root.at("base");
  const std::string baseFile = resolve(baseDir, baseNode.string());
  // The error_code form: a name the system refuses (too long, bad characters) is the
  // study's error, not a filesystem_error escaping as "internal error".
  std::error_code ec;
  if (!std::filesystem::exists(baseFile, ec)) {
    const bool missing = !ec || ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory;
    baseNode.fail("base scenario '" + baseFile + "' " + (missing ? "does not exist" : "cannot be opened: " + ec.message()));
  }
  spec.base = io::readScenarioFile(baseFile);

  if (root.has("compare_estimators")) {
    JsonNode list = root.at("compare_estimators");
    if (!list.isArray()) list.fail("compare_estimators must be an array of estimator names");
    std::vector<std::string> names;  // checked with each case by validate()
    for (std::size_t i = 0; i < list.size(); ++i) names.push_back(list.at(i).string());
    spec.base.scenario.compareEstimators = names;
  }

  spec.paths = readPaths(root, spec, baseDir);
  spec.estimators = readEstimators(root, spec);
  spec.estimatorParams = readEstimatorParams(root);
  spec.controllers = readControllers(root, spec);
  readSweep(root, spec);
  readMetrics(root, spec);
  readPaper(root, spec);
  if (root.has("threads")) {
    JsonNode t = root.at("threads");
    long long n = t.integer();
    if (n < 0 || n > 1024) t.fail("threads must be between 0 (all cores) and 1024");
    spec.threads = static_cast<int>(n);
  }
  expand(root, spec);
  return spec;
}

StudySpec readStudyFile(const std::string& fileName) {
  auto doc = JsonDoc::load(fileName);
  return readStudy(*doc);
}

}  // namespace cl::study
