// Small B-spline toolkit for the readers: evaluation (de Boor, rational),
// length and sampling of the Spline records in a Program, plus the global cubic
// interpolation used for CSV points and DXF fit points. The path itself is
// built by core/geometry; these serve inverse-time feeds, summaries and
// bounding boxes without a geometry object.
#pragma once

#include <string>
#include <vector>

#include "gcode/program.h"

namespace cl::gcode {

constexpr int kMaxSplineDegree = 15;

// Empty when the spline is well formed, else what is wrong.
std::string checkSpline(const Spline& s);

double splineT0(const Spline& s);
double splineT1(const Spline& s);
Vec3 splinePoint(const Spline& s, double t);
// Arc length from chord sums on every knot span, Richardson-extrapolated
// (relative error far below 1e-9 for smooth pieces).
double splineLength(const Spline& s);
// perSpan + 1 points on each non-empty knot span (shared ends once).
void sampleSpline(const Spline& s, int perSpan, std::vector<Vec3>& out);

// Cubic (or lower degree for < 4 points) B-spline through `points` with
// chord-length parameters and averaged knots (global interpolation, e.g.
// Piegl & Tiller, The NURBS Book, sec. 9.2.1). Consecutive points must differ.
Spline interpolateSpline(const std::vector<Vec3>& points);

}  // namespace cl::gcode
