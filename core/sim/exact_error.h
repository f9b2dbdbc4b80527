// The exact (real) contour error of a tool position: its distance to the true path
// and the side it is on. Used by every kind of run: the simulation (true table
// positions) and a recorded capture (measured positions against the commanded path).
#pragma once

#include "geometry/curve.h"

namespace cl::sim {

struct ExactError {
  double distance = 0.0;  // >= 0
  double signedEps = 0.0; // SPEC section 9: positive when the tool is right of travel in XY
  double u = 0.0;         // curve parameter of the nearest path point
};

class ExactErrorStage {
 public:
  explicit ExactErrorStage(const geo::Curve& path) : path_(&path), tracker_(path) {}
  // Before each pass: the next position is searched over the whole path.
  void reset() { tracker_.reset(); }
  // Positions in sample order (the search starts at the previous nearest point).
  ExactError operator()(const geo::Vec3& pos) {
    const geo::Nearest nr = tracker_(pos);
    const geo::Vec3 tq = path_->tangent(nr.u);
    const geo::Vec3 toPath = nr.point - pos;
    const double side = toPath.x() * -tq.y() + toPath.y() * tq.x();  // (Q - P) . left normal
    return ExactError{nr.distance, side < 0 ? -nr.distance : nr.distance, nr.u};
  }

 private:
  const geo::Curve* path_;
  geo::NearestTracker tracker_;
};

}  // namespace cl::sim
