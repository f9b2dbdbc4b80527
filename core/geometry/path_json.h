// Builds the scenario's "path" object (SPEC section 9 path types) into a Curve.
// Every error is an InputError at the offending key: unknown keys, wrong types,
// degenerate geometry (zero-length line, zero radius, bad knots, weights <= 0).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/curve.h"
#include "util/param.h"
#include "util/json_doc.h"

namespace cl::geo {

// Reads the file-based path types ("gcode", "dxf", "csv"); supplied by core/io so
// that geometry does not depend on the file readers.
using PathFileImporter = std::function<std::unique_ptr<Curve>(
    const JsonNode& path, std::string_view type, const std::string& baseDir)>;

// `importer` may be empty: file-based types are then an InputError at "type".
std::unique_ptr<Curve> buildPath(const JsonNode& path, const std::string& baseDir,
                                 const PathFileImporter& importer = {});

// One description per path type, for docs/scenario.md and the GUI's path panel.
// Array-valued keys (points, knots, ...) are listed with kind Text and a doc line.
std::vector<const ModelDesc*> pathDescs();

}  // namespace cl::geo
