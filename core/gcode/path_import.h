// Paths read from files: scenario path types "gcode", "dxf" and "csv".
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/curve.h"
#include "util/json_doc.h"
#include "util/param.h"

namespace cl::io {

// Receives each warning as one formatted line "warning: FILE:LINE:COL: ...".
using WarningSink = std::function<void(const std::string& formattedWarning)>;

// `path` is the scenario's path object whose "type" is gcode, dxf or csv. File
// names are resolved against baseDir. Errors are InputError with FILE:LINE:COL of
// the file being read (or of the scenario key when the key itself is wrong).
// Warnings of the readers go to std::cerr.
std::unique_ptr<geo::Curve> importPath(const JsonNode& path, std::string_view type,
                                       const std::string& baseDir);
// The same, with the warnings handed to `warn` (the GUI shows them).
std::unique_ptr<geo::Curve> importPath(const JsonNode& path, std::string_view type,
                                       const std::string& baseDir, const WarningSink& warn);

// The path-file formats, one row each: the scenario path type, a label for file
// dialogs and the file extensions (lower case, without the dot) it is read from.
// The CLI, the GUI's file dialogs and drag-and-drop all take their lists from here.
struct PathFormat {
  std::string_view type;   // "gcode", "dxf", "csv"
  std::string_view label;  // "G-code", "DXF drawing", "CSV points"
  std::vector<std::string_view> extensions;
};
const std::vector<PathFormat>& pathFormats();
// The path type of a file by its extension (any case), or "" when no format has it.
std::string_view pathTypeForFile(std::string_view file);
// A file-dialog filter, "Path files (*.ngc *.nc ...);;G-code (*.ngc ...);;...;;All
// files (*)" for all formats, or only the format `type` and "All files (*)".
std::string pathFileFilter(std::string_view type = {});

// The keys of the three path types (docs/scenario.md, the GUI's path panel).
// "file" / "text" are Text parameters; "type" is not listed.
std::vector<const ModelDesc*> importPathDescs();

}  // namespace cl::io
