// Scenario JSON -> Scenario, validated against the parameter descriptions.

#include "analysis/machine_errors.h"

#include "control/axis_controller.h"
#include "control/contour_controller.h"
#include "cutting/cutting_disturbance.h"
#include "estimate/contour_estimator.h"
#include "io/scenario_io.h"
#include "plant/axis_plant.h"
#include "plant/imperfections.h"
#include "sim/simulation.h"
#include "sim/validate.h"

namespace cl::io {

namespace {

ModelConfig readModel(const JsonNode& node, const std::vector<const ModelDesc*>& table,
                      const std::string& what) {
  node.requireObject();
  JsonNode typeNode = node.at("type");
  std::string type = typeNode.string();
  const ModelDesc* desc = findModel(table, type);
  if (!desc) typeNode.fail("unknown " + what + " type '" + type + "' (known: " + listTypes(table) + ")");
  return ModelConfig{type, readParams(node, *desc)};
}

AxisSpec readAxis(const JsonNode& node, const std::string& name) {
  node.allowOnly({"plant", "controller", "imperfections"});
  AxisSpec a;
  a.name = name;
  a.plant = readModel(node.at("plant"), plantDescs(), "plant");
  if (node.has("controller"))
    a.controller = readModel(node.at("controller"), axisControllerDescs(), "axis controller");
  else
    a.controller = ModelConfig{"pid", defaultValues(*findModel(axisControllerDescs(), "pid"))};
  if (node.has("imperfections"))
    a.imperfections = readParams(node.at("imperfections"), imperfectionsDesc(), {});
  else
    a.imperfections = defaultValues(imperfectionsDesc());
  return a;
}

}  // namespace

LoadedScenario readScenario(const JsonDoc& doc) {
  JsonNode root = doc.root();
  root.requireObject();
  std::vector<std::string_view> allowed = {"name", "description", "path", "feed", "axes", "contour",
                                           "compare_estimators", "disturbance", "paper", "machine"};
  for (const auto& p : simulationDesc().params) allowed.push_back(p.key);
  root.allowOnly(allowed);

  LoadedScenario out;
  Scenario& s = out.scenario;
  s.name = root.has("name") ? root.at("name").string() : std::string("unnamed");
  if (root.has("description")) s.description = root.at("description").string();
  s.sim = readParams(root, simulationDesc(), allowed);
  s.baseDir = doc.baseDir();

  // Feed.
  JsonNode feed = root.at("feed");
  s.feed = readParams(feed, feedDesc(), {});

  // Axes: x and y, optionally z.
  JsonNode axes = root.at("axes");
  axes.allowOnly({"x", "y", "z"});
  for (const char* n : {"x", "y"})
    if (!axes.has(n)) axes.fail(std::string("axes needs an entry for axis '") + n + "'");
  for (const char* n : {"x", "y", "z"})
    if (axes.has(n)) s.axes.push_back(readAxis(axes.at(n), n));

  // Contour estimator and controller.
  if (root.has("contour")) {
    JsonNode c = root.at("contour");
    c.allowOnly({"estimator", "estimator_params", "controller"});
    if (c.has("estimator")) {
      JsonNode e = c.at("estimator");
      s.estimator = e.string();
      if (s.estimator != "none") {
        const ModelDesc* d = findModel(estimatorDescs(), s.estimator);
        if (!d) e.fail("unknown estimator '" + s.estimator + "' (known: none, " + listTypes(estimatorDescs()) + ")");
        s.estimatorParams = c.has("estimator_params") ? readParams(c.at("estimator_params"), *d, {})
                                                      : defaultValues(*d);
      } else if (c.has("estimator_params")) {
        c.at("estimator_params").failKey("estimator_params given but the estimator is 'none'");
      }
    }
    if (c.has("controller"))
      s.contourController = readModel(c.at("controller"), contourControllerDescs(), "contour controller");
  }

  // Models to compare on the same run (names checked by validate() below).
  if (root.has("compare_estimators")) {
    JsonNode list = root.at("compare_estimators");
    if (!list.isArray()) list.fail("compare_estimators must be an array of estimator names");
    for (std::size_t i = 0; i < list.size(); ++i) s.compareEstimators.push_back(list.at(i).string());
  }

  if (root.has("disturbance")) {
    JsonNode d = root.at("disturbance");
    std::vector<std::string_view> extra = {"cutting"};
    s.disturbance = readParams(d, disturbanceDesc(), extra);
    if (d.has("cutting")) {
      CuttingDisturbance check(d.at("cutting"), s.baseDir);  // located errors now, not at run time
      s.cutting = d.at("cutting").json();
    }
  } else {
    s.disturbance = defaultValues(disturbanceDesc());
  }

  if (root.has("machine")) s.machine = analysis::readMachineErrors(root.at("machine"));

  if (root.has("paper")) {
    JsonNode p = root.at("paper");
    p.allowOnly({"source", "note", "values"});
    if (p.has("values")) {
      JsonNode v = p.at("values");
      v.requireObject();
      for (const auto& k : v.keys()) v.at(k).number();
    }
    s.paper = p.json();
  }

  // Build the path now so that its errors point into this file.
  JsonNode pathNode = root.at("path");
  s.path = pathNode.json();
  out.path = buildScenarioPath(s, &pathNode);

  // The rules across blocks, located in this file. A missing weights file is left
  // to the run, which names the file it could not open.
  ValidateOptions opt;
  opt.path = out.path.get();
  opt.files = false;
  validate(s, opt, DocPlaces(doc));
  return out;
}

LoadedScenario readScenarioFile(const std::string& fileName) {
  auto doc = JsonDoc::load(fileName);
  return readScenario(*doc);
}

LoadedScenario readScenarioText(const std::string& text, const std::string& fileName) {
  auto doc = JsonDoc::parse(text, fileName);
  return readScenario(*doc);
}

}  // namespace cl::io
