// The batch-estimator stage: the compared contour-error models evaluated on a
// finished pass in one call each (ContourEstimator::runBatch), scored against the
// exact signed error (seed 001 Tables 3-4: peak and ISE of estimate - real).
// Works on any recorded trace: a simulated pass or a machine capture.
#pragma once

#include <string>
#include <vector>

#include "estimate/contour_estimator.h"
#include "sim/simulation.h"

namespace cl::sim {

struct BatchInput {
  TraceView view;                           // reference and measured positions
  const std::vector<double>* epsRealSigned = nullptr;  // exact signed error per row
  const std::vector<char>* counted = nullptr;          // rows in the metrics; null = all
  EstimatorContext context;                 // the true path, T, axes
};

// Runs each model named in `s.compareEstimators` (the in-loop estimator's
// parameters for the model the scenario uses, the defaults otherwise); writes the
// estimates to models (one per name, in order) and appends the scores.
void runBatchEstimators(const Scenario& s, const BatchInput& in, std::vector<Trace::Model>& models,
                        std::vector<Metrics::EstimatorScore>& scores);

}  // namespace cl::sim
