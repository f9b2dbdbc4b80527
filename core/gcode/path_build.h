// From a Program (moves) to the Curve the simulation follows.
#pragma once

#include <memory>

#include "gcode/program.h"
#include "geometry/curve.h"

namespace cl::gcode {

struct BuildOptions {
  // Rapids::Skip: the path runs from the first feed move to the last; rapids
  // between feed chains stay in it as Rapid pieces (so it is continuous) and
  // leading and trailing rapids are dropped. Rapids::Simulate: every move,
  // rapids at rapidMmS.
  enum class Rapids { Skip, Simulate } rapids = Rapids::Skip;
  // Which feed chains (runs of feed moves between rapids) to keep when rapids
  // are skipped: all of them, the first, or the longest (then no rapids remain).
  enum class Chain { All, First, Longest } chain = Chain::All;
  double rapidMmS = 100.0;  // feed given to rapid pieces (mm/s)
  bool programFeed = true;  // false: feed 0 on every piece = use the scenario's feed
  double gapTol = 1e-6;     // mm, passed to makeComposite
  // Where errors point when the selection is empty.
  std::string fileForErrors;
};

// One move as a curve (line, arc/helix, Bezier, B-spline or NURBS).
std::unique_ptr<geo::Curve> makeMoveCurve(const Program& p, const Move& m);

// The path as a composite with one SegmentInfo per piece. An empty selection
// (no feed moves) is an InputError naming the file.
std::unique_ptr<geo::Curve> buildPath(const Program& p, const BuildOptions& options);

}  // namespace cl::gcode
