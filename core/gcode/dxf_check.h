// A first pass over an ASCII DXF file before dxflib reads it. dxflib reads
// whatever it is given (a bad number becomes 0, a truncated file just ends), so
// this pass makes every such defect a located error: group codes must be
// integers, coordinate and integer values must parse, and the file must end
// with "0 / EOF". A DXF is a sequence of groups, each two lines: code, value.
#pragma once

#include <string>

namespace cl::gcode {

void checkDxfText(const std::string& path, const std::string& text);

}  // namespace cl::gcode
