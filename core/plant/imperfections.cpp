#include "plant/imperfections.h"

#include <algorithm>
#include <cmath>


namespace cl {

const ModelDesc& imperfectionsDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "imperfections";
    m.type = "imperfections";
    m.label = "Axis imperfections";
    m.doc = "Backlash between drive and table, encoder resolution and measurement noise; "
            "all zero = ideal axis.";
    m.params = {
        ParamDesc::real(&ImperfectionParams::backlash, "backlash_mm", "Backlash", "mm", 0, 0, 10,
                        "Gap the drive must cross after a reversal before the table follows.")
            .tune(),
        ParamDesc::real(&ImperfectionParams::resolution, "resolution_mm", "Encoder resolution", "mm", 0, 0, 1,
                        "Measured positions are whole multiples of this; 0 = ideal encoder."),
        ParamDesc::real(&ImperfectionParams::noise, "noise_mm", "Measurement noise", "mm", 0, 0, 1,
                        "Standard deviation of Gaussian noise on every measured position."),
        ParamDesc::integer(&ImperfectionParams::seed, "noise_seed", "Noise seed", 1, 0, 4294967295.0,
                           "Seed of the noise sequence; the same seed gives the same run."),
        ParamDesc::choice(&ImperfectionParams::feedback, "feedback", "Feedback",
                          {{"table", Feedback::Table}, {"motor", Feedback::Motor}}, Feedback::Table,
                          "Where the position loop closes: table (linear scale; backlash shows as a lost-motion "
                          "spike at reversals) or motor (rotary encoder on the drive; the table trails the drive "
                          "by the backlash gap after each reversal)."),
    };
    return m;
  }();
  return d;
}

ImperfectionParams imperfectionParams(const ParamValues& values) {
  return paramsFrom<ImperfectionParams>(imperfectionsDesc(), values);
}

ImperfectPlant::ImperfectPlant(std::unique_ptr<AxisPlant> drive, const ParamValues& values, double T)
    : drive_(std::move(drive)), T_(T) {
  const ImperfectionParams p = imperfectionParams(values);
  backlash_ = p.backlash;
  resolution_ = p.resolution;
  noise_ = p.noise;
  seed_ = p.seed;
  motorFeedback_ = p.feedback == Feedback::Motor;
  measures_ = resolution_ > 0 || noise_ > 0 || (motorFeedback_ && backlash_ > 0);
  reset(drive_->position());
}

void ImperfectPlant::reset(double x0) {
  drive_->reset(x0);
  table_ = x0;
  engaged_ = false;
  rng_ = seed_;
  haveSpare_ = false;
  measure();
}

void ImperfectPlant::takeUp(double xd) {
  const double half = 0.5 * backlash_;
  if (xd - table_ > half) {
    table_ = xd - half;
    engaged_ = true;
  } else if (xd - table_ < -half) {
    table_ = xd + half;
    engaged_ = true;
  }
}

void ImperfectPlant::step(double u, double d) {
  if (backlash_ == 0) {
    drive_->step(u, d);
    if (measures_) measure();
    return;
  }
  const double p0 = drive_->position(), v0 = drive_->velocity();
  drive_->step(u, d);
  const double p1 = drive_->position(), v1 = drive_->velocity();
  engaged_ = false;
  if (v0 * v1 < 0) {
    // The drive turned inside the period: its extreme position is where the cubic
    // Hermite interpolant p(s), s in (0, 1), has p'(s) = a s^2 + b s + c = 0.
    const double a = 6 * (p0 - p1) + 3 * T_ * (v0 + v1);
    const double b = 6 * (p1 - p0) - T_ * (4 * v0 + 2 * v1);
    const double c = T_ * v0;
    double s;
    if (std::abs(a) < 1e-300) {
      s = -c / b;
    } else {
      // p'(0) and p'(1) differ in sign, so exactly one root lies in (0, 1).
      const double q = -0.5 * (b + std::copysign(std::sqrt(std::max(0.0, b * b - 4 * a * c)), b));
      const double r1 = q / a, r2 = q != 0 ? c / q : r1;
      s = (r1 > 0 && r1 < 1) ? r1 : r2;
    }
    s = std::clamp(s, 0.0, 1.0);
    const double s2 = s * s, s3 = s2 * s;
    const double pe = (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * T_ * v0 +
                      (3 * s2 - 2 * s3) * p1 + (s3 - s2) * T_ * v1;
    takeUp(pe);
    engaged_ = false;  // whatever happened before the turn, only the end counts
  }
  takeUp(p1);
  if (measures_) measure();
}

double ImperfectPlant::velocity() const {
  if (backlash_ == 0) return drive_->velocity();
  return engaged_ ? drive_->velocity() : 0.0;
}

void ImperfectPlant::measure() {
  double y = motorFeedback_ ? drive_->position() : position();
  if (noise_ > 0) y += noise_ * gaussian();
  if (resolution_ > 0) y = resolution_ * std::round(y / resolution_);
  measured_ = y;
}

double ImperfectPlant::gaussian() {
  // SplitMix64 and Marsaglia's polar method: both fully specified here, so a seed
  // gives the same sequence on every platform and standard library.
  if (haveSpare_) {
    haveSpare_ = false;
    return spare_;
  }
  auto uniform = [this] {
    std::uint64_t z = (rng_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53 * 2.0 - 1.0;  // [-1, 1)
  };
  double x, y, r;
  do {
    x = uniform();
    y = uniform();
    r = x * x + y * y;
  } while (r >= 1.0 || r == 0.0);
  const double f = std::sqrt(-2.0 * std::log(r) / r);
  spare_ = y * f;
  haveSpare_ = true;
  return x * f;
}

std::unique_ptr<ImperfectPlant> makeImperfectPlant(std::unique_ptr<AxisPlant> drive,
                                                   const ParamValues& values, const PlantContext& ctx) {
  checkParams(values, imperfectionsDesc(), "imperfections");
  return std::make_unique<ImperfectPlant>(std::move(drive), values, ctx.T);
}

}  // namespace cl
