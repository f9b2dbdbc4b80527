// Per-move figures of a Program without building any geometry: lengths, an exact
// bounding box and the cycle time (what the CLI's --summary prints).
#pragma once

#include "gcode/program.h"

namespace cl::gcode {

double moveLength(const Program& p, const Move& m);

struct Summary {
  long long moves = 0, feedMoves = 0, rapidMoves = 0, lines = 0, arcs = 0, splines = 0;
  double feedLength = 0, rapidLength = 0;  // mm
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // bounding box of all moves (mm)
  double feedTime = 0, rapidTime = 0, dwellTime = 0;  // s, constant feed
  bool feedTimeKnown = true;  // false when a feed move has no feed and no default was given
  double totalTime() const { return feedTime + rapidTime + dwellTime; }
};
// Cycle time with a constant feed profile: feed moves at their F (G93 moves in
// their programmed time; moves without a feed, as from DXF or CSV, at
// defaultFeedMmS when it is > 0), rapids at rapidMmS, plus dwells.
Summary summarize(const Program& p, double rapidMmS, double defaultFeedMmS = 0.0);

}  // namespace cl::gcode
