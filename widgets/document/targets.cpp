#include "document/targets.h"

#include <cctype>

#include "control/axis_controller.h"
#include "control/contour_controller.h"
#include "estimate/contour_estimator.h"
#include "geometry/path_json.h"
#include "sim/scenario.h"
#include "plant/axis_plant.h"
#include "plant/imperfections.h"

namespace cl::gui {

namespace {

bool hasAxis(const Scenario& s, const Target& t) { return t.axis >= 0 && t.axis < s.naxes(); }

}  // namespace

ParamValues* valuesAt(Scenario& s, const Target& t) {
  return const_cast<ParamValues*>(valuesAt(static_cast<const Scenario&>(s), t));
}

const ParamValues* valuesAt(const Scenario& s, const Target& t) {
  switch (t.block) {
    case Block::Simulation: return &s.sim;
    case Block::Feed: return &s.feed;
    case Block::Disturbance: return &s.disturbance;
    case Block::Plant: return hasAxis(s, t) ? &s.axes[t.axis].plant.values : nullptr;
    case Block::AxisController: return hasAxis(s, t) ? &s.axes[t.axis].controller.values : nullptr;
    case Block::Imperfections: return hasAxis(s, t) ? &s.axes[t.axis].imperfections : nullptr;
    case Block::Estimator: return &s.estimatorParams;
    case Block::ContourController: return &s.contourController.values;
    case Block::Path: return nullptr;
  }
  return nullptr;
}

ModelConfig* modelAt(Scenario& s, const Target& t) {
  switch (t.block) {
    case Block::Plant: return hasAxis(s, t) ? &s.axes[t.axis].plant : nullptr;
    case Block::AxisController: return hasAxis(s, t) ? &s.axes[t.axis].controller : nullptr;
    case Block::ContourController: return &s.contourController;
    default: return nullptr;
  }
}

const ModelDesc* descAt(const Scenario& s, const Target& t) {
  switch (t.block) {
    case Block::Simulation: return &simulationDesc();
    case Block::Feed: return &feedDesc();
    case Block::Disturbance: return &disturbanceDesc();
    case Block::Plant: return hasAxis(s, t) ? findModel(plantDescs(), s.axes[t.axis].plant.type) : nullptr;
    case Block::AxisController:
      return hasAxis(s, t) ? findModel(axisControllerDescs(), s.axes[t.axis].controller.type) : nullptr;
    case Block::Imperfections: return &imperfectionsDesc();
    case Block::Estimator: return findModel(estimatorDescs(), s.estimator);
    case Block::ContourController: return findModel(contourControllerDescs(), s.contourController.type);
    case Block::Path:
      return s.path.is_object() ? findModel(pathTypeDescs(), s.path.value("type", std::string())) : nullptr;
  }
  return nullptr;
}

std::string targetName(const Scenario& s, const Target& t) {
  const std::string axis = hasAxis(s, t) ? "axes." + s.axes[t.axis].name : "axes.?";
  switch (t.block) {
    case Block::Simulation: return "scenario";
    case Block::Feed: return "feed";
    case Block::Disturbance: return "disturbance";
    case Block::Plant: return axis + ".plant";
    case Block::AxisController: return axis + ".controller";
    case Block::Imperfections: return axis + ".imperfections";
    case Block::Estimator: return "contour.estimator_params";
    case Block::ContourController: return "contour.controller";
    case Block::Path: return "path";
  }
  return "";
}

std::string targetLabel(const Scenario& s, const Target& t) {
  std::string axis = "?";
  if (hasAxis(s, t)) {
    axis = s.axes[t.axis].name;
    for (char& c : axis) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  switch (t.block) {
    case Block::Simulation: return "Run";
    case Block::Feed: return "Feed";
    case Block::Disturbance: return "Disturbance";
    case Block::Plant: return axis + "-axis drive";
    case Block::AxisController: return axis + "-axis";
    case Block::Imperfections: return axis + "-axis";
    case Block::Estimator: return "Estimator";
    case Block::ContourController: return "Contour controller";
    case Block::Path: return "Path";
  }
  return "";
}

std::string typeAt(const Scenario& s, const Target& t) {
  switch (t.block) {
    case Block::Path: return s.path.is_object() ? s.path.value("type", std::string()) : std::string();
    case Block::Estimator: return s.estimator;
    case Block::Plant: return hasAxis(s, t) ? s.axes[t.axis].plant.type : std::string();
    case Block::AxisController: return hasAxis(s, t) ? s.axes[t.axis].controller.type : std::string();
    case Block::ContourController: return s.contourController.type;
    default: return std::string();
  }
}

std::vector<const ModelDesc*> tableAt(const Target& t) {
  switch (t.block) {
    case Block::Path: return pathTypeDescs();
    case Block::Estimator: return estimatorDescs();
    case Block::Plant: return plantDescs();
    case Block::AxisController: return axisControllerDescs();
    case Block::ContourController: return contourControllerDescs();
    default: return {};
  }
}

}  // namespace cl::gui
