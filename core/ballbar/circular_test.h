// Circular tests as runs (issue 14): the path type `circular_test` runs the circle
// once per direction, each as its own arc run through simulate() with lead-in and
// lead-out arcs of lead_deg (so the data arc of 360 deg is at full feed and past
// the start transient), and analyses the data arcs of both directions together.
// A plain `circle` of at least one turn (or an `arc` of 360 deg) is a one-direction
// test. ballbarJson() is the ballbar.json of SPEC section 10.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "analysis/ballbar.h"
#include "sim/simulation.h"

namespace cl::analysis {

struct CircularTestSpec {
  geo::Vec3 center = geo::Vec3::Zero();
  double radius = 0;
  std::vector<int> directions;  // +1 ccw, -1 cw, in run order
  double leadDeg = 0;
  double startDeg = 0;
  std::string plane = "XY";
  int axis[2] = {0, 1};                    // indices of the plane's first and second axis
  geo::Vec3 e1 = geo::Vec3::UnitX(), e2 = geo::Vec3::UnitY();
  bool ownPath = false;  // a circle/arc path: run the scenario's own path, data = first turn
};

// The test the scenario's path describes. Throws InputError at `located` (the
// "path" node of the file; may be null) when the path is not a full circle.
CircularTestSpec circularTestSpec(const Scenario& s, const JsonNode* located = nullptr);

struct CircularTestRun {
  int direction = 1;
  SimResult sim;
  std::vector<double> p, q;  // actual positions of the data arc in plane coordinates
};

struct CircularTestResult {
  CircularTestSpec spec;
  double feed = 0;
  std::vector<CircularTestRun> runs;
  BallbarReport report;
};

// The arc one direction runs (lead-in, 360 deg of data, lead-out).
std::unique_ptr<geo::Curve> circularTestArc(const CircularTestSpec& spec, int direction);

// Simulates every direction and analyses them.
CircularTestResult runCircularTest(const Scenario& s, const CircularTestSpec& spec, const SimOptions& opt = {});
// The analysis part alone: cuts the data arcs out of runs[i].sim and analyses them.
void analyseCircularTest(CircularTestResult& r);

// A recording that holds the directions one after the other (a `run` of a
// circular_test scenario, a capture): the commanded positions ref[axis] are split at
// their reversals into one stretch per direction, and the data arc of each is the
// middle 360 deg of its commanded travel (for a circular_test: [lead, lead + 360)).
// pos[axis] are the actual positions, t the time stamps (s). feed <= 0: the mean
// commanded speed over the data arcs. Throws InputError at locate(k) (k the first
// sample of the offending stretch) when a direction covers less than 360 deg.
struct Recording {
  const std::vector<double>* t = nullptr;
  const std::vector<double>* ref = nullptr;  // [3], indexed by axis
  const std::vector<double>* pos = nullptr;  // [3]
  std::size_t size() const { return t ? t->size() : 0; }
};
CircularTestResult analyseRecordedCircularTest(const CircularTestSpec& spec, double feed, const Recording& rec,
                                               const std::function<SourceLoc(std::size_t)>& locate = {});

// The test a recording describes when it has no path of its own: the least-squares
// circle of the commanded positions in the XY plane, every direction the record
// holds. Throws InputError at `where` when the commanded positions are not a circle.
CircularTestSpec recordedCircleSpec(const Recording& rec, const SourceLoc& where);

Json ballbarJson(const CircularTestResult& r);
// A diagnosis as every table prints it (CLI, PDF, GUI): the value to the resolution
// that means something in its unit (0.01 um, 1 us, 0.1 ppm or um/m, 1 um of period),
// "(?)" appended when the fit is poor; its share of G(b) ("12.3 %", "< 0.1 %", "-").
std::string diagnosisValueText(const Diagnosis& d, bool poorFit);
std::string diagnosisShareText(const Diagnosis& d);
// "ccw" or "cw".
std::string directionName(int direction);

// The summary table the CLI prints.
std::string ballbarSummary(const CircularTestResult& r);

}  // namespace cl::analysis
