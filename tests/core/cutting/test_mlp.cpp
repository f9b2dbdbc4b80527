// The neural-network model: eq 11, back-propagation against finite differences,
// learning, determinism, model files.
#include <gtest/gtest.h>

#include <cmath>

#include "cutting/holdout.h"
#include "cutting/mlp.h"
#include "helpers.h"

using namespace cl;
using namespace cl::cutting;
using namespace cl::cutting::testing;

namespace {

const std::vector<FitSample>& published() {
  static const std::vector<FitSample> s = prepareTests(lee1998Tests().tests).samples;
  return s;
}

// J of eq 14 summed over the samples, in the net's scaled outputs, from predict()
// and the scaling written in the model file: O - T = (K_model - K) / half.
double costOf(const CoefficientModel& m, const std::vector<FitSample>& s) {
  Json j = m.toJson();
  double hk = j["output_half"][0], hr = j["output_half"][1];
  double J = 0;
  for (const auto& x : s) {
    Coefficients k = m.predict(x.in);
    double ek = (k.ktNmm2 - x.k.ktNmm2) / hk, er = (k.kr - x.k.kr) / hr;
    J += 0.5 * (ek * ek + er * er);
  }
  return J;
}

std::unique_ptr<CoefficientModel> fromJson(const Json& j) { return modelFromJson(JsonDoc::fromJson(j, "")->root()); }

}  // namespace

TEST(Mlp, OneStepOfBackPropagationIsTheCostGradient) {
  // With momentum off, one epoch changes every weight by -eta/P dJ/dw (eqs 15-20)
  // and every slope by a (exp(-eta/P dJ/d ln a) - 1). Compare with central
  // differences of J computed through predict().
  MlpOptions o;
  o.hidden = 4;
  o.eta = 1e-3;
  o.alpha1 = 0;
  o.alpha2 = 0;
  o.maxEpochs = 1;
  o.slopeInit = 0.7;
  const auto& s = published();
  MlpModel before(o, s);
  MlpModel after = before;
  after.train(s, o);
  Json j0 = before.toJson(), j1 = after.toJson();
  const double scale = o.eta / static_cast<double>(s.size());
  auto check = [&](const std::string& layer, const std::string& key, std::size_t r, std::ptrdiff_t c) {
    Json jp = j0, jm = j0;
    Json& vp = c < 0 ? jp[layer][key][r] : jp[layer][key][r][static_cast<std::size_t>(c)];
    Json& vm = c < 0 ? jm[layer][key][r] : jm[layer][key][r][static_cast<std::size_t>(c)];
    double v = vp.get<double>(), h = 1e-6 * std::max(1.0, std::fabs(v));
    vp = v + h;
    vm = v - h;
    double g = (costOf(*fromJson(jp), s) - costOf(*fromJson(jm), s)) / (2 * h);
    const Json& v1 = c < 0 ? j1[layer][key][r] : j1[layer][key][r][static_cast<std::size_t>(c)];
    double expected = key == "slope" ? v * std::expm1(-scale * v * g) : -scale * g;
    double actual = v1.get<double>() - v;
    EXPECT_NEAR(actual, expected, 1e-5 * std::fabs(expected) + 1e-15)
        << layer << "." << key << "[" << r << "][" << c << "]";
  };
  for (std::size_t r = 0; r < 4; ++r) {
    for (std::ptrdiff_t c = 0; c < 5; ++c) check("hidden_layer", "weights", r, c);
    check("hidden_layer", "theta", r, -1);
    check("hidden_layer", "slope", r, -1);
  }
  for (std::size_t r = 0; r < 2; ++r) {
    for (std::ptrdiff_t c = 0; c < 4; ++c) check("output_layer", "weights", r, c);
    check("output_layer", "theta", r, -1);
    check("output_layer", "slope", r, -1);
  }
}

TEST(Mlp, ModifiedSigmoidOfEq11) {
  // One hidden neuron, weights set by hand: K = centre + half * f(w2 f(w1 x + t1) + t2).
  MlpOptions o;
  o.hidden = 1;
  MlpModel net(o, published());
  Json j = net.toJson();
  j["input_centre"] = {0, 0, 0, 0, 0};
  j["input_half"] = {1, 1, 1, 1, 1};
  j["output_centre"] = {0, 0};
  j["output_half"] = {1, 1};
  j["hidden_layer"] = {{"weights", {{1, 0, 0, 0, 0}}}, {"theta", {0.0}}, {"slope", {0.5}}};
  j["output_layer"] = {{"weights", {{1.0}, {2.0}}}, {"theta", {0.0, -0.3}}, {"slope", {1.0, 2.0}}};
  auto m = fromJson(j);
  auto f = [](double x, double a) { return 2.0 / (1.0 + std::exp(-x / a)) - 1.0; };
  double o1 = f(0.8, 0.5);
  Coefficients k = m->predict(ModelInputs{0.8, 0, 0, 0, 0});
  EXPECT_NEAR(k.ktNmm2, f(o1, 1.0), 1e-15);
  EXPECT_NEAR(k.kr, f(2 * o1 - 0.3, 2.0), 1e-15);
}

