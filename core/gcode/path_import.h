// Paths read from files: scenario path types "gcode", "dxf" and "csv".
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "geometry/curve.h"
#include "util/json_doc.h"

namespace cl::io {

// `path` is the scenario's path object whose "type" is gcode, dxf or csv. File
// names are resolved against baseDir. Errors are InputError with FILE:LINE:COL of
// the file being read (or of the scenario key when the key itself is wrong).
std::unique_ptr<geo::Curve> importPath(const JsonNode& path, std::string_view type,
                                       const std::string& baseDir);

}  // namespace cl::io
