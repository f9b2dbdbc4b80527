#include "cutting/end_mill.h"

#include <cmath>
#include <numbers>

#include "cutting/num_text.h"
#include "util/error.h"

namespace cl::cutting {

namespace {

constexpr double kPi = std::numbers::pi;

void requirePositive(double v, const char* what, const char* unit) {
  if (!std::isfinite(v) || !(v > 0.0))
    throw InputError({}, std::string(what) + " must be > 0 " + unit + " (got " + numText(v) + ")");
}

// Centre and half width of the engaged arc in the paper's beta (see end_mill.h).
void engagedArc(const CuttingConditions& c, double& centre, double& half) {
  double psi = c.engagementRad();
  half = 0.5 * psi;
  centre = c.mode == MillingMode::Down ? 0.5 * psi : kPi - 0.5 * psi;
}

}  // namespace

double CuttingConditions::cuttingSpeedMMin() const { return kPi * diameterMm * spindleRpm / 1000.0; }

double CuttingConditions::engagementRad() const {
  // Radial immersion: the tooth is in the material for RD = R (1 - cos psi).
  double c = 1.0 - 2.0 * radialDepthMm / diameterMm;
  if (c < -1.0) c = -1.0;
  if (c > 1.0) c = 1.0;
  return std::acos(c);
}

void validate(const CuttingConditions& c) {
  requirePositive(c.diameterMm, "diameter", "mm");
  if (c.flutes < 1) throw InputError({}, "flutes must be a whole number >= 1 (got " + std::to_string(c.flutes) + ")");
  if (!std::isfinite(c.helixDeg) || c.helixDeg < 0.0 || c.helixDeg >= 80.0)
    throw InputError({}, "helix angle must be in [0, 80) degrees (got " + numText(c.helixDeg) + ")");
  requirePositive(c.radialDepthMm, "radial depth", "mm");
  if (c.radialDepthMm > c.diameterMm)
    throw InputError({}, "radial depth " + numText(c.radialDepthMm) + " mm is larger than the diameter " +
                             numText(c.diameterMm) + " mm");
  requirePositive(c.axialDepthMm, "axial depth", "mm");
  requirePositive(c.spindleRpm, "spindle speed", "rpm");
  requirePositive(c.feedMmMin, "feed", "mm/min");
}

double Forces::resultant() const { return std::hypot(fx, fy); }

ArcIntegrals arcIntegrals(const CuttingConditions& c) {
  double psi = c.engagementRad();
  double s = std::sin(psi);
  ArcIntegrals a;
  // Down milling, beta in [0, psi]; up milling, beta in [pi - psi, pi]: the sin^2
  // integral is the same, the sin*cos integral changes sign.
  a.sin2 = 0.5 * psi - 0.25 * std::sin(2.0 * psi);
  a.sinCos = (c.mode == MillingMode::Down ? 0.5 : -0.5) * s * s;
  return a;
}

Forces averageForces(const CuttingConditions& c, const Coefficients& k) {
  ArcIntegrals a = arcIntegrals(c);
  // Time average of eq 7: sum over discs of D_z gives AD; each flute spends the
  // fraction d(beta)/(2 pi) of a revolution at each angle.
  double scale = c.flutes * k.ktNmm2 * c.feedPerToothMm() * c.axialDepthMm / (2.0 * kPi);
  return Forces{scale * (-k.kr * a.sin2 + a.sinCos), scale * (k.kr * a.sinCos + a.sin2)};
}

// ---------------------------------------------------------------- geometry

EndMillGeometry::EndMillGeometry(const CuttingConditions& c, int discs)
    : discs_(discs < 1 ? 1 : discs), flutes_(c.flutes < 1 ? 1 : c.flutes) {
  dz_ = c.axialDepthMm / discs_;
  double radius = 0.5 * c.diameterMm;
  double lagPerMm = std::tan(c.helixDeg * kPi / 180.0) / radius;  // eq 5, helix lag per unit height
  std::size_t n = static_cast<std::size_t>(discs_) * static_cast<std::size_t>(flutes_);
  sinOff_.resize(n);
  cosOff_.resize(n);
  std::size_t e = 0;
  for (int i = 1; i <= discs_; ++i) {
    for (int k = 1; k <= flutes_; ++k, ++e) {
      // seed 003 eq 5 without the -theta(t) term
      double off = 2.0 * kPi / flutes_ * (k - 1) + (i - 0.5) * dz_ * lagPerMm;
      sinOff_[e] = std::sin(off);
      cosOff_[e] = std::cos(off);
    }
  }
  double centre = 0.0, half = 0.0;
  engagedArc(c, centre, half);
  cosCentre_ = std::cos(centre);
  sinCentre_ = std::sin(centre);
  cosHalf_ = std::cos(half);
}

ArcIntegrals EndMillGeometry::engagedSums(double thetaRad) const {
  const double ct = std::cos(thetaRad), st = std::sin(thetaRad);
  const double cc = cosCentre_, sc = sinCentre_, ch = cosHalf_;
  const std::size_t n = sinOff_.size();
  const double* so = sinOff_.data();
  const double* co = cosOff_.data();
  // One element: beta = off - theta by the angle-difference identities, and a
  // branch-free engagement mask.
  auto element = [&](std::size_t e, double& s2, double& scs) {
    double sb = so[e] * ct - co[e] * st;
    double cb = co[e] * ct + so[e] * st;
    double m = (cb * cc + sb * sc >= ch) ? 1.0 : 0.0;
    s2 += m * sb * sb;
    scs += m * sb * cb;
  };
  // Four independent partial sums: the additions do not wait on each other.
  double a2[4] = {0, 0, 0, 0}, ac[4] = {0, 0, 0, 0};
  std::size_t e = 0;
  for (; e + 4 <= n; e += 4)
    for (std::size_t j = 0; j < 4; ++j) element(e + j, a2[j], ac[j]);
  for (; e < n; ++e) element(e, a2[0], ac[0]);
  return ArcIntegrals{(a2[0] + a2[1]) + (a2[2] + a2[3]), (ac[0] + ac[1]) + (ac[2] + ac[3])};
}

Forces EndMillGeometry::forces(double thetaRad, const Coefficients& k, double feedPerToothMm) const {
  ArcIntegrals s = engagedSums(thetaRad);
  double scale = k.ktNmm2 * dz_ * feedPerToothMm;  // eq 7: K_T D_z f
  return Forces{scale * (-k.kr * s.sin2 + s.sinCos), scale * (k.kr * s.sinCos + s.sin2)};
}

void forceSeries(const CuttingConditions& c, const Coefficients& k, int discs, int stepsPerRev, int revs,
                 std::vector<ForceSample>& out) {
  EndMillGeometry g(c, discs);
  if (stepsPerRev < 1) stepsPerRev = 1;
  if (revs < 1) revs = 1;
  std::size_t n = static_cast<std::size_t>(stepsPerRev) * static_cast<std::size_t>(revs);
  out.resize(n);
  double f = c.feedPerToothMm();
  double dtheta = 2.0 * kPi / stepsPerRev;
  double omega = 2.0 * kPi * c.spindleRpm / 60.0;  // rad/s
  for (std::size_t s = 0; s < n; ++s) {
    // theta from the step index (not accumulated) so long series do not drift.
    double theta = dtheta * static_cast<double>(s);
    ForceSample& o = out[s];
    o.tS = theta / omega;
    o.angleDeg = theta * 180.0 / kPi;
    o.f = g.forces(theta, k, f);
  }
}

}  // namespace cl::cutting