TEST(Mlp, TrainingErrorDecreases) {
  MlpOptions o;
  o.hidden = 30;
  o.maxEpochs = 16384;
  o.targetRms = 0;
  MlpTrainReport r;
  fitMlp(published(), o, &r);
  ASSERT_EQ(r.history.size(), 15u);  // epochs 1, 2, 4, ..., 16384
  EXPECT_EQ(r.historyEpochs[0], 1);
  EXPECT_EQ(r.historyEpochs.back(), 16384);
  EXPECT_EQ(r.epochs, 16384);
  EXPECT_FALSE(r.converged);
  for (std::size_t i = 1; i < r.history.size(); ++i)
    EXPECT_LT(r.history[i], r.history[i - 1]) << "epoch " << r.historyEpochs[i];
  EXPECT_LT(r.finalRms, r.history.front() / 100);
}

TEST(Mlp, ConvergesToTheTargetAndFitsTheForces) {
  MlpOptions o;  // defaults: 30 hidden, target RMS 2e-3
  MlpTrainReport r;
  MlpModel net = fitMlp(published(), o, &r);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.finalRms, o.targetRms);
  PreparedTests data = prepareTests(lee1998Tests().tests);
  ErrorSummary e = summarize(predictTests(net, data));
  // Table 8: trained nets reproduce the forces to well under 1 %.
  EXPECT_LT(e.fxPct, 1.0);
  EXPECT_LT(e.fyPct, 0.5);
}

TEST(Mlp, SameSeedSameNetOtherSeedOtherNet) {
  MlpOptions o;
  o.hidden = 8;
  o.maxEpochs = 300;
  Json a = fitMlp(published(), o).toJson(), b = fitMlp(published(), o).toJson();
  EXPECT_EQ(a.dump(), b.dump());
  o.seed = 2;
  EXPECT_NE(fitMlp(published(), o).toJson().dump(), a.dump());
}

TEST(Mlp, FixedSlopeStaysFixed) {
  MlpOptions o;
  o.hidden = 5;
  o.maxEpochs = 50;
  o.learnSlope = false;
  o.slopeInit = 1.5;
  Json j = fitMlp(published(), o).toJson();
  for (double a : j["hidden_layer"]["slope"]) EXPECT_EQ(a, 1.5);
  o.learnSlope = true;
  j = fitMlp(published(), o).toJson();
  EXPECT_NE(j["hidden_layer"]["slope"][0].get<double>(), 1.5);
}

TEST(Mlp, FileRoundTripPredictsTheSame) {
  MlpOptions o;
  o.hidden = 6;
  o.maxEpochs = 200;
  MlpModel net = fitMlp(published(), o);
  auto back = modelFromJson(JsonDoc::parse(net.toJson().dump(1), "n.json")->root());
  for (const auto& x : published()) {
    EXPECT_EQ(back->predict(x.in).ktNmm2, net.predict(x.in).ktNmm2);
    EXPECT_EQ(back->predict(x.in).kr, net.predict(x.in).kr);
  }
}

TEST(Mlp, BadOptionsAndFiles) {
  MlpOptions o;
  o.hidden = 0;
  EXPECT_EQ(errorOf([&] { fitMlp(published(), o); }), "error: hidden neurons must be in [1, 256] (got 0)");
  o = MlpOptions{};
  o.alpha1 = 0.9;
  o.alpha2 = 0.2;
  EXPECT_EQ(errorOf([&] { fitMlp(published(), o); }),
            "error: momentum terms need |alpha2| < 1 and |alpha1| < 1 - alpha2 (got 0.9, 0.2)");
  o = MlpOptions{};
  o.hidden = 2;
  o.maxEpochs = 1;
  Json j = fitMlp(published(), o).toJson();
  j["hidden_layer"]["slope"] = {1.0, -1.0};
  std::string text = j.dump(1);
  std::string e = errorOf([&] { modelFromJson(JsonDoc::parse(text, "n.json")->root()); });
  EXPECT_NE(e.find("error: n.json:"), std::string::npos) << e;
  EXPECT_NE(e.find(": hidden_layer.slope[1] must be > 0"), std::string::npos) << e;
  j = fitMlp(published(), o).toJson();
  j["output_layer"]["weights"][1] = {1.0};
  e = errorOf([&] { modelFromJson(JsonDoc::parse(j.dump(), "n.json")->root()); });
  EXPECT_NE(e.find(": output_layer.weights[1] must have 2 numbers, not 1"), std::string::npos) << e;
}
