// Parameters of the neuro-contouring controller, declared once (scenario reader,
// writer, docs/scenario.md and the GUI panels all read this), and its factory.
#include <cstdint>

#include "control/neuro/neuro_controller.h"
#include "control/neuro/neuro_entry.h"

namespace cl {

namespace {

// The names of the input sets (neuro_inputs.h), in enum order.
std::vector<ChoiceName<neuro::InputSet>> inputNames() {
  std::vector<ChoiceName<neuro::InputSet>> out;
  const auto& names = neuro::inputSetNames();
  for (std::size_t i = 0; i < names.size(); ++i) out.push_back({names[i].c_str(), static_cast<neuro::InputSet>(i)});
  return out;
}

}  // namespace

// The defaults are NeuroSettings' member initialisers (tests and the benchmark build
// a NeuroSettings directly); each description below reads its default from there.
const ModelDesc& neuroDesc() {
  static const ModelDesc d = [] {
    using neuro::SignMode;
    using S = neuro::NeuroSettings;
    const S d0;
    ModelDesc m;
    m.family = "contour_controller";
    m.type = "neuro";
    m.label = "Neuro-contouring (Lee, Joo & Jeon)";
    m.doc = "PID per axis plus an online-trained three-layer perceptron whose outputs are added to the PID "
            "outputs (seed 000 eqs 3-6), trained every sample on E = E_x + E_y + beta E_c by back-propagation "
            "with momentum (eqs 7-17). Repeated passes (iterations) carry the weights over.";
    m.params = {
        ParamDesc::integer(&S::hidden, "hidden", "Hidden neurons L2", d0.hidden, 1, 256,
                           "Neurons of the hidden layer, bipolar sigmoid of eq 5 (seed 000 Table 1: 5)."),
        ParamDesc::choice(&S::inputs, "inputs", "Input set", inputNames(), d0.inputs,
                          "L1 inputs. paper: eq 20, reference, output now and one sample ago per axis and the "
                          "net's last outputs (8 for 2 axes); errors: tracking errors now and one sample ago, the "
                          "contour error and the last outputs (independent of where the path lies); "
                          "paper_errors: both."),
        ParamDesc::real(&S::eta, "eta", "Learning rate eta", "N/mm", d0.eta, 0, 10,
                        "eqs 11 and 16-17, per sample. With the sign of eq 16 each step moves the output threshold "
                        "by eta times the error in mm, so eta / T acts as an extra integral gain (N/(mm s)) beside "
                        "the PID's; the paper's 0.05 at T = 1 ms exceeds the stability bound of the Table 1 loop "
                        "(docs/neuro.md), 0.001 learns. 0 freezes the net: a fresh net then adds exactly nothing "
                        "to the PID outputs.")
            .log()
            .tune(),
        ParamDesc::real(&S::momentum, "momentum", "Momentum alpha", "", d0.momentum, 0, 0.99,
                        "alpha of eqs 11 and 17, times the previous step (seed 000 section 3: 0.15).")
            .tune(),
        ParamDesc::real(&S::beta, "beta", "Contour weight beta", "", d0.beta, 0, 1e4,
                        "Weight of E_c in E = E_x + E_y + beta E_c (eq 7; the paper gives no value). 0: learn from "
                        "the tracking errors only (no estimator needed).")
            .log()
            .tune(),
        ParamDesc::integer(&S::seed, "seed", "Random seed", static_cast<double>(d0.seed), 0, 4294967295.0,
                           "Seed of the initial hidden-layer weights (SplitMix64, the same on every platform)."),
        ParamDesc::real(&S::initRange, "init_range", "Initial weight range", "", d0.initRange, 0, 10,
                        "Initial v_ji and hidden thresholds are uniform in [-r, r]; the output weights start at 0, "
                        "so a fresh net adds nothing until it has learned."),
        ParamDesc::real("position_scale_mm", "Position scale", "mm", d0.scales.positionMm, 0, 1e6,
                        "Positions enter as (p - path start) / scale: the paper's raw millimetres would "
                        "saturate the hidden neurons.")
            .exclusiveMin()
            .log()
            .bindNumber<S>([](S& s) -> double& { return s.scales.positionMm; }),
        ParamDesc::real("error_scale_mm", "Error scale", "mm", d0.scales.errorMm, 0, 1e3,
                        "Tracking and contour errors enter divided by this (input sets errors, paper_errors).")
            .exclusiveMin()
            .log()
            .bindNumber<S>([](S& s) -> double& { return s.scales.errorMm; }),
        ParamDesc::choice(&S::signMode, "sign_mode", "sign(dc/du)", {{"fixed", SignMode::Fixed}, {"estimated", SignMode::Estimated}}, d0.signMode,
                          "The plant Jacobian of eq 16 replaced by its sign: fixed +1, or estimated online from "
                          "successive changes, sign((c(t) - c(t-1)) (u(t-1) - u(t-2))) per axis."),
        ParamDesc::integer(&S::delay, "jacobian_delay", "Jacobian delay", d0.delay, 1, 200,
                           "Samples d: the error at t is back-propagated through the net's forward pass of t - d "
                           "(eqs 12-17 with dc(t)/du(t - d)). 1 is the paper's one-step rule; see docs/neuro.md."),
        ParamDesc::real(&S::weightLimit, "weight_limit", "Weight bound", "", d0.weightLimit, 0, 1e300,
                        "A weight or threshold beyond this bound (or NaN) stops the run as unstable.")
            .exclusiveMin()
            .log(),
        ParamDesc::real(&S::outputLimit, "output_limit", "Output bound", "input units", d0.outputLimit, 0, 1e300,
                        "A net output u^N beyond this bound (or NaN) stops the run as unstable.")
            .exclusiveMin()
            .log(),
        ParamDesc::text(&S::weightsFile, "weights_file", "Weights file", d0.weightsFile,
                        "Initial net from a weights file (saved after a run, docs/neuro.md); a relative name is "
                        "resolved against the scenario's folder. Empty: random from seed.")
            .fileName(),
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

NeuroSettings NeuroSettings::fromValues(const ParamValues& v) { return paramsFrom<NeuroSettings>(neuroDesc(), v); }

}  // namespace neuro

}  // namespace cl
