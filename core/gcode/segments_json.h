// The CLI's JSON forms of a Program (SPEC section 9): the move list of
// `contourlab-cli gcode FILE --segments` and the `--summary` object. Numbers are
// printed with at most 6 decimals (1 nm) so golden files are stable.
#pragma once

#include <ostream>
#include <string>

#include "gcode/summary.h"
#include "gcode/program.h"

namespace cl::gcode {

// "12.5", "-0.000001", "0" (never "-0")
std::string jsonNumber(double v);

// A JSON array, one move per line:
//   {"kind":"line"|"arc"|"rapid"|"spline","from":[x,y,z],"to":[x,y,z],
//    arcs: "center":[..],"ccw":bool,"plane":"xy"|"zx"|"yz","radius":r,"turns":n,"sweep_deg":d,
//    splines: "form":"cubic"|"quadratic"|"nurbs"|"bspline","degree":p,"points":[[..]..],
//             "weights":[..] (rational only),"knots":[..],
//    feed moves: "feed_mm_s":f, always "line":N, and "file" for moves read from
//    a subroutine file}
void writeSegments(std::ostream& os, const Program& p);

struct SummaryExtras {
  std::string file;
  double rapidMmS = 100.0;
  // The speed profile of the cycle time. For anything but "constant" the caller
  // gives the motion time of the whole program (-2 = unknown: a move without a feed).
  std::string profile = "constant";
  double motionTime = -1.0;
  long long pathPieces = -1;  // < 0: not reported
  double pathLength = 0.0;
};
void writeSummary(std::ostream& os, const Program& p, const Summary& s, const SummaryExtras& extras);

}  // namespace cl::gcode
