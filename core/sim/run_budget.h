// The run budget: before a run allocates anything per sample, its size is
// estimated (samples = (path duration + settle time) / T per pass, times the
// passes; memory = the per-sample arrays it will keep) and a run beyond the budget
// is refused with an error that names the key most responsible and the estimate:
//   feed.rate_mm_s: the run would need 6.3e10 samples (limit 1e8, raise with --max-samples)
// instead of running for minutes and ending in std::bad_alloc. Default: 10^8
// samples (about 30 s of simulation on one core) and half of the machine's memory.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "sim/scenario.h"
#include "util/error.h"
#include "util/json_doc.h"

namespace cl::sim {

class ReferenceStage;

struct RunBudget {
  double maxSamples = 1e8;  // simulated samples of one run, all passes together
  double maxBytes = 0;      // per-sample storage of one run; 0 = half of the physical memory
};

struct RunEstimate {
  double knotSamples = 0;    // per pass (an upper bound while the reference is streamed)
  double settleSamples = 0;  // per pass
  double passes = 1;
  double samples = 0;        // all passes
  double bytes = 0;          // per-sample storage (trace, recorded reference)
  double pathLength = 0, duration = 0;
};

// A run refused by the budget; key() is the dotted scenario key blamed ("feed.rate_mm_s").
class RunBudgetError : public InputError {
 public:
  RunBudgetError(std::string key, const std::string& message)
      : InputError({}, key + ": " + message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// Bytes stored per sample by a run that keeps its trace (naxes axes, nModels compared models).
double traceBytesPerSample(int naxes, std::size_t nModels);

RunEstimate estimateRun(const Scenario& s, const ReferenceStage& ref, double bytesPerSample);
// Throws RunBudgetError when the estimate exceeds the budget.
void checkRunBudget(const Scenario& s, const RunEstimate& e, const RunBudget& budget);
// Half of the physical memory (the default of RunBudget::maxBytes).
double defaultMemoryBudget();

// A sample limit as given on a command line ("1e9", "250000000"): a finite number
// >= 1, or nothing.
std::optional<double> parseSampleLimit(std::string_view text);

// 6.3e10, 1e8, 0.0025: `digits` significant digits, for messages.
std::string roughNumber(double v, int digits = 2);

// Where a dotted scenario key ("feed.rate_mm_s", "path.radius") stands in the
// scenario file: its value, else the nearest enclosing block that is written,
// else 1:1.
SourceLoc locateScenarioKey(const JsonDoc& doc, const std::string& dotted);

}  // namespace cl::sim
