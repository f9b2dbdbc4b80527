// The table of scenario path types: one ModelDesc per type (for docs and the GUI)
// plus the keys the reader insists on. path_json.cpp validates against it, so the
// documented keys and the accepted keys cannot drift apart.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "util/param.h"

namespace cl::geo::detail {

struct PathType {
  ModelDesc desc;
  std::vector<std::string> required;  // keys without a default
  bool fromFile = false;              // read by the importer (gcode, dxf, csv)
};

const std::vector<PathType>& pathTypes();
const PathType* findPathType(std::string_view type);

}  // namespace cl::geo::detail
