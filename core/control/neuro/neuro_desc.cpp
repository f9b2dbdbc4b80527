// Parameters of the neuro-contouring controller, declared once (scenario reader,
// writer, docs/scenario.md and the GUI panels all read this), and its factory.
#include <cstdint>
#include <stdexcept>

#include "control/neuro/neuro_controller.h"
#include "control/neuro/neuro_entry.h"

namespace cl {

const ModelDesc& neuroDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "contour_controller";
    m.type = "neuro";
    m.label = "Neuro-contouring (Lee, Joo & Jeon)";
    m.doc = "PID per axis plus an online-trained three-layer perceptron whose outputs are added to the PID "
            "outputs (seed 000 eqs 3-6), trained every sample on E = E_x + E_y + beta E_c by back-propagation "
            "with momentum (eqs 7-17). Repeated passes (iterations) carry the weights over.";
    m.params = {
        ParamDesc::integer("hidden", "Hidden neurons L2", 5, 1, 256,
                           "Neurons of the hidden layer, bipolar sigmoid of eq 5 (seed 000 Table 1: 5)."),
        ParamDesc::choice("inputs", "Input set", {"paper", "errors", "paper_errors"}, "paper",
                          "L1 inputs. paper: eq 20, reference, output now and one sample ago per axis and the "
                          "net's last outputs (8 for 2 axes); errors: tracking errors now and one sample ago, the "
                          "contour error and the last outputs (independent of where the path lies); "
                          "paper_errors: both."),
        ParamDesc::real("eta", "Learning rate eta", "N/mm", 0.001, 0, 10,
                        "eqs 11 and 16-17, per sample. With the sign of eq 16 each step moves the output threshold "
                        "by eta times the error in mm, so eta / T acts as an extra integral gain (N/(mm s)) beside "
                        "the PID's; the paper's 0.05 at T = 1 ms exceeds the stability bound of the Table 1 loop "
                        "(docs/neuro.md), 0.001 learns. 0 freezes the net: a fresh net then adds exactly nothing "
                        "to the PID outputs.")
            .log()
            .tune(),
        ParamDesc::real("momentum", "Momentum alpha", "", 0.15, 0, 0.99,
                        "alpha of eqs 11 and 17, times the previous step (seed 000 section 3: 0.15).")
            .tune(),
        ParamDesc::real("beta", "Contour weight beta", "", 1.0, 0, 1e4,
                        "Weight of E_c in E = E_x + E_y + beta E_c (eq 7; the paper gives no value). 0: learn from "
                        "the tracking errors only (no estimator needed).")
            .log()
            .tune(),
        ParamDesc::integer("seed", "Random seed", 1, 0, 4294967295.0,
                           "Seed of the initial hidden-layer weights (SplitMix64, the same on every platform)."),
        ParamDesc::real("init_range", "Initial weight range", "", 0.5, 0, 10,
                        "Initial v_ji and hidden thresholds are uniform in [-r, r]; the output weights start at 0, "
                        "so a fresh net adds nothing until it has learned."),
        ParamDesc::real("position_scale_mm", "Position scale", "mm", 10.0, 0, 1e6,
                        "Positions enter as (p - path start) / scale: the paper's raw millimetres would "
                        "saturate the hidden neurons.")
            .exclusiveMin()
            .log(),
        ParamDesc::real("error_scale_mm", "Error scale", "mm", 0.1, 0, 1e3,
                        "Tracking and contour errors enter divided by this (input sets errors, paper_errors).")
            .exclusiveMin()
            .log(),
        ParamDesc::choice("sign_mode", "sign(dc/du)", {"fixed", "estimated"}, "fixed",
                          "The plant Jacobian of eq 16 replaced by its sign: fixed +1, or estimated online from "
                          "successive changes, sign((c(t) - c(t-1)) (u(t-1) - u(t-2))) per axis."),
        ParamDesc::integer("jacobian_delay", "Jacobian delay", 1, 1, 200,
                           "Samples d: the error at t is back-propagated through the net's forward pass of t - d "
                           "(eqs 12-17 with dc(t)/du(t - d)). 1 is the paper's one-step rule; see docs/neuro.md."),
        ParamDesc::real("weight_limit", "Weight bound", "", 1e6, 0, 1e300,
                        "A weight or threshold beyond this bound (or NaN) stops the run as unstable.")
            .exclusiveMin()
            .log(),
        ParamDesc::real("output_limit", "Output bound", "input units", 1e6, 0, 1e300,
                        "A net output u^N beyond this bound (or NaN) stops the run as unstable.")
            .exclusiveMin()
            .log(),
        ParamDesc::text("weights_file", "Weights file", "",
                        "Initial net from a weights file (saved after a run, docs/neuro.md); a relative name is "
                        "resolved against the scenario's folder. Empty: random from seed."),
    };
    return m;
  }();
  return d;
}

namespace {

std::unique_ptr<ContourController> makeNeuro(const ParamValues& v) {
  return std::make_unique<neuro::NeuroController>(neuro::NeuroSettings::fromValues(v));
}

}  // namespace

const ContourControllerEntry& neuroControllerEntry() {
  static const ContourControllerEntry e{&neuroDesc(), &makeNeuro};
  return e;
}

namespace neuro {

NeuroSettings NeuroSettings::fromValues(const ParamValues& v) {
  auto text = [&](const char* key, const char* def) { return v.has(key) ? v.text(key) : std::string(def); };
  NeuroSettings s;
  s.hidden = static_cast<int>(v.get("hidden", 5));
  try {
    s.inputs = inputSetFromName(text("inputs", "paper"));
  } catch (const std::invalid_argument& e) {
    throw InputError({}, std::string("contour.controller.inputs: ") + e.what());
  }
  s.eta = v.get("eta", 0.001);
  s.momentum = v.get("momentum", 0.15);
  s.beta = v.get("beta", 1.0);
  s.seed = static_cast<std::uint64_t>(v.get("seed", 1));
  s.initRange = v.get("init_range", 0.5);
  s.scales.positionMm = v.get("position_scale_mm", 10.0);
  s.scales.errorMm = v.get("error_scale_mm", 0.1);
  s.signMode = text("sign_mode", "fixed") == "estimated" ? SignMode::Estimated : SignMode::Fixed;
  s.delay = static_cast<int>(v.get("jacobian_delay", 1));
  s.weightLimit = v.get("weight_limit", 1e6);
  s.outputLimit = v.get("output_limit", 1e6);
  s.weightsFile = text("weights_file", "");
  return s;
}

}  // namespace neuro

}  // namespace cl
