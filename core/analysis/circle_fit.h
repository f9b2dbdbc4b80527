// Ballbar-style evaluation of one circular run (ISO 230-4 style figures): radial
// deviation of the tool from the nominal circle against the angle, the circular
// deviation about the least-squares circle, and the radial range about the
// nominal centre. Used by the GUI's polar plot, the ballbar analysis of both
// directions (analysis/ballbar.h) and the CLI.
#pragma once

#include <optional>
#include <vector>

#include "geometry/curve.h"
#include "util/json_doc.h"

namespace cl::analysis {

struct Circle2 {
  double cx = 0, cy = 0, r = 0;
};

// Least-squares circle through the points (algebraic fit, Kasa: minimises
// sum (x^2 + y^2 + D x + E y + F)^2, which for points near a circle gives the
// same centre as the geometric fit to first order). nullopt for fewer than 3
// points or collinear points.
std::optional<Circle2> fitCircle(const double* x, const double* y, std::size_t n);

// The nominal circle of a path: the centre and radius of a "circle" or "arc"
// path object, otherwise a least-squares circle through the drawn reference when
// the path really is one (every point within 1e-6 R of it and at least a
// quarter turn covered: G-code arcs, NURBS circles). nullopt for other paths.
std::optional<Circle2> nominalCircle(const Json& path, const std::vector<geo::Vec3>& reference);

struct BallbarFigures {
  Circle2 nominal;
  Circle2 lsq;                     // least-squares circle of the tool positions
  double radialDevMax = 0;         // F_max: largest |P - c| - R about the nominal circle, mm
  double radialDevMin = 0;         // F_min: smallest (most negative) one, mm
  double radialRange = 0;          // F_max - F_min, mm
  double circularDeviation = 0;    // G: max - min of |P - c_lsq|, mm
  double centreOffset = 0;         // |c_lsq - c|, mm
};

struct BallbarData {
  std::vector<double> angleDeg;   // of each sample about the nominal centre, [0, 360)
  std::vector<double> deviation;  // |P - c| - R, mm
  BallbarFigures fig;
};

BallbarData ballbar(const Circle2& nominal, const double* x, const double* y, std::size_t n);

}  // namespace cl::analysis
