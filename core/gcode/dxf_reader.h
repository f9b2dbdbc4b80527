// DXF drawings (ASCII) through Debian's dxflib: LINE, ARC, CIRCLE, ELLIPSE,
// LWPOLYLINE and POLYLINE (with bulges), SPLINE (control points -> B-spline or
// NURBS; fit points only -> interpolating cubic). Coordinates are scaled to mm
// from the header's $INSUNITS. Entities come out unordered, one piece each;
// chain.h joins them into contours.
#pragma once

#include <string>
#include <vector>

#include "gcode/chain.h"
#include "gcode/program.h"

namespace cl::gcode {

struct DxfOptions {
  std::string layer;  // empty = every layer; compared without regard to case
  enum class Units { Auto, Mm, Inch } units = Units::Auto;  // Auto = $INSUNITS
};

struct DxfDrawing {
  Program program;                  // every move of every piece, in file order
  std::vector<PieceSpan> pieces;    // one per entity (a polyline is one piece)
  std::vector<std::string> layers;  // layers that hold usable entities
  double mmPerUnit = 1.0;
};

// The file is checked first (group codes, numbers, the closing EOF), so an
// unreadable, binary or truncated file is an InputError at its line.
DxfDrawing readDxf(const std::string& path, const DxfOptions& options);

}  // namespace cl::gcode
