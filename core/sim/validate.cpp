#include "sim/validate.h"

#include <filesystem>
#include <set>
#include <sstream>

#include "control/axis_controller.h"
#include "control/contour_controller.h"
#include "estimate/contour_estimator.h"
#include "plant/axis_plant.h"
#include "plant/imperfections.h"

namespace cl {

std::optional<SourceLoc> ScenarioPlaces::locate(const std::string&) const { return std::nullopt; }
std::string ScenarioPlaces::pathName() const { return "the path"; }
std::string ScenarioPlaces::missingZ() const { return "axes has no 'z' entry"; }

std::string keyPathToPointer(const std::string& key) {
  std::string out;
  std::string part;
  auto flush = [&] {
    if (!part.empty()) out += "/" + jsonPointerEscape(part);
    part.clear();
  };
  for (char c : key) {
    if (c == '.' || c == '[') flush();
    else if (c == ']') flush();
    else part += c;
  }
  flush();
  return out;
}

std::optional<SourceLoc> DocPlaces::locate(const std::string& key) const {
  std::string ptr = prefix_ + keyPathToPointer(key);
  // The deepest part of the key that the file has.
  while (true) {
    const bool present = ptr.empty() || doc_.json().contains(Json::json_pointer(ptr));
    if (present) {
      SourceLoc loc = doc_.locOfValue(ptr);
      if (loc.line == 0) return std::nullopt;  // an in-memory document: name the key instead
      return loc;
    }
    const std::size_t slash = ptr.rfind('/');
    if (slash == std::string::npos) return std::nullopt;
    ptr.erase(slash);
  }
}

InputError issueError(const ValidationIssue& issue, const ScenarioPlaces& places) {
  if (std::optional<SourceLoc> loc = places.locate(issue.key)) return InputError(*loc, issue.message);
  return InputError({}, issue.namesKey || issue.key.empty() ? issue.message : issue.key + ": " + issue.message);
}

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

class Collector {
 public:
  explicit Collector(std::vector<ValidationIssue>& out) : out_(out) {}
  void add(std::string key, std::string message, bool namesKey = false) {
    out_.push_back({std::move(key), std::move(message), namesKey});
  }
  void params(const ParamValues& v, const ModelDesc& d, const std::string& where) {
    if (auto p = findParamProblem(v, d, where)) add(p->key, p->message, true);
  }
  // The model of `type` in `table`, or an issue at `where`.type.
  const ModelDesc* model(const std::vector<const ModelDesc*>& table, const std::string& type, const std::string& what,
                         const std::string& where) {
    const ModelDesc* d = findModel(table, type);
    if (!d) add(where + ".type", "unknown " + what + " type '" + type + "' (known: " + listTypes(table) + ")");
    return d;
  }
  std::size_t size() const { return out_.size(); }

 private:
  std::vector<ValidationIssue>& out_;
};

// Text parameters that name files (ParamDesc::file) must name existing files.
void files(Collector& c, const ParamValues& v, const ModelDesc& d, const std::string& where,
           const std::string& baseDir) {
  for (const ParamDesc& p : d.params) {
    if (!p.file || !v.has(p.key) || v.text(p.key).empty()) continue;
    std::filesystem::path f(v.text(p.key));
    if (f.is_relative() && !baseDir.empty()) f = std::filesystem::path(baseDir) / f;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(f, ec))
      c.add(where + "." + p.key, "file '" + v.text(p.key) + "' not found (looked for " + f.lexically_normal().string() + ")");
  }
}

}  // namespace

