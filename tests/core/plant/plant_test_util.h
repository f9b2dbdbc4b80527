// Small helpers shared by the plant tests.
#pragma once

#include <memory>
#include <string>

#include "plant/axis_plant.h"
#include "util/json_doc.h"
#include "util/param.h"

namespace cl::test {

// Builds a plant from a JSON object such as {"type": "type1", "gain_per_s": 10}.
inline std::unique_ptr<AxisPlant> plantFromJson(const std::string& json, double T) {
  auto doc = JsonDoc::parse(json, "plant.json");
  const std::string type = doc->root().at("type").string();
  const ModelDesc* desc = findModel(plantDescs(), type);
  ModelConfig cfg{type, readParams(doc->root(), *desc)};
  return makePlant(cfg, PlantContext{T});
}

inline double relErr(double got, double want) {
  return std::abs(got - want) / std::max(std::abs(want), 1e-300);
}

}  // namespace cl::test
