// Models of the specific cutting-force coefficients over cutting conditions (seed
// 003 section 3): least squares A and B (eq 8) and the neural network (eqs 9-24).
// All of them map the five conditions of section 3.2 to (K_T, K_R) and are saved
// as one JSON model file ("contourlab.cutting_model") that `cutting fit --out`
// writes and `cutting forces --model` and the simulation's cutting disturbance read.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cutting/end_mill.h"
#include "util/json_doc.h"

namespace cl::cutting {

// Inputs of section 3.2: tool diameter, radial and axial depth, feed per tooth,
// cutting speed.
struct ModelInputs {
  double d = 0.0;   // mm
  double rd = 0.0;  // mm
  double ad = 0.0;  // mm
  double f = 0.0;   // mm/tooth
  double v = 0.0;   // m/min
};
ModelInputs inputsOf(const CuttingConditions& c);

// One training pair: conditions and the coefficients identified from its test.
struct FitSample {
  ModelInputs in;
  Coefficients k;
};

class CoefficientModel {
 public:
  virtual ~CoefficientModel() = default;
  virtual std::string_view method() const = 0;  // "lms-a", "lms-b" or "nn"
  // Thread-safe and allocation-free (the simulation calls it while running).
  virtual Coefficients predict(const ModelInputs& in) const = 0;
  // The whole model file, format header included.
  virtual Json toJson() const = 0;
};

inline constexpr const char* kModelFormat = "contourlab.cutting_model";

// Reads a model file's root object; errors are located in its document.
std::unique_ptr<CoefficientModel> modelFromJson(const JsonNode& root);
std::unique_ptr<CoefficientModel> loadModel(const std::string& path);

// Shared by the model readers: the format header keys every model file has.
void checkModelHeader(const JsonNode& root, std::string_view method);

}  // namespace cl::cutting
