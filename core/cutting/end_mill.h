// Mechanistic end-milling force model of seed 003 section 2 (Kline, DeVor & Lindberg
// chip-load model): chip thickness t_c = f sin(beta) (eq 1), tangential and radial
// elemental forces dF_tan = K_T D_z t_c, dF_rad = K_R dF_tan (eqs 2-4), the tooth angle
// of disc i, flute k with helix (eq 5) and the X/Y sums (eqs 6-7).
//
// Units: mm, N, N/mm^2 for K_T (the paper prints N/m^2: 0.4047e10 N/m^2 = 4047 N/mm^2),
// K_R dimensionless, feed in mm/min at the machine and mm/tooth in the model.
//
// Angle convention (the paper's, which reproduces its Tables 2, 3 and 5): beta is
// measured from the normal of the feed, the tool turns so that beta decreases in time
// (eq 5: beta = -theta + ...), and the engaged arc is beta in [0, psi] for down
// (climb) milling and [pi - psi, pi] for up milling, psi = acos(1 - 2 RD / D). Fx is
// the component along the feed of the force the cut applies to the tool, Fy its
// component along the left normal of the feed (docs/cutting.md derives this).
#pragma once

#include <vector>

namespace cl::cutting {

enum class MillingMode { Down, Up };

struct CuttingConditions {
  double diameterMm = 16.0;
  int flutes = 2;
  double helixDeg = 30.0;  // does not change the average force, only its time history
  double radialDepthMm = 2.0;
  double axialDepthMm = 20.0;
  double spindleRpm = 600.0;
  double feedMmMin = 85.0;
  MillingMode mode = MillingMode::Down;

  double feedPerToothMm() const { return feedMmMin / (spindleRpm * flutes); }
  double cuttingSpeedMMin() const;  // V = pi D n / 1000
  double engagementRad() const;     // psi = acos(1 - 2 RD / D), 0 < psi <= pi
};

// Throws cl::InputError (without a place) naming the first bad quantity:
// non-finite or non-positive sizes, speeds or feeds, radial depth > diameter,
// fewer than one flute, helix outside [0, 80) degrees.
void validate(const CuttingConditions& c);

// Specific cutting-force coefficients of eq 4 and eq 3.
struct Coefficients {
  double ktNmm2 = 0.0;  // K_T, N/mm^2
  double kr = 0.0;      // K_R, dimensionless
};

struct Forces {
  double fx = 0.0;  // N, along the feed
  double fy = 0.0;  // N, normal to the feed
  double resultant() const;
};

// Integrals of sin^2(beta) and sin(beta) cos(beta) over the engaged arc; the
// average force over a revolution is N_f K_T f AD / (2 pi) times combinations of them.
struct ArcIntegrals {
  double sin2 = 0.0;
  double sinCos = 0.0;
};
ArcIntegrals arcIntegrals(const CuttingConditions& c);

// Closed-form average of eqs 7a/7b over one revolution: each disc sweeps the whole
// circle once, so the helix only shifts phases and drops out:
//   Fx = N_f K_T f AD / (2 pi) * (-K_R S2 + SC),  Fy = N_f K_T f AD / (2 pi) * (K_R SC + S2).
Forces averageForces(const CuttingConditions& c, const Coefficients& k);

// Geometry of eqs 5-7 precomputed for fast evaluation at any spindle angle: the
// angle offset of every (disc, flute) pair and the engaged arc. Coefficients and
// feed enter only as a scale, so they may change between calls without any
// recomputation (the servo simulation varies the feed).
class EndMillGeometry {
 public:
  // discs = number of axial slices N_z of eq 5 (>= 1).
  EndMillGeometry(const CuttingConditions& c, int discs);

  // Sums over all discs and flutes of sin^2(beta) and sin(beta) cos(beta) for the
  // elements inside the engaged arc, at spindle angle theta (rad). No allocation.
  ArcIntegrals engagedSums(double thetaRad) const;
  // Instantaneous forces (eqs 7a/7b) for coefficients k and feed per tooth f (mm).
  Forces forces(double thetaRad, const Coefficients& k, double feedPerToothMm) const;

  double discWidthMm() const { return dz_; }
  int discs() const { return discs_; }
  int flutes() const { return flutes_; }

 private:
  int discs_;
  int flutes_;
  double dz_;
  // sin/cos of the offset 2 pi (k-1)/N_f + (i-1/2) D_z tan(alpha)/R of each element,
  // so beta = offset - theta needs only an angle-difference identity per element.
  std::vector<double> sinOff_, cosOff_;
  // beta is engaged iff cos(beta - centre) >= cos(half width) (no angle wrapping).
  double cosCentre_, sinCentre_, cosHalf_;
};

struct ForceSample {
  double tS = 0.0;
  double angleDeg = 0.0;  // spindle angle theta
  Forces f;
};

// Time series of eqs 5-7 over `revs` revolutions with `stepsPerRev` samples each
// (t = 0 is theta = 0). `out` is resized, so a reused vector does not reallocate.
void forceSeries(const CuttingConditions& c, const Coefficients& k, int discs, int stepsPerRev,
                 int revs, std::vector<ForceSample>& out);

}  // namespace cl::cutting
