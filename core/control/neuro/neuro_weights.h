// A trained neuro-contouring net on disk, so that it can be reused on another path
// or under a disturbance (seed 000 Fig. 8: the net trained on the circle, then run
// with a cutting force it never saw).
//
// File format (JSON, every key required, no others):
//   {"format": "contourlab-neuro-weights", "version": 1,
//    "inputs": "paper", "input_count": 8, "hidden": 5, "outputs": 2,
//    "position_scale_mm": 10, "error_scale_mm": 0.1, "passes": 50,
//    "hidden_weights": [[v_11, ..., v_1L1], ...],     L2 rows of L1 (eq 5)
//    "hidden_thresholds": [xi_1, ..., xi_L2],
//    "output_weights": [[w_11, ..., w_1L2], ...],     K rows of L2 (eq 6)
//    "output_thresholds": [xi_1, ..., xi_K]}
// Numbers are written in their shortest form that reads back exactly, so a save
// and a load give the same net bit for bit.
//
// Getting the net out of a run: simulate() owns its controllers and returns no
// controller state, so a caller that wants the trained weights opens a
// WeightsCapture on its thread before simulate(); every neuro controller running on
// that thread stores its net there after each pass.
#pragma once

#include <string>

#include "control/neuro/mlp.h"
#include "control/neuro/neuro_inputs.h"
#include "util/json_doc.h"

namespace cl::neuro {

struct NeuroWeights {
  InputSet inputs = InputSet::Paper;
  NetScales scales;
  int passes = 0;  // passes the net was trained for (information)
  Mlp net;
};

Json weightsToJson(const NeuroWeights& w);
// Reads a weights object; every problem is an InputError at its place in the file.
NeuroWeights weightsFromJson(const JsonNode& root);
// Writes / reads a weights file. Errors name the file (and the place in it).
void saveWeights(const NeuroWeights& w, const std::string& fileName);
NeuroWeights loadWeights(const std::string& fileName);

// While alive, receives the net of every neuro controller that finishes a pass on
// this thread (the last one wins). Scopes nest: the innermost one receives.
class WeightsCapture {
 public:
  WeightsCapture();
  ~WeightsCapture();
  WeightsCapture(const WeightsCapture&) = delete;
  WeightsCapture& operator=(const WeightsCapture&) = delete;

  bool has() const { return has_; }
  const NeuroWeights& weights() const { return weights_; }  // valid when has()

  // Whether a capture is open on this thread; offer() stores into the innermost one.
  static bool active();
  static void offer(const NeuroWeights& w);

 private:
  WeightsCapture* outer_;
  bool has_ = false;
  NeuroWeights weights_;
};

}  // namespace cl::neuro
