#include "cutting/coefficient_model.h"

#include "cutting/lms.h"
#include "cutting/mlp.h"

namespace cl::cutting {

ModelInputs inputsOf(const CuttingConditions& c) {
  return ModelInputs{c.diameterMm, c.radialDepthMm, c.axialDepthMm, c.feedPerToothMm(), c.cuttingSpeedMMin()};
}

void checkModelHeader(const JsonNode& root, std::string_view method) {
  root.requireObject();
  JsonNode format = root.at("format");
  if (format.string() != kModelFormat)
    format.fail("format must be \"" + std::string(kModelFormat) + "\" (not a ContourLab cutting model)");
  JsonNode version = root.at("version");
  if (version.integer() != 1) version.fail("version " + std::to_string(version.integer()) + " is not supported (only 1)");
  JsonNode m = root.at("method");
  if (m.string() != method) m.fail("method must be \"" + std::string(method) + "\"");
}

std::unique_ptr<CoefficientModel> modelFromJson(const JsonNode& root) {
  root.requireObject();
  JsonNode m = root.at("method");
  std::string method = m.string();
  if (method == "lms-a" || method == "lms-b") return std::make_unique<LmsModel>(LmsModel::fromJson(root));
  if (method == "nn") return std::make_unique<MlpModel>(MlpModel::fromJson(root));
  m.fail("method = \"" + method + "\" is not one of lms-a, lms-b or nn");
}

std::unique_ptr<CoefficientModel> loadModel(const std::string& path) {
  auto doc = JsonDoc::load(path);
  return modelFromJson(doc->root());
}

}  // namespace cl::cutting
