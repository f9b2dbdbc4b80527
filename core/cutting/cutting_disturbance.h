// The end-milling force of seed 003 as a disturbance of the servo simulation: the
// time-varying cutting force that seed 000 Fig. 8 and seed 001 section II.2 feed
// into the axis loops, here from the mechanistic model (eqs 5-7) at the current
// feed instead of a constant.
//
// Scenario JSON, `disturbance.cutting` (every key is in cuttingDisturbanceDesc()):
//   {"diameter_mm": 16, "flutes": 2, "helix_deg": 30, "radial_depth_mm": 2,
//    "axial_depth_mm": 20, "spindle_rpm": 600, "milling": "down",
//    "kt_n_per_mm2": 4047, "kr": 0.5076}          // fixed coefficients, or
//   {..., "model": "lms_b.json"}                   // a file from `cutting fit --out`
// A relative model file is resolved against the scenario's folder.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "cutting/coefficient_model.h"
#include "cutting/end_mill.h"
#include "util/json_doc.h"
#include "util/param.h"

namespace cl {

// Family "cutting", type "end_mill".
const ModelDesc& cuttingDisturbanceDesc();

class CuttingDisturbance {
 public:
  // From the scenario's disturbance.cutting object; errors name the key and its
  // place (FILE:LINE:COL), model-file errors their place in the model file.
  CuttingDisturbance(const JsonNode& node, const std::string& baseDir);
  // From values the GUI edited (checked against the description; errors without place).
  CuttingDisturbance(const ParamValues& values, const std::string& baseDir);

  // Force of the cut on the X/Y axes in machine coordinates (N) at time t (s):
  // the model's Fx along the unit feed direction `feedDir` plus its Fy along the
  // left normal of it (docs/cutting.md: with a clockwise spindle this is the force
  // on the tool for down milling with the work on the right of the path and for up
  // milling with the work on the left; in tool-relative machine coordinates it is
  // the load the X/Y drives feel whether the tool or the table moves).
  // `feedRateMmS` sets the feed per tooth f = 60 v / (n N_f); v <= 0 or a zero
  // direction gives no chip and no force. No allocation.
  Eigen::Vector2d force(double tS, const Eigen::Vector2d& feedDir, double feedRateMmS);

  // The mean of force() over a revolution (closed form, seed 003 eq 7 averaged):
  // the steady part of the disturbance, e.g. for the steady error of seed 001 eq 6.
  Eigen::Vector2d meanForce(const Eigen::Vector2d& feedDir, double feedRateMmS) const;

  // Coefficients used at feed per tooth f (fixed, or the model's prediction).
  cutting::Coefficients coefficientsAt(double feedPerToothMm) const;
  const cutting::CuttingConditions& conditions() const { return cond_; }
  int discs() const { return geom_.discs(); }

 private:
  struct Source;
  CuttingDisturbance(const Source& src, const std::string& baseDir);

  cutting::CuttingConditions cond_;
  cutting::EndMillGeometry geom_;
  cutting::Coefficients fixed_;
  std::shared_ptr<const cutting::CoefficientModel> model_;  // null: fixed_ is used
  double omega_ = 0.0;    // spindle speed, rad/s
  double cachedF_ = -1.0;  // feed per tooth of cachedK_ (model evaluation is cached)
  cutting::Coefficients cachedK_;
};

}  // namespace cl
