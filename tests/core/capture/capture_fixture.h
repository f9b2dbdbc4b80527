// Captures made by our own simulator from known plants, for the capture tests.
#pragma once

#include "capture/capture_file.h"
#include "io/scenario_io.h"
#include "sim/simulation.h"

namespace cl::capture::testing {

// The run as a machine would have recorded it: commanded and measured positions,
// the drive input when `withU` (else closed-loop identification through the
// scenario's controllers).
inline LoadedCapture fromRun(const io::LoadedScenario& ls, const SimResult& r, bool withU) {
  const Trace& tr = r.trace;
  LoadedCapture c;
  c.name = ls.scenario.name;
  c.spec.file = "simulated";
  CaptureData& d = c.data;
  d.file = "simulated";
  d.naxes = tr.naxes;
  d.hasU = withU;
  d.t = tr.t;
  d.nominalT = ls.scenario.T();
  for (int a = 0; a < tr.naxes; ++a) {
    d.ref[a] = tr.ref[a];
    d.pos[a] = tr.meas[a];
    if (withU) d.u[a] = tr.u[a];
  }
  d.line.resize(tr.size());
  for (std::size_t k = 0; k < tr.size(); ++k) d.line[k] = static_cast<int>(k) + 2;
  for (const auto& a : ls.scenario.axes) {
    c.axes.push_back(a);
    c.axisHasPlant.push_back(false);
  }
  c.path = ls.scenario.path;
  c.curve = ls.path;
  return c;
}

}  // namespace cl::capture::testing
