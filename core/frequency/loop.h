// Each axis's position loop analysed exactly in discrete time, as the simulator
// closes it (core/sim/control_step.cpp, core/sim/axis_runtime.cpp):
//   y_k = measured position at kT,  e_k = r_k - y_k,
//   u_k = C(z) e_k (+ feed-forward on the reference), held by the ZOH over [kT, (k+1)T),
// so there is no extra computation delay. The plant's linear part is discretised
// exactly (zero-order hold, the same matrix exponential the plants use, plant/zoh.h):
//   G(z) = c (zI - Phi)^-1 Gamma.
// The controller's z-transfer function follows pid.h's difference equations:
//   C(z) = kp + ki T z / (z - 1) + kd / (T_f + T) * (z - 1) / (z - a),  a = T_f / (T_f + T)
// (backward-rectangle integral, backward-Euler filtered derivative). Feed-forward acts
// on the reference only, so it does not change L, T or S; it enters the following-error
// response E/R = S (1 - F G) with F the feed-forward filter of the reference.
//
// What the linear model leaves out is named in LoopModel::notes (friction except its
// viscous part, saturation, backlash, encoder quantisation and noise, the contour
// controller's coupling of the axes).
#pragma once

#include <Eigen/Core>

#include <complex>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "sim/scenario.h"
#include "util/json_doc.h"

namespace cl::freq {

using cplx = std::complex<double>;

// The linear discrete model of one axis loop.
struct LoopModel {
  std::string axis;       // "x", "y", "z"
  std::string plantType;  // "type1", "mass_friction", "second_order"
  double T = 1e-3;        // sampling period, s
  // Plant: x_{k+1} = phi x_k + gamma u_k, y_k = c x_k (exact ZOH of the linear part).
  Eigen::MatrixXd phi, gamma;
  Eigen::RowVectorXd c;
  Eigen::MatrixXd A, B;  // the continuous model it came from (x' = A x + B u, y = c x)
  // Controller (pid.h): the gains that shape the loop.
  double kp = 0, ki = 0, kd = 0, filter = 0;
  // Feed-forward of the reference: u_ff = ffVel r' + ffAcc r'' (input units).
  double ffVel = 0, ffAcc = 0;
  double velocityFf = 0;     // the scenario's velocity_ff weight
  bool integral = false;     // ki > 0: type-2 loop (no steady following error on a ramp)
  // Plant velocity per unit input in steady state (mm/s per u); 0 if none.
  double plantVelocityGain = 0;
  std::string notes;  // what the linear model ignores
  // What the linear model leaves out, in input units, for choosing a relay amplitude:
  // the larger of Coulomb and static friction (0 if none), the input saturation
  // (infinite if none).
  double breakaway = 0;
  double saturation = std::numeric_limits<double>::infinity();
  // G(z) = num(z) / den(z), coefficients from the highest power down (Faddeev-LeVerrier
  // on phi; filled by prepare(), which loopModel() calls; call it again after changing
  // phi, gamma or c). Empty: plant() solves (zI - phi) x = gamma instead.
  Eigen::VectorXd num, den;
  void prepare();

  // Responses at angular frequency w (rad/s), z = e^{j w T}, 0 < w <= pi/T.
  cplx plant(double w) const;       // G
  cplx controller(double w) const;  // C
  cplx open(double w) const { return controller(w) * plant(w); }  // L = C G
  cplx closed(double w) const;      // T = L / (1 + L)
  cplx sensitivity(double w) const; // S = 1 / (1 + L)
  // Following error per unit reference, E/R = S (1 - F G), F the feed-forward.
  cplx followingError(double w) const;
  // Eigenvalues of the closed-loop state matrix (plant + controller states).
  Eigen::VectorXcd closedLoopPoles() const;
  double nyquistRad() const;  // pi / T
};

// Builds the loop model of axis `index` of `s`. Throws InputError (located at the
// axis's plant block when `axes` -- the scenario file's "axes" node -- is given,
// else naming the keys) when the axis has no linear model.
LoopModel loopModel(const Scenario& s, int index, const JsonNode* axes = nullptr);

struct AxisMargins {
  double phase_margin_deg = 0;  // at the gain crossover (the smallest if several)
  double gain_margin_db = 0;    // stable: at the phase crossover with |L| < 1 (smallest), +inf if
                                // none; unstable: negative, at the crossing with |L| > 1 nearest 0 dB
  double crossover_hz = 0;      // gain crossover |L| = 1; 0 if none
  double bandwidth_hz = 0;      // first |T| = -3 dB; Nyquist frequency if |T| stays above
  double kv_per_s = 0;          // velocity gain lim (z-1)/T L(z) (1/s); +inf for a type-2 loop
  bool stable = false;          // every closed-loop pole strictly inside the unit circle
  std::string notes;
};

// More figures of one axis (frequency.json carries them as extra keys).
struct AxisAnalysis {
  AxisMargins m;
  double phase_crossover_hz = 0;   // where the gain margin is read; 0 if none
  double peak_sensitivity_db = 0;  // max |S| over (0, Nyquist]
  double peak_closed_db = 0;       // max |T|
  double following_error_mm = 0;   // steady error f (1 - velocity_ff) / K_v at the scenario's feed
  double max_pole_radius = 0;      // largest |closed-loop pole|
};

// Margins by root finding on the exact discrete response (a log grid only brackets
// the roots; each is then refined to rounding).
AxisMargins margins(const LoopModel& m);
AxisAnalysis analyseAxis(const LoopModel& m, double feed_mm_s);

// Throws InputError located at the axis block when the axis has no linear model.
std::vector<std::pair<std::string, AxisMargins>> axisMargins(const Scenario& s,
                                                             const JsonNode* axes = nullptr);

// The whole scenario: every axis, and what the axes' mismatch predicts.
struct FrequencyReport {
  std::vector<LoopModel> loops;
  std::vector<AxisAnalysis> axes;
  double feed_mm_s = 0;
  // K_v mismatch of x and y: (K_vx - K_vy) / mean, and seed 001 eq 1's steady
  // contour error on a 45-degree line at the feed (mm); 0 when both are type 2.
  double kv_mismatch = 0;
  double line45_contour_error_mm = 0;
  // On a circle of radius R at the feed (R from the path when it is a circle or arc,
  // else 0 and no figures): the tool runs on an ellipse with radii r_max, r_min,
  // from the exact T of both axes at w = feed / R (seed 001 eq 8 for equal axes).
  double circle_radius_mm = 0;
  double circle_r_max_mm = 0, circle_r_min_mm = 0;
  double circle_radius_reduction_mm = 0;  // R - mean radius
};
FrequencyReport analyseScenario(const Scenario& s, const JsonNode* axes = nullptr);

// A log grid from f_min to the Nyquist frequency, `points` values.
std::vector<double> logGridHz(double fMinHz, double nyquistHz, int points);

// frequency.json (SPEC section 10 plus extra keys) and bode.csv (f_hz, then per axis
// <a>_L_db, <a>_L_deg, <a>_T_db, <a>_T_deg, <a>_S_db; after them per axis <a>_E_db,
// the following-error response). Phases are unwrapped along the grid.
Json frequencyJson(const FrequencyReport& r);
std::string bodeCsv(const FrequencyReport& r, const std::vector<double>& fHz);

}  // namespace cl::freq
