// The optimiser on the contour error (issue 13 item 4; SPEC section 10): the gains
// of a scenario tuned by NLopt on the real contour error summed over a tuning set
// of scenarios, under margin, effort and matched-axes constraints. TUNE.json is
// read with located errors before anything runs (docs/tuning.md "Optimiser").
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "io/scenario_io.h"
#include "tune/variables.h"
#include "util/error.h"

namespace cl::tune {

enum class Objective { Peak, Ise, Rms, Mean };
enum class Algorithm { Bobyqa, NelderMead, Crs2, Isres, Cobyla };

struct TuneScenario {
  std::string file;  // as resolved against TUNE.json's folder
  io::LoadedScenario loaded;
  Json written;  // the scenario file's JSON (variables are resolved against it)
};

struct TuneVariable {
  std::string key;
  double min = 0, max = 0;
  bool log = false;                 // optimised in log10 space
  std::vector<ParamTarget> targets;  // one per scenario of the set
  SourceLoc loc;                    // of the key in TUNE.json
};

struct TuneConstraints {
  std::optional<double> phaseMarginDeg;  // every axis >= this
  std::optional<double> gainMarginDb;    // every axis >= this
  // Peak |u| of every axis (plant input units) <= the limit; "saturation" uses each
  // axis's plant saturation (times kSaturationShare: the applied input never exceeds it).
  bool effortPeak = false;
  std::optional<double> effortLimit;  // absent with effortPeak: each plant's saturation
  std::optional<double> matchAxes;    // relative K_v tolerance (true = 0.01)
  SourceLoc phaseLoc, gainLoc, effortLoc, matchLoc;
  bool any() const { return phaseMarginDeg || gainMarginDb || effortPeak || matchAxes; }
  // Names of the active constraints in a fixed order (history.csv columns).
  std::vector<std::string> names() const;
};

// The effort constraint with "saturation": the peak must stay below this share of it.
constexpr double kSaturationShare = 0.99;

struct TuneSpec {
  std::string file;  // TUNE.json as named
  std::vector<TuneScenario> scenarios;
  std::vector<TuneVariable> variables;
  Objective objective = Objective::Peak;
  Algorithm algorithm = Algorithm::Bobyqa;
  TuneConstraints constraints;
  int maxEvaluations = 200;
  std::uint32_t seed = 1;
  int starts = 1;   // independent optimiser runs (start 0 from the scenario's values)
  int threads = 0;  // 0 = one per hardware thread
  SourceLoc algorithmLoc;
};

TuneSpec readTuneFile(const std::string& fileName);
TuneSpec readTune(const JsonDoc& doc);

const char* objectiveName(Objective o);
const char* algorithmName(Algorithm a);

}  // namespace cl::tune
