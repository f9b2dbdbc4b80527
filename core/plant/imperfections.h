// Imperfections users expect on a real axis (SPEC section 3): backlash between the
// drive and the table, and the position measurement (encoder quantisation and
// Gaussian noise). ImperfectPlant wraps any AxisPlant and is used like one, plus
// measuredPosition() for the feedback.
//
// Backlash is a deadband (play operator) of width b between the drive position x_d
// and the table position x_t: the table stays put until the drive has taken up the
// gap, then follows it at a distance b/2. After reset both are at x0, i.e. the drive
// sits in the middle of the gap, so the very first move takes up b/2 and every
// reversal afterwards takes up the whole b. A reversal inside a sampling period
// (drive velocity changes sign) is resolved on the cubic through both ends'
// positions and velocities, so the taken-up gap does not depend on T.
//
// Feedback "table" (default) measures x_t; "motor" measures the drive x_d, so the
// loop positions the drive and the table trails it by b/2 against the motion.
//
// Measurement: y = q(x + n) with x = x_t or x_d with n ~ N(0, noise_mm^2) drawn once per sample from
// a seeded generator (reset() restarts the sequence, so every run with the same seed
// sees the same noise) and q rounding to the nearest multiple of resolution_mm (the
// noise acts before the encoder, so every reading is a whole count).
//
// With every value zero the wrapper is a pass-through: the same numbers, bit for bit,
// as the bare plant, for one extra virtual call.
#pragma once

#include <cstdint>
#include <memory>

#include "plant/axis_plant.h"

namespace cl {

// family "imperfections": backlash_mm, resolution_mm, noise_mm, noise_seed, feedback.
const ModelDesc& imperfectionsDesc();

// Bound to imperfectionsDesc(), which holds the defaults.
// Where the position loop closes (issue 14): the table (linear scale) or the motor.
enum class Feedback { Table, Motor };

struct ImperfectionParams {
  double backlash = 0, resolution = 0, noise = 0;  // mm
  std::uint64_t seed = 0;
  Feedback feedback = Feedback::Table;
  // No backlash, an ideal encoder and no noise: the bare plant is enough.
  bool ideal() const { return backlash == 0 && resolution == 0 && noise == 0; }
};
ImperfectionParams imperfectionParams(const ParamValues& values);

class ImperfectPlant final : public AxisPlant {
 public:
  // `values` as read by readParams(node, imperfectionsDesc()); missing keys are ideal.
  ImperfectPlant(std::unique_ptr<AxisPlant> drive, const ParamValues& values, double T);

  std::string_view type() const override { return drive_->type(); }
  void reset(double x0) override;
  void step(double u, double d) override;
  double position() const override { return backlash_ > 0 ? table_ : drive_->position(); }
  double velocity() const override;
  double inputLimit() const override { return drive_->inputLimit(); }
  double steadyInputForVelocity(double v) const override { return drive_->steadyInputForVelocity(v); }
  double inputForAcceleration(double a) const override { return drive_->inputForAcceleration(a); }

  // What the encoder reports for the current sample (constant until the next step).
  double measuredPosition() const { return measures_ ? measured_ : position(); }
  const AxisPlant& drive() const { return *drive_; }
  // No backlash and an ideal encoder.
  bool ideal() const { return backlash_ == 0 && !measures_; }

 private:
  void takeUp(double xd);
  void measure();
  double gaussian();

  std::unique_ptr<AxisPlant> drive_;
  double T_;
  double backlash_ = 0.0, resolution_ = 0.0, noise_ = 0.0;
  std::uint64_t seed_ = 0;
  bool measures_ = false;
  bool motorFeedback_ = false;  // the encoder reads the drive, not the table

  double table_ = 0.0;
  bool engaged_ = false;  // the drive pushed the table during the last period
  double measured_ = 0.0;
  std::uint64_t rng_ = 0;
  bool haveSpare_ = false;
  double spare_ = 0.0;
};

// Checks `values` against imperfectionsDesc() (InputError naming the key) and wraps.
std::unique_ptr<ImperfectPlant> makeImperfectPlant(std::unique_ptr<AxisPlant> drive,
                                                   const ParamValues& values, const PlantContext& ctx);

}  // namespace cl
