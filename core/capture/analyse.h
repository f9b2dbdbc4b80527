// A capture analysed like a simulated run (SPEC section 10): the real contour error
// (exact distance of every actual position from the commanded path), tracking
// errors, every compared estimator, the same Trace and Metrics as simulate().
//
// This is the "capture" composition of the pipeline: the recorded samples stand in
// for the interpolator and the control loop; the contour-error, estimator and
// metrics steps are the ones a simulated run uses (geo::NearestTracker,
// ContourEstimator::runBatch, errorStats, io::metricsJson).
#pragma once

#include <memory>

#include "capture/capture_file.h"
#include "sim/simulation.h"

namespace cl::capture {

struct AnalyseOptions {
  bool spline = false;          // without a path: interpolating spline instead of a polyline
  double maxDistanceMm = 10.0;  // the actual positions must come this close to the path
};

struct Analysis {
  Scenario scenario;  // name and axes (for metricsJson); no plants
  std::shared_ptr<const geo::Curve> path;
  SimResult result;
};

// The path through the commanded samples (consecutive repeats dropped): a polyline,
// or the interpolating cubic B-spline through them.
std::unique_ptr<geo::Curve> commandedPath(const CaptureData& d, bool spline);

Analysis analyseCapture(const LoadedCapture& c, const AnalyseOptions& opt = {});

// metrics.json as `run` writes it, with "source": "capture" and the capture's
// file and warnings.
Json analysisMetricsJson(const Analysis& a, const LoadedCapture& c);

}  // namespace cl::capture
