// The simulated run of the loaded scenario laid over a measured one (a capture):
// the simulated quantities resampled at the measured sample times, so that every
// time plot keeps one time axis, and the residual measured - simulated of the
// signed real contour error. Both records are aligned at their first sample
// (t - t[0]): a capture's clock rarely starts at 0, a simulated run always does.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "runner/run_types.h"

namespace cl::gui {

struct Overlay {
  RunOutputPtr simulated;  // the scenario's run (its own samples, for the XY view)
  // At the measured sample times; NaN where the measured record is longer than
  // the simulated one (no extrapolation).
  std::vector<double> epsSigned;  // simulated signed real contour error, mm
  std::vector<double> err[3];     // simulated tracking errors, mm
  std::vector<double> residual;   // measured - simulated signed contour error, mm
  std::size_t overlapSamples = 0;  // measured samples inside the simulated span
  double residualRms = 0.0;        // over those samples, mm
  double residualPeak = 0.0;       // max |residual| over those samples, mm
};

using OverlayPtr = std::shared_ptr<const Overlay>;

// Linear interpolation of (tx, y) at the times tq, both ascending (one pass:
// O(n + m)); NaN outside [tx.front(), tx.back()]. tShift is added to tx first.
void resampleLinear(const std::vector<double>& tx, const std::vector<double>& y, double tShift,
                    const std::vector<double>& tq, std::vector<double>& out);

// The overlay of `simulated` on `measured`; null when either has no samples.
OverlayPtr makeOverlay(const RunOutput& measured, const RunOutputPtr& simulated);

}  // namespace cl::gui
