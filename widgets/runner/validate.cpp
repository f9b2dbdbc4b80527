#include "runner/validate.h"

#include "control/axis_controller.h"
#include "control/contour_controller.h"
#include "estimate/contour_estimator.h"
#include "plant/axis_plant.h"
#include "plant/imperfections.h"
#include "util/error.h"

namespace cl::gui {

namespace {

const ModelDesc& modelOrThrow(const std::vector<const ModelDesc*>& table, const std::string& type,
                              const std::string& where) {
  const ModelDesc* d = findModel(table, type);
  if (!d) throw InputError({}, where + ": unknown type '" + type + "' (known: " + listTypes(table) + ")");
  return *d;
}

}  // namespace

void validateScenario(const Scenario& s) {
  checkParams(s.sim, simulationDesc(), "scenario");
  checkParams(s.feed, feedDesc(), "feed");
  checkParams(s.disturbance, disturbanceDesc(), "disturbance");
  if (s.axes.size() < 2 || s.axes.size() > 3) throw InputError({}, "axes: need x and y (and optionally z)");
  for (const AxisSpec& a : s.axes) {
    const std::string w = "axes." + a.name;
    checkParams(a.plant.values, modelOrThrow(plantDescs(), a.plant.type, w + ".plant"), w + ".plant");
    checkParams(a.controller.values,
                modelOrThrow(axisControllerDescs(), a.controller.type, w + ".controller"), w + ".controller");
    checkParams(a.imperfections, imperfectionsDesc(), w + ".imperfections");
  }
  if (s.estimator != "none")
    checkParams(s.estimatorParams, modelOrThrow(estimatorDescs(), s.estimator, "contour.estimator"),
                "contour.estimator_params");
  checkParams(s.contourController.values,
              modelOrThrow(contourControllerDescs(), s.contourController.type, "contour.controller"),
              "contour.controller");
  if (s.contourController.type != "none" && s.estimator == "none" &&
      makeContourController(s.contourController)->needsEstimate())
    throw InputError({}, "contour controller '" + s.contourController.type +
                             "' needs an estimator: pick one under Control > Estimator");
  for (const std::string& e : s.compareEstimators) modelOrThrow(estimatorDescs(), e, "compare_estimators");
}

void validateAgainstPath(const Scenario& s, const geo::Curve& path) {
  if (path.dim() < 3) return;
  if (s.naxes() < 3) throw InputError({}, "the path is 3-D (z varies) but the machine has no Z axis");
  auto check = [](const std::string& name, const std::string& where) {
    if (name == "none") return;
    const ModelDesc* d = findModel(estimatorDescs(), name);
    if (d && !makeEstimator(ModelConfig{name, defaultValues(*d)})->supports3D())
      throw InputError({}, where + ": estimator '" + name + "' is 2-D only and the path is 3-D");
  };
  check(s.estimator, "contour.estimator");
  for (const std::string& e : s.compareEstimators) check(e, "compare_estimators");
}

}  // namespace cl::gui