std::vector<ValidationIssue> scenarioIssues(const Scenario& s, const ValidateOptions& opt,
                                            const ScenarioPlaces& places) {
  std::vector<ValidationIssue> out;
  Collector c(out);

  // The axes: x and y, optionally z, in that order.
  static const char* const kAxisNames[] = {"x", "y", "z"};
  if (s.axes.size() < 2 || s.axes.size() > 3) {
    c.add("axes", "need x and y (and optionally z)");
  } else {
    for (std::size_t a = 0; a < s.axes.size(); ++a)
      if (s.axes[a].name != kAxisNames[a])
        c.add("axes", "axis " + std::to_string(a + 1) + " is '" + s.axes[a].name + "': the axes are x, y and optionally z, in that order");
  }

  // Every block against its description.
  c.params(s.sim, simulationDesc(), "");
  c.params(s.feed, feedDesc(), "feed");
  c.params(s.disturbance, disturbanceDesc(), "disturbance");
  for (const AxisSpec& a : s.axes) {
    const std::string w = "axes." + a.name;
    if (const ModelDesc* d = c.model(plantDescs(), a.plant.type, "plant", w + ".plant")) {
      c.params(a.plant.values, *d, w + ".plant");
      if (opt.files) files(c, a.plant.values, *d, w + ".plant", s.baseDir);
    }
    if (const ModelDesc* d = c.model(axisControllerDescs(), a.controller.type, "axis controller", w + ".controller")) {
      c.params(a.controller.values, *d, w + ".controller");
      if (opt.files) files(c, a.controller.values, *d, w + ".controller", s.baseDir);
    }
    c.params(a.imperfections, imperfectionsDesc(), w + ".imperfections");
  }
  const ModelDesc* estDesc = nullptr;
  if (s.estimator != "none") {
    estDesc = findModel(estimatorDescs(), s.estimator);
    if (!estDesc)
      c.add("contour.estimator",
            "unknown estimator '" + s.estimator + "' (known: none, " + listTypes(estimatorDescs()) + ")");
    else
      c.params(s.estimatorParams, *estDesc, "contour.estimator_params");
  }
  const ModelDesc* ccDesc =
      c.model(contourControllerDescs(), s.contourController.type, "contour controller", "contour.controller");
  if (ccDesc) {
    const std::size_t before = c.size();
    c.params(s.contourController.values, *ccDesc, "contour.controller");
    if (opt.files) files(c, s.contourController.values, *ccDesc, "contour.controller", s.baseDir);
    // A contour controller that runs on an estimate needs an estimator.
    if (c.size() == before && s.contourController.type != "none" && s.estimator == "none" &&
        makeContourController(s.contourController)->needsEstimate())
      c.add("contour.controller.type",
            "contour controller '" + s.contourController.type + "' needs an estimator: set contour.estimator");
  }

  // The models compared on the same run.
  std::set<std::string> seen;
  for (std::size_t i = 0; i < s.compareEstimators.size(); ++i) {
    const std::string& n = s.compareEstimators[i];
    const std::string key = "compare_estimators[" + std::to_string(i) + "]";
    if (!findEstimator(n))
      c.add(key, "unknown estimator '" + n + "' (known: " + listTypes(estimatorDescs()) + ")");
    else if (!seen.insert(n).second)
      c.add(key, "estimator '" + n + "' is listed twice");
  }

  // Rules that need the built path.
  if (const geo::Curve* path = opt.path) {
    if (path->dim() == 3) {
      if (s.naxes() < 3) c.add("path", "the path is 3-D (z varies) but " + places.missingZ());
      auto twoD = [&](const std::string& name, const std::string& key) {
        const EstimatorEntry* e = findEstimator(name);
        if (e && !e->supports3D)
          c.add(key, "estimator '" + name + "' is 2-D only and " + places.pathName() + " is 3-D (use " +
                         estimators3DList() + ")");
      };
      twoD(s.estimator, "contour.estimator");
      for (std::size_t i = 0; i < s.compareEstimators.size(); ++i)
        twoD(s.compareEstimators[i], "compare_estimators[" + std::to_string(i) + "]");
    }
    // The feed against the path: a run needs at least one sample inside the path.
    // G-code paths take their feed from F words, so rate_mm_s need not fit them.
    const bool gcode = s.path.is_object() && s.path.value("type", std::string()) == "gcode";
    const FeedParams feed = s.feedParams();
    const double T = s.simParams().samplingTime;
    const double length = path->length();
    if (!gcode && length > 0 && feed.rate * T > length)
      c.add("feed.rate_mm_s", "feed.rate_mm_s = " + num(feed.rate) + " covers " + places.pathName() + " (" +
                                  num(length) + " mm) in less than one sampling period (" + num(T) + " s)",
            true);
  }
  return out;
}

void validate(const Scenario& s, const ValidateOptions& opt, const ScenarioPlaces& places) {
  const std::vector<ValidationIssue> issues = scenarioIssues(s, opt, places);
  if (!issues.empty()) throw issueError(issues.front(), places);
}

}  // namespace cl
