// The table of contour controllers, by type.
#include "control/ccc.h"
#include "control/cec.h"
#include "control/contour_controller.h"
#include "control/vgccc.h"
// The neuro-contouring controller (seed 000) lives in control/neuro.
#include "control/neuro/neuro_entry.h"

namespace cl {

namespace {

// No contour controller: the axes run on their own controllers only.
class NoContourController final : public ContourController {
 public:
  std::string_view type() const override { return "none"; }
  void reset(const ContourControllerContext&, bool) override {}
  bool needsEstimate() const override { return false; }
};

const ModelDesc& noneDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "contour_controller";
    m.type = "none";
    m.label = "None (axis controllers only)";
    m.doc = "No cross-coupling: each axis follows its own reference.";
    return m;
  }();
  return d;
}

std::unique_ptr<ContourController> makeNone(const ParamValues&) {
  return std::make_unique<NoContourController>();
}

}  // namespace

const std::vector<ContourControllerEntry>& contourControllerTable() {
  static const std::vector<ContourControllerEntry> table = {
      {&noneDesc(), &makeNone},
      {&cccDesc(), &makeCcc},
      {&vgcccDesc(), &makeVgccc},
      {&cecDesc(), &makeCec},
      neuroControllerEntry(),
  };
  return table;
}

std::vector<const ModelDesc*> contourControllerDescs() {
  std::vector<const ModelDesc*> out;
  for (const auto& e : contourControllerTable()) out.push_back(e.desc);
  return out;
}

std::unique_ptr<ContourController> makeContourController(const ModelConfig& cfg) {
  for (const auto& e : contourControllerTable())
    if (e.desc->type == cfg.type) return e.make(cfg.values);
  throw InputError({}, "unknown contour controller '" + cfg.type + "'");
}

}  // namespace cl
