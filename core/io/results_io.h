// Run results on disk: trace.csv (one row per sample) and metrics.json
// (SPEC section 9), plus a human summary table.
#pragma once

#include <ostream>
#include <string>

#include "sim/simulation.h"
#include "sim/trace_recorder.h"
#include "util/json_doc.h"

namespace cl::io {

// Appends v exactly as printf("%.10g") writes it in the C locale (10
// significant digits, trailing zeros dropped), whatever the process locale, fast.
void appendNumber(std::string& out, double v);

// Header: t,xr,yr,zr,x,y,z,ex,ey,ez,ux,uy,uz,eps_real,eps_real_signed,eps_<model>...
void writeTraceCsv(std::ostream& os, const Trace& tr);

// The same file written row by row while the run goes (SimOptions::sink), for
// runs without compared models (their columns exist only after the run).
class TraceCsvWriter final : public sim::TraceSink {
 public:
  TraceCsvWriter(std::ostream& os, int naxes);  // writes the header
  void row(const sim::TraceRow& r) override;
  void finish();  // writes the rows still buffered

 private:
  std::ostream& os_;
  int naxes_;
  std::string buf_;
};

// metrics.json: {"samples", "contour_error": {...}, "estimators": {...},
// "iterations": [...], "tracking_error": {...}, "effort": {...}, "path": {...},
// "scenario": name, "paper": {...} when the scenario has the paper's numbers}.
// Values are rounded to 10 significant digits so files compare across runs.
Json metricsJson(const Scenario& s, const Metrics& m);

// The value at a dotted path ("contour_error.peak_mm", "iterations.2.ise_mm2") or null.
const Json* metricAt(const Json& metrics, const std::string& dotted);

// The summary printed by `contourlab-cli run`: our numbers, and the paper's beside
// them for paper presets.
void printSummary(std::ostream& os, const Scenario& s, const Json& metrics);

}  // namespace cl::io
