// Identification of (K_T, K_R) from the measured average forces of one test: the
// inverse of averageForces() (seed 003 section 3.1: "one test gives one pair").
#pragma once

#include <string>

#include "cutting/end_mill.h"

namespace cl::cutting {

struct Identification {
  bool physical = false;  // false: no K_T > 0, K_R >= 0 explains the forces
  Coefficients k;         // the algebraic solution (set even when not physical)
  std::string reason;     // why there is no physical solution; empty when physical
};

// With c = N_f K_T f AD / (2 pi) and the arc integrals S2, SC, the averages are
// Fx = c (SC - K_R S2) and Fy = c (S2 + K_R SC), a linear system in (c, c K_R) with
// determinant S2^2 + SC^2 > 0, so the solution is unique:
//   c = (Fx SC + Fy S2) / (S2^2 + SC^2),   K_R = (Fy SC - Fx S2) / (Fx SC + Fy S2).
Identification identify(const CuttingConditions& c, double fxN, double fyN);

}  // namespace cl::cutting
