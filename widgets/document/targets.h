// Addresses of the parameter blocks inside a Scenario, so panels and undo
// commands can name "the X axis's controller" without knowing the struct.
#pragma once

#include <string>
#include <vector>

#include "sim/scenario.h"

namespace cl::gui {

enum class Block { Simulation, Feed, Disturbance, Plant, AxisController, Imperfections, Estimator, ContourController, Path };

struct Target {
  Block block = Block::Simulation;
  int axis = 0;  // for the per-axis blocks
  bool operator==(const Target&) const = default;
};

// The values of a block (nullptr for Path, which is JSON, or a missing axis).
ParamValues* valuesAt(Scenario& s, const Target& t);
const ParamValues* valuesAt(const Scenario& s, const Target& t);
// The model config of a block that has a type (plant, controllers); else nullptr.
ModelConfig* modelAt(Scenario& s, const Target& t);
// The description the block's values follow (nullptr if none, e.g. estimator "none").
const ModelDesc* descAt(const Scenario& s, const Target& t);
// The block as the scenario file names it: "axes.x.controller", "feed", "path".
std::string targetName(const Scenario& s, const Target& t);
// The block as people name it (undo texts): "X-axis", "X-axis drive", "Feed".
std::string targetLabel(const Scenario& s, const Target& t);
// The model type of a block with a type ("pid", "circle", "none"); else empty.
std::string typeAt(const Scenario& s, const Target& t);
// The models a block chooses from; empty for blocks without a type.
std::vector<const ModelDesc*> tableAt(const Target& t);

}  // namespace cl::gui
