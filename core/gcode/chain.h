// Joins unordered pieces (DXF entities) into contours: a piece whose end lies
// within a tolerance of another piece's start or end continues the contour,
// reversed when needed. End points are found through a hash grid, so chaining
// N pieces takes O(N) time.
#pragma once

#include <cstddef>
#include <vector>

#include "gcode/program.h"

namespace cl::gcode {

struct PieceSpan {
  std::size_t first = 0, count = 0;  // moves [first, first + count) of a Program
};

// Reverses one move in place (direction of travel, arc sense, spline order).
void reverseMove(Program& p, Move& m);

// Contours in the order of their first piece in the file; each is a run of
// feed moves and consecutive contours are joined by a rapid move. Lines are
// snapped so that joints are exact; arcs and splines keep their ends (gaps stay
// below `tol`, which the composite is then built with).
Program chainPieces(const Program& in, const std::vector<PieceSpan>& pieces, double tol);

}  // namespace cl::gcode
