// The data behind the 3-D view, without VTK: a copy of the last simulation result in
// reused buffers, the magnified actual path (seed 002's contour-error vector drawn
// M times longer: nearest + M (actual - nearest)), its bounds, and the screen-space
// decimation of both polylines for a given camera window.
#pragma once

#include "camera_math.h"
#include "decimate.h"
#include "path_view_3d.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace cl::gui::view3d {

// One decimated polyline, ready for VTK: x y z interleaved (mm) and, for the actual
// path, the real contour error (mm) of each kept point.
struct PolylineOut {
  std::vector<double> xyz;
  std::vector<double> value;
  std::size_t size() const { return xyz.size() / 3; }
};

struct DecimationSettings {
  double finePx = 0.25;        // tolerance on screen, in pixels
  double coarseFactor = 12.0;  // off-screen samples: this many times coarser
  double valueFraction = 0.02; // scalar tolerance as a fraction of the largest error
  double viewMargin = 1.3;     // "on screen" = inside the window grown by this factor
};

class PathGeometry {
 public:
  // Copies the data (buffers keep their capacity between calls, so a live re-simulation
  // of the same size allocates nothing). Samples from the first non-finite value on are
  // dropped (a run that diverged); `nearest` of the wrong length means no magnification
  // is possible and `error` of the wrong length is recomputed as |actual - nearest|.
  void setData(const View3DData& data);
  // Clamped to [1, 10000]; recomputes the shown points and the bounds.
  void setMagnification(double m);
  double magnification() const { return mag_; }

  std::size_t samples() const { return err_.size(); }
  std::size_t referencePoints() const { return ref_.size() / 3; }
  bool empty() const { return samples() < 2 && referencePoints() < 2; }
  double errorMax() const { return errMax_; }
  // Bounds of the reference and the magnified actual path; an extent that is nearly
  // zero (a flat XY path) is padded so that the axes box stays a box.
  const Bounds& bounds() const { return bounds_; }

  void decimate(const ViewWindow& w, const DecimationSettings& s, PolylineOut& ref,
                PolylineOut& act);

 private:
  void updateShown();
  void fillInvTol(const std::vector<double>& xyz, const ViewWindow& w,
                  const DecimationSettings& s);
  void gather(const std::vector<double>& xyz, const std::vector<double>* value,
              PolylineOut& out) const;

  std::vector<double> ref_;      // reference polyline, xyz interleaved
  std::vector<double> actual_;   // true tool positions
  std::vector<double> nearest_;  // nearest path points (empty: none given)
  std::vector<double> err_;      // real contour error per sample, mm
  std::vector<double> shown_;    // nearest + M (actual - nearest)
  double mag_ = 1.0;
  double errMax_ = 0.0;
  Bounds bounds_{0, 1, 0, 1, 0, 1};

  std::vector<float> invTol_;
  std::vector<std::uint32_t> keep_;
  DecimateScratch scratch_;
};

}  // namespace cl::gui::view3d
