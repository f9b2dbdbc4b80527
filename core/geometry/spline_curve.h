// Bezier curves, B-splines and NURBS, all stored as a sequence of (rational)
// Bezier pieces with their parameter ranges.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "geometry/bezier_piece.h"
#include "geometry/curve.h"

namespace cl::geo::detail {

// `breaks` has n + 1 increasing parameters, `cp` n * (degree + 1) homogeneous
// control points (piece k covers [breaks[k], breaks[k + 1]]). Pieces are halved
// further where their control polygon turns a lot, so that the boxes of the
// search tree stay tight; the curve itself does not change.
std::unique_ptr<Curve> makeSplineCurve(std::string kind, int degree, bool rational, std::vector<double> breaks,
                                       std::vector<Vec4> cp);

}  // namespace cl::geo::detail
