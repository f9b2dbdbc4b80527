// The one check of a whole scenario: every rule that spans more than one block
// (a contour controller that needs an estimator, 3-D paths and the z axis, 2-D-only
// estimators on 3-D paths, the axes, the compared models, files that must exist,
// the feed against the path) plus every block against its parameter description.
// The scenario reader (core/io), the GUI's runner and the study reader all call
// validate(); nothing else re-implements these rules.
//
// Messages are located: with the JsonDoc the scenario came from, at the line and
// column of the offending key (DocPlaces); otherwise they name the key path
// ("contour.controller.type: ...").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "geometry/curve.h"
#include "sim/scenario.h"
#include "util/error.h"
#include "util/json_doc.h"

namespace cl {

// One broken rule. `key` is a dotted key path into the scenario JSON with array
// indices ("contour.controller.type", "compare_estimators[1]", "path").
struct ValidationIssue {
  std::string key;
  std::string message;       // the sentence, without place
  bool namesKey = false;     // the message already starts with the key path
};

// Where a scenario's keys are, and how messages name the path and the axes.
class ScenarioPlaces {
 public:
  virtual ~ScenarioPlaces() = default;
  // The place of `key` (see ValidationIssue); nullopt: the message names the key.
  virtual std::optional<SourceLoc> locate(const std::string& key) const;
  // "the path", "path 'spiral'" (a study names its paths).
  virtual std::string pathName() const;
  // The end of "the path is 3-D (z varies) but ...".
  virtual std::string missingZ() const;
};

// Places in the file a scenario was read from: the deepest key of `key` that the
// file has (a default that is not written points at its block). `pointerPrefix`
// is the JSON pointer of the scenario object inside the document ("" = the root).
class DocPlaces : public ScenarioPlaces {
 public:
  explicit DocPlaces(const JsonDoc& doc, std::string pointerPrefix = "") : doc_(doc), prefix_(std::move(pointerPrefix)) {}
  std::optional<SourceLoc> locate(const std::string& key) const override;

 private:
  const JsonDoc& doc_;
  std::string prefix_;
};

// "contour.controller.type" -> "/contour/controller/type", "a[2]" -> "/a/2".
std::string keyPathToPointer(const std::string& key);

struct ValidateOptions {
  // The built path, for the rules that need it (3-D, feed against length); null:
  // those rules are skipped.
  const geo::Curve* path = nullptr;
  // Check that the files the parameters name exist (e.g. neuro weights). The
  // scenario reader leaves it to the run, which reports a missing file itself.
  bool files = true;
};

// Every broken rule, in a fixed order (empty: the scenario is valid).
std::vector<ValidationIssue> scenarioIssues(const Scenario& s, const ValidateOptions& opt = {},
                                            const ScenarioPlaces& places = ScenarioPlaces{});
// Throws InputError for the first broken rule, at its place.
void validate(const Scenario& s, const ValidateOptions& opt = {}, const ScenarioPlaces& places = ScenarioPlaces{});
// The InputError of one issue, located by `places`.
InputError issueError(const ValidationIssue& issue, const ScenarioPlaces& places);

}  // namespace cl
