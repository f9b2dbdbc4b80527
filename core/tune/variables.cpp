#include "tune/variables.h"

#include <cmath>
#include <limits>
#include <vector>

#include "control/axis_controller.h"
#include "control/contour_controller.h"
#include "estimate/contour_estimator.h"
#include "plant/axis_plant.h"
#include "plant/imperfections.h"

namespace cl::tune {

namespace {

std::vector<std::string> splitDots(const std::string& s) {
  std::vector<std::string> parts;
  std::size_t from = 0;
  for (;;) {
    const std::size_t dot = s.find('.', from);
    parts.push_back(s.substr(from, dot == std::string::npos ? std::string::npos : dot - from));
    if (dot == std::string::npos) break;
    from = dot + 1;
  }
  return parts;
}

std::string numericKeys(const ModelDesc& d) {
  std::string out;
  for (const auto& p : d.params) {
    if (p.kind != ParamKind::Real && p.kind != ParamKind::Integer) continue;
    if (!out.empty()) out += ", ";
    out += p.key;
  }
  return out.empty() ? std::string("none") : out;
}

[[noreturn]] void bad(const std::string& dotted, const std::string& what) { throw InputError({}, dotted + ": " + what); }

const ParamDesc* numericParam(const std::string& dotted, const ModelDesc& d, const std::string& key,
                              const std::string& owner) {
  const ParamDesc* p = d.find(key);
  if (!p)
    bad(dotted, owner + " has no parameter '" + key + "' (its numeric parameters: " + numericKeys(d) + ")");
  if (p->kind != ParamKind::Real && p->kind != ParamKind::Integer)
    bad(dotted, "'" + key + "' of " + owner + " is not a number (its numeric parameters: " + numericKeys(d) + ")");
  return p;
}

}  // namespace

ParamTarget resolveTarget(const Scenario& s, const Json& written, const std::string& dotted) {
  const std::vector<std::string> k = splitDots(dotted);
  for (const auto& part : k)
    if (part.empty()) bad(dotted, "not a dotted scenario key (e.g. axes.x.controller.kp)");
  ParamTarget t;
  using B = ParamTarget::Block;
  if (k.size() == 1) {  // a top-level simulation key (sampling_time_s, ...)
    t.block = B::Sim;
    t.param = k[0];
    t.desc = numericParam(dotted, simulationDesc(), k[0], "the scenario");
    return t;
  }
  if (k[0] == "feed" || k[0] == "disturbance") {
    if (k.size() != 2) bad(dotted, "the " + k[0] + " block has no nested keys");
    t.block = k[0] == "feed" ? B::Feed : B::Disturbance;
    t.param = k[1];
    t.desc = numericParam(dotted, k[0] == "feed" ? feedDesc() : disturbanceDesc(), k[1], "the " + k[0] + " block");
    return t;
  }
  if (k[0] == "axes") {
    if (k.size() != 4) bad(dotted, "an axis key reads axes.<axis>.<plant|controller|imperfections>.<key>");
    const Json* axes = written.contains("axes") ? &written["axes"] : nullptr;
    if (!axes || !axes->is_object() || !axes->contains(k[1])) bad(dotted, "the scenario has no axis '" + k[1] + "'");
    for (int a = 0; a < s.naxes(); ++a)
      if (s.axes[a].name == k[1]) t.axis = a;
    if (t.axis < 0) bad(dotted, "the scenario has no axis '" + k[1] + "'");
    const AxisSpec& ax = s.axes[t.axis];
    t.param = k[3];
    const std::string owner = "axes." + k[1] + "." + k[2];
    if (k[2] == "controller") {
      t.block = B::AxisController;
      const ModelDesc* d = findModel(axisControllerDescs(), ax.controller.type);
      t.desc = numericParam(dotted, *d, k[3], "the '" + ax.controller.type + "' controller of axes." + k[1]);
    } else if (k[2] == "plant") {
      t.block = B::AxisPlant;
      const ModelDesc* d = findModel(plantDescs(), ax.plant.type);
      t.desc = numericParam(dotted, *d, k[3], "the '" + ax.plant.type + "' plant of axes." + k[1]);
    } else if (k[2] == "imperfections") {
      t.block = B::AxisImperfections;
      t.desc = numericParam(dotted, imperfectionsDesc(), k[3], owner);
    } else {
      bad(dotted, "an axis has plant, controller and imperfections, not '" + k[2] + "'");
    }
    return t;
  }
  if (k[0] == "contour") {
    if (k.size() != 3 || (k[1] != "controller" && k[1] != "estimator_params"))
      bad(dotted, "a contour key reads contour.controller.<key> or contour.estimator_params.<key>");
    t.param = k[2];
    if (k[1] == "controller") {
      t.block = B::ContourController;
      if (s.contourController.type == "none") bad(dotted, "the scenario has no contour controller");
      const ModelDesc* d = findModel(contourControllerDescs(), s.contourController.type);
      t.desc = numericParam(dotted, *d, k[2], "the '" + s.contourController.type + "' contour controller");
    } else {
      t.block = B::EstimatorParams;
      if (s.estimator == "none") bad(dotted, "the scenario has no contour estimator");
      const ModelDesc* d = findModel(estimatorDescs(), s.estimator);
      t.desc = numericParam(dotted, *d, k[2], "the '" + s.estimator + "' estimator");
    }
    return t;
  }
  if (k[0] == "path") bad(dotted, "path keys cannot be tuned (the geometry is the task, not a setting)");
  bad(dotted, "unknown scenario block '" + k[0] +
                  "' (tunable: the top-level simulation keys, feed, disturbance, axes, contour)");
}

const ParamValues& targetValues(const Scenario& s, const ParamTarget& t) {
  using B = ParamTarget::Block;
  switch (t.block) {
    case B::Sim: return s.sim;
    case B::Feed: return s.feed;
    case B::Disturbance: return s.disturbance;
    case B::AxisPlant: return s.axes[t.axis].plant.values;
    case B::AxisController: return s.axes[t.axis].controller.values;
    case B::AxisImperfections: return s.axes[t.axis].imperfections;
    case B::ContourController: return s.contourController.values;
    case B::EstimatorParams: return s.estimatorParams;
  }
  return s.sim;
}

ParamValues& targetValues(Scenario& s, const ParamTarget& t) {
  return const_cast<ParamValues&>(targetValues(static_cast<const Scenario&>(s), t));
}

double currentValue(const Scenario& s, const ParamTarget& t) {
  const ParamValues& v = targetValues(s, t);
  if (v.has(t.param)) return v.get(t.param);
  if (t.desc->optional) return std::numeric_limits<double>::quiet_NaN();
  return t.desc->def;
}

void setValue(Scenario& s, const ParamTarget& t, double v) {
  if (t.desc->kind == ParamKind::Integer) v = std::round(v);
  targetValues(s, t).set(t.param, v);
}

}  // namespace cl::tune
