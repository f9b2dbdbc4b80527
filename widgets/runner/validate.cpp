#include "runner/validate.h"

#include "sim/validate.h"

namespace cl::gui {

namespace {

// The GUI has no file: messages name the key; the axes are "the machine".
class GuiPlaces final : public ScenarioPlaces {
 public:
  std::string missingZ() const override { return "the machine has no Z axis"; }
};

}  // namespace

void validateScenario(const Scenario& s) { validate(s, ValidateOptions{}, GuiPlaces{}); }

void validateAgainstPath(const Scenario& s, const geo::Curve& path) {
  ValidateOptions opt;
  opt.path = &path;
  validate(s, opt, GuiPlaces{});
}

}  // namespace cl::gui
