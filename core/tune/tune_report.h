// What a tune writes: result.json (values, before / after figures, evaluations,
// feasible), history.csv (one row per evaluation) and tuned.json (the first
// scenario of the set with the best values, runnable by `contourlab-cli run`).
#pragma once

#include <string>

#include "tune/optimise.h"
#include "tune/tune.h"
#include "util/json_doc.h"

namespace cl::tune {

Json resultJson(const TuneSpec& spec, const TuneResult& r);
// eval,start,<variable keys>,objective,feasible,<constraint violations>,status
std::string historyCsv(const TuneSpec& spec, const TuneResult& r);
std::string tunedScenarioText(const TuneSpec& spec, const TuneResult& r);
// A few lines for the terminal: before -> after, the values, feasibility.
std::string summaryText(const TuneSpec& spec, const TuneResult& r);

}  // namespace cl::tune
