// A capture analysed like a run: a simulated trace.csv read back as a capture gives
// the run's own metrics; alignment by nearest point; far paths are rejected.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "capture/analyse.h"
#include "geometry/curves.h"
#include "io/results_io.h"
#include "io/scenario_io.h"

namespace cl::capture {
namespace {

const char* kScenario = R"({
  "name": "arc for capture", "sampling_time_s": 0.001,
  "path": {"type": "arc", "center": [0, 0], "radius": 8, "start_deg": -30, "end_deg": 200, "ccw": true},
  "feed": {"rate_mm_s": 40, "profile": "constant"},
  "axes": {
    "x": {"plant": {"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10.0},
          "controller": {"type": "pid", "kp": 5, "kd": 0.1}},
    "y": {"plant": {"type": "type1", "time_constant_s": 0.065, "gain_per_s": 11.5},
          "controller": {"type": "pid", "kp": 5, "kd": 0.1}}},
  "compare_estimators": ["tangent", "circle", "velocity", "vector_estimate", "knot_point", "parametric"]
})";

struct SimRun {
  io::LoadedScenario ls;
  SimResult r;
  std::string traceCsv;
};

SimRun simulateRun() {
  SimRun run{io::readScenarioText(kScenario, "arc.json"), {}, {}};
  run.r = simulate(run.ls.scenario, *run.ls.path);
  std::ostringstream os;
  io::writeTraceCsv(os, run.r.trace);
  run.traceCsv = os.str();
  return run;
}

LoadedCapture asCapture(const SimRun& run, bool withPath) {
  LoadedCapture c;
  c.name = run.ls.scenario.name;
  c.spec.file = "trace.csv";
  c.spec.format = Format::Trace;
  c.data = parseCapture(run.traceCsv, c.spec);
  if (withPath) {
    c.path = run.ls.scenario.path;
    c.curve = run.ls.path;
  }
  c.compareEstimators = run.ls.scenario.compareEstimators;
  return c;
}

double num(const Json& j, const std::string& dotted) {
  const Json* v = io::metricAt(j, dotted);
  EXPECT_TRUE(v && v->is_number()) << dotted;
  return v && v->is_number() ? v->get<double>() : NAN;
}

TEST(AnalyseCapture, SimulatedTraceGivesTheRunsMetrics) {
  SimRun run = simulateRun();
  LoadedCapture c = asCapture(run, true);
  Analysis an = analyseCapture(c);
  Json sim = io::metricsJson(run.ls.scenario, run.r.metrics);
  Json cap = analysisMetricsJson(an, c);
  EXPECT_EQ(cap["source"], "capture");
  EXPECT_EQ(cap["samples"], sim["samples"]);
  // trace.csv holds 10 significant digits: positions below 10 mm are exact to 5e-10.
  for (const char* k : {"contour_error.peak_mm", "contour_error.mean_mm", "contour_error.rms_mm",
                        "tracking_error.x.peak_mm", "tracking_error.x.rms_mm", "tracking_error.y.peak_mm",
                        "tracking_error.y.mean_mm", "path.length_mm", "path.duration_s",
                        "iterations.1.peak_mm"})
    EXPECT_NEAR(num(cap, k), num(sim, k), 1e-9) << k;
  // Sums over the run: relative.
  for (const char* k : {"contour_error.ise_mm2", "tracking_error.x.ise_mm2", "effort.x.rms", "effort.y.peak"})
    EXPECT_NEAR(num(cap, k), num(sim, k), 1e-8 * std::fabs(num(sim, k))) << k;
  EXPECT_NEAR(num(cap, "path.max_chord_error_mm"), num(sim, "path.max_chord_error_mm"), 1e-9);
  // Every estimator scored on the recording as on the simulated trace. The capture
  // has no interpolator: the reference velocity and acceleration are rebuilt from the
  // path and the commanded samples, so two roundings of 5e-10 meet here.
  // Per sample: 2e-9 mm. The velocity model adds the reference velocity itself (not
  // its direction) to the tool's, so the rounding of the positions shows 10x more
  // there, and on the final two samples, where the interpolator's shortened last
  // step has a speed the positions do not carry, it differs by more.
  const std::size_t n = an.result.trace.size();
  for (std::size_t i = 0; i < an.result.trace.models.size(); ++i) {
    const std::string& name = an.result.trace.models[i].name;
    const bool velocity = name == "velocity";
    double worst = 0;
    for (std::size_t k = 0; k + (velocity ? 2 : 0) < n; ++k)
      worst = std::max(worst, std::fabs(an.result.trace.models[i].eps[k] - run.r.trace.models[i].eps[k]));
    EXPECT_LT(worst, velocity ? 3e-8 : 2e-9) << name;
    if (!velocity) {
      EXPECT_NEAR(num(cap, "estimators." + name + ".peak_diff_mm"), num(sim, "estimators." + name + ".peak_diff_mm"),
                  2e-9)
          << name;
      // sqrt(ISE) is a norm: it moves by at most sqrt(n) times the largest change.
      EXPECT_NEAR(std::sqrt(num(cap, "estimators." + name + ".ise_diff_mm2")),
                  std::sqrt(num(sim, "estimators." + name + ".ise_diff_mm2")), std::sqrt(double(n)) * 2e-9)
          << name;
    }
    std::printf("%s: largest per-sample difference %.3g mm\n", name.c_str(), worst);
  }
}

TEST(AnalyseCapture, RecordingStartingMidPathIsAlignedByNearestPoint) {
  SimRun run = simulateRun();
  LoadedCapture full = asCapture(run, true);
  // Drop the first 120 rows (header kept): the recording starts somewhere on the arc.
  std::istringstream in(run.traceCsv);
  std::string line, cut;
  std::getline(in, line);
  cut = line + "\n";
  for (int i = 0; std::getline(in, line); ++i)
    if (i >= 120) cut += line + "\n";
  LoadedCapture c = full;
  c.data = parseCapture(cut, c.spec);
  Analysis an = analyseCapture(c);
  ASSERT_EQ(an.result.trace.size() + 120, run.r.trace.size());
  for (std::size_t k = 0; k < an.result.trace.size(); k += 37)
    EXPECT_NEAR(an.result.trace.epsRealSigned[k], run.r.trace.epsRealSigned[k + 120], 1e-9) << k;
}

TEST(AnalyseCapture, PolylineThroughCommandedSamplesOfALine) {
  // Commanded samples on a straight line: the polyline is that line, so the contour
  // error is the exact perpendicular distance (0.3 mm here).
  std::string text = "t,xr,yr,x,y\n";
  for (int k = 0; k < 50; ++k) {
    double s = 0.1 * k;
    std::ostringstream row;
    row << 0.001 * k << "," << s * 0.6 << "," << s * 0.8 << "," << s * 0.6 + 0.3 * 0.8 << "," << s * 0.8 - 0.3 * 0.6
        << "\n";
    text += row.str();
  }
  LoadedCapture c;
  c.spec.file = "line.csv";
  c.data = parseCapture(text, c.spec);
  Analysis an = analyseCapture(c);
  for (std::size_t k = 2; k < 47; ++k) {
    EXPECT_NEAR(an.result.trace.epsReal[k], 0.3, 1e-12);
    EXPECT_NEAR(an.result.trace.epsRealSigned[k], 0.3, 1e-12);  // right of travel: positive
  }
  AnalyseOptions spline;
  spline.spline = true;
  Analysis as = analyseCapture(c, spline);
  EXPECT_NEAR(as.result.trace.epsReal[25], 0.3, 1e-9);
}

TEST(AnalyseCapture, PathFarFromTheActualPositionsIsALocatedError) {
  SimRun run = simulateRun();
  LoadedCapture c = asCapture(run, true);
  c.curve = geo::makeLine(geo::Vec3(100, 100, 0), geo::Vec3(200, 100, 0));
  c.pathLoc = SourceLoc{"cap.json", 4, 11};
  try {
    analyseCapture(c);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 4);
    EXPECT_NE(e.message().find("never come within 10 mm"), std::string::npos) << e.message();
  }
}

}  // namespace
}  // namespace cl::capture
