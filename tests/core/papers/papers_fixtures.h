// Running the paper presets of resources/scenarios/papers.
#pragma once

#include <map>
#include <string>

#include "io/results_io.h"
#include "io/scenario_io.h"
#include "sim/simulation.h"
#include "study/study.h"

namespace cl::test {

inline std::string paperFile(const std::string& name) {
  return std::string(CONTOURLAB_SOURCE_DIR) + "/resources/scenarios/papers/" + name;
}

// metrics.json of a preset run.
inline Json runPreset(const std::string& name) {
  io::LoadedScenario ls = io::readScenarioFile(paperFile(name));
  SimOptions opt;
  opt.recordTrace = false;
  SimResult r = simulate(ls.scenario, *ls.path, opt);
  return io::metricsJson(ls.scenario, r.metrics);
}

inline double metric(const Json& m, const std::string& key) {
  const Json* v = io::metricAt(m, key);
  return v && v->is_number() ? v->get<double>() : -1.0;
}

// A study's table as {"path/estimator/controller[/value]": {metric key: value}}.
struct StudyTable {
  std::map<std::string, std::vector<double>> rows;
  study::StudySpec spec;
  double at(const std::string& row, std::size_t metricIndex) const { return rows.at(row).at(metricIndex); }
};

inline StudyTable runStudy(const std::string& name) {
  StudyTable t;
  t.spec = study::readStudyFile(paperFile(name));
  auto results = study::runStudy(t.spec);
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& c = t.spec.cases[i];
    std::string key = t.spec.paths[c.path].label + "/" + c.estimator + "/" + study::caseController(t.spec, c);
    if (c.swept) key += "/" + std::to_string(c.value);
    t.rows[key] = results[i].values;
  }
  return t;
}

}  // namespace cl::test
