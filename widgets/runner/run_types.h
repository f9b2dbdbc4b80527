// What the GUI hands the simulation worker and what comes back. Both are plain
// data so they can cross threads by value (requests) or by shared pointer
// (results, which are large and read-only once made).
#pragma once

#include <QMetaType>

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "geometry/curve.h"
#include "sim/scenario.h"
#include "sim/simulation.h"
#include "util/json_doc.h"

namespace cl::gui {

using Clock = std::chrono::steady_clock;

struct RunRequest {
  std::uint64_t id = 0;  // strictly increasing per runner
  Scenario scenario;
  // A path already built for exactly scenario.path (from the file reader); null lets
  // the worker build it (and reuse it while the path stays the same).
  std::shared_ptr<const geo::Curve> path;
  Clock::time_point submitted = Clock::now();
};

// Everything the plots and tables need from one run, prepared on the worker thread
// so the GUI thread only copies numbers into the plots.
struct RunOutput {
  std::uint64_t id = 0;
  Scenario scenario;
  std::shared_ptr<const geo::Curve> path;
  SimResult result;
  Json metrics;  // io::metricsJson(scenario, result.metrics)
  // The path as a polyline fine enough to draw (chord error far below the error
  // scale), and the nearest path point of every sample (for the magnified plot).
  std::vector<geo::Vec3> referencePolyline;
  std::vector<double> nearest[3];
  double simulateMs = 0.0;  // wall time of simulate() on the worker
  double totalMs = 0.0;     // wall time of the whole job on the worker
  Clock::time_point submitted;
  std::vector<std::string> warnings;
};

using RunOutputPtr = std::shared_ptr<const RunOutput>;

// Why a run produced no result.
struct RunFailure {
  enum class Kind { BadInput, Unstable, Cancelled, Internal };
  std::uint64_t id = 0;
  Kind kind = Kind::Internal;
  std::string message;  // one line, "error: ..." for bad input
};

}  // namespace cl::gui

Q_DECLARE_METATYPE(cl::gui::RunOutputPtr)
Q_DECLARE_METATYPE(cl::gui::RunFailure)
