// The result of reading a toolpath file: a flat list of moves in machine
// coordinates (mm), each with its kind, feed and source line. G-code, DXF and CSV
// readers all produce this form; path_build.h turns it into a Curve.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "util/error.h"

namespace cl::gcode {

using Vec3 = Eigen::Vector3d;

enum class MoveKind : std::uint8_t { Rapid, Line, Arc, Spline };

// Arc planes as G17/G18/G19 define them. Arcs turn about the plane normal:
// XY about +Z, ZX (G18: first axis Z, second X) about +Y, YZ about +X.
enum class Plane : std::uint8_t { XY, ZX, YZ };

// 120 bytes: a million-line program holds a million of these.
struct Move {
  MoveKind kind = MoveKind::Line;
  Plane plane = Plane::XY;  // arcs only
  bool ccw = false;         // arcs: counter-clockwise about the plane normal (G3)
  std::uint16_t file = 0;   // index into Program::files
  std::uint16_t turns = 1;  // arcs: the P word (1 = less than one full turn or one circle)
  int line = 0;             // 1-based source line
  std::uint32_t spline = 0; // splines: index into Program::splines
  double feed = 0.0;        // mm/s; 0 for rapids
  Vec3 from = Vec3::Zero();
  Vec3 to = Vec3::Zero();
  Vec3 center = Vec3::Zero();  // arcs: centre in the plane of `from`
  double radius = 0.0;         // arcs (at the start)
  double radiusEnd = 0.0;      // arcs: LinuxCNC's spiral, radius linear in the angle up to this; 0 = a circle
  double sweep = 0.0;          // arcs: signed angle in rad (> 0 counter-clockwise)
};

// Spline pieces (G5 cubic, G5.1 quadratic, G5.2/G5.3 NURBS, DXF splines,
// interpolated CSV points). The knot vector is always complete.
struct Spline {
  enum class Form : std::uint8_t { Cubic, Quadratic, Nurbs, BSpline };
  Form form = Form::BSpline;
  int degree = 3;
  std::vector<Vec3> points;
  std::vector<double> weights;  // empty = all 1 (polynomial)
  std::vector<double> knots;
};

struct Warning {
  SourceLoc loc;
  std::string message;
  // "warning: FILE:LINE:COL: message"
  std::string formatted() const;
};

struct Program {
  std::vector<std::string> files;  // [0] is the main file; then subroutine files
  std::vector<Move> moves;
  std::vector<Spline> splines;
  std::vector<Warning> warnings;
  double dwellSeconds = 0.0;  // G4 and cycle dwells (for the cycle time)
  long long blocks = 0;       // executed blocks
};

const char* kindName(MoveKind k);
const char* planeName(Plane p);

}  // namespace cl::gcode
