// Geometric machine errors for ground truth (issue 14, SPEC section 10): the
// scenario's "machine" block maps the table position the axes reach to the position
// the tool actually has, p_act = g(p_table). The control loop does not see them (the
// encoders sit on the axes), so they act after the simulation as a stage of its own
// on the recorded trace: positions, tracking errors and the exact contour error are
// recomputed. Formulas (docs/ballbar.md):
//   x_act = x (1 + s_x) + alpha y + A_x sin(2 pi x / L_x)
//   y_act = y (1 + s_y)           + A_y sin(2 pi y / L_y)
//   z_act = z (1 + s_z)           + A_z sin(2 pi z / L_z)
// with s the scale errors (ppm), alpha the XY squareness (um/m: x grows by alpha per
// mm of y, the Y axis leaning towards +X) and A, L the cyclic (screw pitch) errors.
#pragma once

#include <cmath>
#include <numbers>

#include "geometry/curve.h"
#include "util/json_doc.h"
#include "util/param.h"

namespace cl::analysis {

struct MachineErrors {
  double squarenessUmPerM = 0;
  double scalePpm[3] = {0, 0, 0};
  double cyclicUm[3] = {0, 0, 0};
  double cyclicPeriodMm[3] = {5, 5, 5};

  bool any() const {
    bool a = squarenessUmPerM != 0;
    for (int i = 0; i < 3; ++i) a = a || scalePpm[i] != 0 || cyclicUm[i] != 0;
    return a;
  }
  // Actual tool position of a table position.
  geo::Vec3 actual(const geo::Vec3& p) const {
    geo::Vec3 a;
    for (int i = 0; i < 3; ++i) {
      a[i] = p[i] * (1 + 1e-6 * scalePpm[i]);
      if (cyclicUm[i] != 0) a[i] += 1e-3 * cyclicUm[i] * std::sin(2 * std::numbers::pi * p[i] / cyclicPeriodMm[i]);
    }
    a[0] += 1e-6 * squarenessUmPerM * p[1];
    return a;
  }
};

// The keys of "machine", flattened for docs/scenario.md ("scale_ppm.x" is
// machine.scale_ppm.x).
const ModelDesc& machineErrorsDesc();
// Reads the "machine" object (located errors: unknown key, wrong type, range).
MachineErrors readMachineErrors(const JsonNode& node);
// The object as the scenario writer saves it (only nonzero entries).
Json machineErrorsJson(const MachineErrors& m);

// The stage: turns the recorded table positions of `tr` (a sim Trace: naxes, size(),
// pos, ref, err, epsReal, epsRealSigned, nearestU) into actual positions and recomputes
// the tracking and exact contour errors against `path`. Nothing happens when !m.any().
template <class TraceT>
void applyMachineErrors(const MachineErrors& m, const geo::Curve& path, TraceT& tr) {
  if (!m.any()) return;
  geo::NearestTracker tracker(path);
  const int na = tr.naxes;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    geo::Vec3 p = geo::Vec3::Zero();
    for (int a = 0; a < na; ++a) p[a] = tr.pos[a][k];
    p = m.actual(p);
    for (int a = 0; a < na; ++a) {
      tr.pos[a][k] = p[a];
      tr.err[a][k] = tr.ref[a][k] - p[a];
    }
    // The same exact distance and SPEC sign as the simulation loop records.
    const geo::Nearest nr = tracker(p);
    const geo::Vec3 t = path.tangent(nr.u);
    const geo::Vec3 toPath = nr.point - p;
    const double side = toPath.x() * -t.y() + toPath.y() * t.x();
    tr.epsReal[k] = nr.distance;
    tr.epsRealSigned[k] = side < 0 ? -nr.distance : nr.distance;
    tr.nearestU[k] = nr.u;
  }
}

}  // namespace cl::analysis
