// What the controllers and estimators see at one sample k (t = k T).
#pragma once

#include "geometry/curve.h"

namespace cl {

using geo::Vec3;

struct SampleState {
  int k = 0;
  double t = 0.0;
  int naxes = 2;          // 2 (X, Y) or 3 (X, Y, Z); unused components are 0
  Vec3 ref = Vec3::Zero();     // reference knot point P*(k), mm
  Vec3 refVel = Vec3::Zero();  // reference velocity, mm/s
  Vec3 refAcc = Vec3::Zero();  // reference acceleration, mm/s^2
  double refU = 0.0;           // curve parameter of the reference point
  Vec3 pos = Vec3::Zero();     // measured tool position P(k), mm
  Vec3 vel = Vec3::Zero();     // measured tool velocity (backward difference), mm/s
  Vec3 err = Vec3::Zero();     // tracking error ref - pos, mm
  // The plant input commanded at sample k-1 (axis controller outputs plus the
  // contour controller's output correction, before saturation); 0 at k = 0 and
  // wherever no loop runs (batch evaluation of a recorded trace).
  Vec3 lastInput = Vec3::Zero();
};

}  // namespace cl
