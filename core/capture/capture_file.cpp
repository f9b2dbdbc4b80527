#include "capture/capture_file.h"

#include <filesystem>
#include <set>

#include "control/axis_controller.h"
#include "estimate/contour_estimator.h"
#include "plant/axis_plant.h"
#include "plant/imperfections.h"
#include "sim/simulation.h"

namespace cl::capture {

namespace {

ModelConfig readModel(const JsonNode& node, const std::vector<const ModelDesc*>& table, const std::string& what) {
  node.requireObject();
  JsonNode typeNode = node.at("type");
  std::string type = typeNode.string();
  const ModelDesc* desc = findModel(table, type);
  if (!desc) typeNode.fail("unknown " + what + " type '" + type + "' (known: " + listTypes(table) + ")");
  return ModelConfig{type, readParams(node, *desc)};
}

ColumnRef readColumn(const JsonNode& n) {
  ColumnRef r;
  r.given = true;
  r.loc = n.loc();
  if (n.json().is_string()) {
    r.name = n.string();
    if (r.name.empty()) n.fail("empty column name");
  } else if (n.json().is_number_integer() || n.json().is_number_unsigned()) {
    r.byIndex = true;
    long long i = n.integer();
    if (i < 0 || i > 10000) n.fail("column index must be between 0 and 10000");
    r.index = static_cast<int>(i);
  } else {
    n.fail("a column is a header name (string) or a 0-based index (integer)");
  }
  return r;
}

CaptureSpec readSpec(const JsonNode& c, const std::string& baseDir) {
  c.requireObject();
  c.allowOnly({"file", "format", "columns", "units", "time_units", "sampling_time_s"});
  CaptureSpec s;
  JsonNode fileNode = c.at("file");
  std::filesystem::path f = fileNode.string();
  if (f.is_relative() && !baseDir.empty()) f = std::filesystem::path(baseDir) / f;
  s.file = f.string();
  if (c.has("format")) {
    JsonNode n = c.at("format");
    std::string v = n.string();
    if (v == "csv") s.format = Format::Csv;
    else if (v == "halsampler") s.format = Format::Halsampler;
    else if (v == "halscope") s.format = Format::Halscope;
    else if (v == "trace") s.format = Format::Trace;
    else n.fail("unknown capture format '" + v + "' (known: csv, halsampler, halscope, trace)");
  }
  s.columnsLoc = c.loc();
  if (c.has("columns")) {
    JsonNode cols = c.at("columns");
    cols.requireObject();
    s.columnsLoc = cols.loc();
    std::vector<std::string_view> keys;
    for (int i = 0; i < kColumns; ++i) keys.push_back(columnKey(i));
    cols.allowOnly(keys);
    for (int i = 0; i < kColumns; ++i)
      if (cols.has(std::string(columnKey(i)))) s.columns[i] = readColumn(cols.at(std::string(columnKey(i))));
  }
  if (c.has("units")) {
    JsonNode n = c.at("units");
    std::string v = n.string();
    if (v == "mm") s.lengthScale = 1.0;
    else if (v == "um") s.lengthScale = 1e-3;
    else if (v == "inch") s.lengthScale = 25.4;
    else if (v == "m") s.lengthScale = 1000.0;
    else n.fail("unknown units '" + v + "' (known: mm, um, inch, m)");
  }
  if (c.has("time_units")) {
    JsonNode n = c.at("time_units");
    std::string v = n.string();
    if (v == "s") s.timeScale = 1.0;
    else if (v == "ms") s.timeScale = 1e-3;
    else n.fail("unknown time_units '" + v + "' (known: s, ms)");
  }
  if (c.has("sampling_time_s")) {
    JsonNode n = c.at("sampling_time_s");
    s.samplingTime = n.number();
    if (!(s.samplingTime > 0) || s.samplingTime > 10) n.fail("sampling_time_s must be in (0, 10] s");
  }
  return s;
}

}  // namespace

LoadedCapture readCaptureDoc(std::shared_ptr<JsonDoc> doc) {
  LoadedCapture out;
  out.doc = doc;
  out.fileName = doc->fileName();
  out.baseDir = doc->baseDir();
  JsonNode root = doc->root();
  root.requireObject();
  root.allowOnly({"name", "description", "capture", "path", "axes", "compare_estimators", "commanded_path"});
  out.name = root.has("name") ? root.at("name").string() : std::string("capture");
  out.spec = readSpec(root.at("capture"), out.baseDir);

  if (root.has("commanded_path")) {
    JsonNode n = root.at("commanded_path");
    std::string v = n.string();
    if (v == "spline") out.spline = true;
    else if (v != "polyline") n.fail("commanded_path is \"polyline\" or \"spline\"");
    if (root.has("path")) n.failKey("commanded_path is for captures without \"path\"");
  }

  if (root.has("axes")) {
    JsonNode axes = root.at("axes");
    axes.requireObject();
    axes.allowOnly({"x", "y", "z"});
    for (const char* name : {"x", "y", "z"}) {
      if (!axes.has(name)) continue;
      JsonNode a = axes.at(name);
      a.requireObject();
      a.allowOnly({"plant", "controller", "imperfections"});
      AxisSpec s;
      s.name = name;
      bool hasPlant = a.has("plant");
      s.plant = hasPlant ? readModel(a.at("plant"), plantDescs(), "plant")
                         : ModelConfig{"type1", defaultValues(*findModel(plantDescs(), "type1"))};
      s.controller = a.has("controller")
                         ? readModel(a.at("controller"), axisControllerDescs(), "axis controller")
                         : ModelConfig{"pid", defaultValues(*findModel(axisControllerDescs(), "pid"))};
      s.imperfections = a.has("imperfections") ? readParams(a.at("imperfections"), imperfectionsDesc(), {})
                                               : defaultValues(imperfectionsDesc());
      out.axes.push_back(std::move(s));
      out.axisHasPlant.push_back(hasPlant);
    }
  }

  if (root.has("compare_estimators")) {
    JsonNode list = root.at("compare_estimators");
    if (!list.isArray()) list.fail("compare_estimators must be an array of estimator names");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < list.size(); ++i) {
      JsonNode item = list.at(i);
      std::string n = item.string();
      if (!findModel(estimatorDescs(), n))
        item.fail("unknown estimator '" + n + "' (known: " + listTypes(estimatorDescs()) + ")");
      if (!seen.insert(n).second) item.fail("estimator '" + n + "' is listed twice");
      out.compareEstimators.push_back(n);
    }
  }

  if (root.has("path")) {
    JsonNode p = root.at("path");
    out.path = p.json();
    out.pathLoc = p.loc();
    Scenario s;
    s.path = out.path;
    s.baseDir = out.baseDir;
    out.curve = buildScenarioPath(s, &p);
  }

  out.data = readCapture(out.spec);
  if (!out.axes.empty() && static_cast<int>(out.axes.size()) != out.data.naxes)
    root.at("axes").fail("mismatched axes: \"axes\" has " + std::to_string(out.axes.size()) +
                         " entries but the recording has " + std::to_string(out.data.naxes) + " axes");
  if (out.curve && out.curve->dim() == 3 && out.data.naxes < 3)
    root.at("path").fail("the path is 3-D (z varies) but the recording has no z columns");
  return out;
}

LoadedCapture readCaptureFile(const std::string& fileName) { return readCaptureDoc(JsonDoc::load(fileName)); }

}  // namespace cl::capture
