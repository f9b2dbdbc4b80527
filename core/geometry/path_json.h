// Builds the scenario's "path" object (SPEC section 9 path types) into a Curve.
// Every error is an InputError at the offending key: unknown keys, wrong types,
// degenerate geometry (zero-length line, zero radius, bad knots, weights <= 0).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "geometry/curve.h"
#include "params/param.h"
#include "util/json_doc.h"

namespace cl::geo {

std::unique_ptr<Curve> buildPath(const JsonNode& path, const std::string& baseDir);

// One description per path type, for docs/scenario.md and the GUI's path panel.
// Array-valued keys (points, knots, ...) are listed with kind Text and a doc line.
std::vector<const ModelDesc*> pathDescs();

}  // namespace cl::geo
