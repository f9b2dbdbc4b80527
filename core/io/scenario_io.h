// Scenario files (SPEC section 9): reading with located errors, writing in the same
// format, and the Markdown reference of every key (docs/scenario.md).
#pragma once

#include <memory>
#include <string>

#include "geometry/curve.h"
#include "sim/scenario.h"
#include "util/json_doc.h"

namespace cl::io {

struct LoadedScenario {
  Scenario scenario;
  // The path, built while reading (so its errors point into the file) and shared
  // by every run of this scenario.
  std::shared_ptr<const geo::Curve> path;
};

// Reads and validates a scenario file. Every problem is an InputError with the
// file, line and column of the offending key or value.
LoadedScenario readScenarioFile(const std::string& fileName);
LoadedScenario readScenario(const JsonDoc& doc);
LoadedScenario readScenarioText(const std::string& text, const std::string& fileName = "");

// Writes a scenario as JSON text (key order as in the docs; every parameter written).
std::string writeScenario(const Scenario& s);
Json scenarioToJson(const Scenario& s);

// docs/scenario.md, generated from the parameter descriptions.
std::string scenarioReferenceMarkdown();

}  // namespace cl::io
