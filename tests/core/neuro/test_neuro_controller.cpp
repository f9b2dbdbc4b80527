// The controller sample by sample: the learning step is minus eta times the
// gradient of E = E_x + E_y + beta E_c (eqs 7-17) through a plant whose Jacobian
// sign is frozen, the sign estimate, the safety stops and their messages.
#include <gtest/gtest.h>

#include <cmath>

#include "control/neuro/neuro_controller.h"
#include "control/neuro/neuro_entry.h"
#include "util/error.h"

using namespace cl;
using namespace cl::neuro;

namespace {

ContourControllerContext ctx2() { return ContourControllerContext{1e-3, 2, nullptr}; }

// A net of the settings' shape with every parameter non-zero.
NeuroWeights denseWeights(const NeuroSettings& st, int naxes, double phase) {
  NeuroWeights w;
  w.inputs = st.inputs;
  w.scales = st.scales;
  w.net.resize(inputCount(st.inputs, naxes), st.hidden, naxes);
  Eigen::VectorXd p(w.net.parameterCount());
  for (Eigen::Index i = 0; i < p.size(); ++i) p[i] = 0.7 * std::sin(0.9 * static_cast<double>(i) + phase);
  w.net.setParameters(p);
  return w;
}

// lastInput: the total plant input the loop commanded at sample k - 1.
SampleState sample(int k, const Vec3& ref, const Vec3& pos, const Vec3& lastInput = Vec3::Zero()) {
  SampleState s;
  s.k = k;
  s.t = k * 1e-3;
  s.ref = ref;
  s.pos = pos;
  s.err = ref - pos;
  s.lastInput = lastInput;
  return s;
}

std::string unstableText(NeuroController& c, const SampleState& s, const ContourEstimate& e) {
  try {
    c.correct(s, e);
  } catch (const UnstableError& ex) {
    return ex.what();
  }
  return "(no error)";
}

}  // namespace

TEST(NeuroController, DescribesEveryParameterOnce) {
  const ModelDesc& d = neuroDesc();
  EXPECT_EQ(d.type, "neuro");
  EXPECT_EQ(neuroControllerEntry().desc, &d);
  for (const char* key : {"hidden", "inputs", "eta", "momentum", "beta", "seed", "init_range", "position_scale_mm",
                          "error_scale_mm", "sign_mode", "jacobian_delay", "weight_limit", "output_limit",
                          "weights_file"})
    EXPECT_NE(d.find(key), nullptr) << key;
  // The paper's values are the defaults (seed 000 section 3 and Table 1), except the
  // learning rate: 0.05 destabilises the Table 1 loop in our units (docs/neuro.md).
  const NeuroSettings s = NeuroSettings::fromValues(defaultValues(d));
  EXPECT_EQ(s.hidden, 5);
  EXPECT_EQ(inputCount(s.inputs, 2), 8);
  EXPECT_EQ(s.eta, 0.001);
  EXPECT_EQ(s.momentum, 0.15);
  EXPECT_EQ(s.signMode, SignMode::Fixed);
  EXPECT_EQ(s.delay, 1);
}

TEST(NeuroController, LearningStepIsMinusEtaTimesTheFiniteDifferenceGradientOfE) {
  // The step at t = d back-propagates E(d) through the forward pass of t = 0 (d =
  // jacobian_delay; the samples in between do not learn). With a plant
  // c(d) = cbar + u^N(0) (Jacobian sign +1, frozen) and an estimator that is linear
  // in c, eps(c) = epsBar - K_r . (c - cbar), E is a function of the weights alone
  // and its gradient can be taken by finite differences.
  NeuroSettings st;
  st.eta = 1e-4;
  st.momentum = 0.0;
  st.beta = 2.5;
  for (int delay : {1, 3})
  for (InputSet set : {InputSet::Paper, InputSet::Errors, InputSet::PaperErrors}) {
    st.inputs = set;
    st.delay = delay;
    NeuroController c(st);
    const NeuroWeights w0 = denseWeights(st, 2, 0.3);
    c.setInitialWeights(w0);
    c.reset(ctx2(), false);

    const SampleState s0 = sample(0, Vec3(1.0, 2.0, 0), Vec3(0.97, 2.05, 0));
    ContourEstimate e0;
    e0.eps = 0.02;
    e0.dir = Vec3(-0.6, 0.8, 0);
    const ContourCorrection cc0 = c.correct(s0, e0);
    ASSERT_EQ(cc0.error, Vec3::Zero());  // the net's output enters after the axis controllers (eqs 3-4)
    const Vec3 u0 = cc0.output;

    const Vec3 r1(1.05, 2.02, 0), cbar(1.01, 1.99, 0);
    const Vec3 kr(-0.6, 0.8, 0);
    const double epsBar = 0.013;
    InputHistory h;
    h.origin = s0.ref;
    h.prevPos = s0.pos;
    h.prevErr = s0.err;
    MlpActivations a;
    w0.net.prepare(a);
    fillInputs(set, 2, s0, e0, h, st.scales, a.z);
    auto cost = [&](const Mlp& net) {
      MlpActivations b = a;
      net.forward(b);
      const Vec3 cc = cbar + Vec3(b.u[0], b.u[1], 0);
      const double eps = epsBar - kr.dot(cc - cbar);
      return 0.5 * (r1 - cc).squaredNorm() + st.beta * 0.5 * eps * eps;
    };
    // The net's own output at t = 0 is the one the frozen plant answers.
    MlpActivations check = a;
    w0.net.forward(check);
    ASSERT_DOUBLE_EQ(u0.x(), check.u[0]);

    for (int k = 1; k < delay; ++k) {
      c.correct(sample(k, Vec3(0.3 * k, 1.0, 0), Vec3(0.2, 0.9 * k, 0)), e0);
      ASSERT_EQ(c.net().parameters(), w0.net.parameters()) << "learned before t = d";
    }
    const Vec3 c1 = cbar + u0;
    ContourEstimate e1;
    e1.eps = epsBar - kr.dot(c1 - cbar);
    e1.dir = kr;
    c.correct(sample(delay, r1, c1), e1);
    const Eigen::VectorXd step = c.net().parameters() - w0.net.parameters();

    for (Eigen::Index i = 0; i < step.size(); ++i) {
      const double hh = 1e-6;
      Eigen::VectorXd p = w0.net.parameters();
      Mlp plus = w0.net, minus = w0.net;
      p[i] += hh;
      plus.setParameters(p);
      p[i] -= 2 * hh;
      minus.setParameters(p);
      const double fd = (cost(plus) - cost(minus)) / (2 * hh);
      EXPECT_NEAR(-step[i] / st.eta, fd, 1e-7 * std::max(1.0, std::fabs(fd)))
          << "delay " << delay << ", set " << inputSetName(set) << ", parameter " << i;
    }
    EXPECT_NEAR(c.lastCost(), cost(w0.net), 1e-15);
  }
}

TEST(NeuroController, EstimatedSignFollowsSuccessiveChanges) {
  NeuroSettings st;
  st.eta = 0.0;  // the sign is estimated whether or not the net learns
  st.signMode = SignMode::Estimated;
  NeuroController c(st);
  c.reset(ctx2(), false);
  ContourEstimate e;
  // u(0) = (0, 0), u(1) = (1, -1) (each sample sees the input of the one before);
  // c(2) - c(1) = (+0.1, +0.1): x follows its input, y opposes it.
  c.correct(sample(0, Vec3(0, 0, 0), Vec3(0, 0, 0)), e);
  c.correct(sample(1, Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, 0)), e);
  EXPECT_EQ(c.jacobianSign(), Vec3(1, 1, 1));  // not yet two changes
  c.correct(sample(2, Vec3(0, 0, 0), Vec3(0.1, 0.1, 0), Vec3(1, -1, 0)), e);
  EXPECT_EQ(c.jacobianSign().x(), 1.0);
  EXPECT_EQ(c.jacobianSign().y(), -1.0);
  // No input change (u(2) = u(1)): the sign is kept.
  c.correct(sample(3, Vec3(0, 0, 0), Vec3(0.3, -0.2, 0), Vec3(1, -1, 0)), e);
  EXPECT_EQ(c.jacobianSign().y(), -1.0);
  // A new pass starts again from +1.
  c.reset(ctx2(), true);
  EXPECT_EQ(c.jacobianSign(), Vec3(1, 1, 1));
}

TEST(NeuroController, WeightsBeyondTheBoundStopWithPassAndTime) {
  NeuroSettings st;
  st.weightLimit = 0.5;  // the dense net has parameters up to 0.7
  NeuroController c(st);
  c.setInitialWeights(denseWeights(st, 2, 0.0));
  c.reset(ctx2(), false);
  c.reset(ctx2(), true);
  c.reset(ctx2(), true);
  ContourEstimate e;
  c.correct(sample(0, Vec3(0, 0, 0), Vec3(0, 0, 0)), e);
  SampleState s = sample(532, Vec3(0.1, 0, 0), Vec3(0, 0, 0));
  EXPECT_EQ(unstableText(c, s, e), "unstable: neuro weights exceeded 0.5 in pass 3 at t = 0.532 s");
}

TEST(NeuroController, NaNWeightsAndLargeOutputsStop) {
  NeuroSettings st;
  NeuroController c(st);
  c.setInitialWeights(denseWeights(st, 2, 0.0));
  c.reset(ctx2(), false);
  ContourEstimate e;
  c.correct(sample(0, Vec3(0, 0, 0), Vec3(0, 0, 0)), e);
  SampleState bad = sample(7, Vec3(0, 0, 0), Vec3(0, 0, 0));
  bad.err.x() = std::nan("");
  EXPECT_EQ(unstableText(c, bad, e), "unstable: neuro weights became NaN in pass 1 at t = 0.007 s");

  st.outputLimit = 0.01;
  NeuroController d(st);
  d.setInitialWeights(denseWeights(st, 2, 0.0));
  d.reset(ctx2(), false);
  EXPECT_EQ(unstableText(d, sample(0, Vec3(0, 0, 0), Vec3(0, 0, 0)), e),
            "unstable: neuro output exceeded 0.01 in pass 1 at t = 0 s");
}

TEST(NeuroController, FrozenFreshNetAddsExactlyZero) {
  NeuroSettings st;
  st.eta = 0.0;
  NeuroController c(st);
  c.reset(ctx2(), false);
  ContourEstimate e;
  e.eps = 0.3;
  e.dir = Vec3(0, 1, 0);
  for (int k = 0; k < 50; ++k) {
    const Vec3 u = c.correct(sample(k, Vec3(k, 2.0 * k, 0), Vec3(k - 0.1, 2.0 * k + 0.05, 0), Vec3(3, -4, 0)), e)
                       .output;
    ASSERT_EQ(u, Vec3::Zero()) << k;
    ASSERT_FALSE(std::signbit(u.x()) || std::signbit(u.y())) << k;  // +0, so u^H + u^N == u^H for every u^H
  }
}

TEST(NeuroController, MismatchedInitialWeightsAreInputErrors) {
  NeuroSettings st;
  NeuroController c(st);
  NeuroSettings other = st;
  other.hidden = 6;
  try {
    c.setInitialWeights(denseWeights(other, 2, 0.0), "w.json");
    FAIL() << "accepted a net with 6 hidden neurons";
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "error: w.json: neuro weights do not fit: 6 hidden neurons, the controller has 5");
  }
  other = st;
  other.inputs = InputSet::Errors;
  EXPECT_THROW(c.setInitialWeights(denseWeights(other, 2, 0.0), "w.json"), InputError);
  // A 2-axis net in a 3-axis scenario.
  c.setInitialWeights(denseWeights(st, 2, 0.0), "w.json");
  EXPECT_THROW(c.reset(ContourControllerContext{1e-3, 3, nullptr}, false), InputError);
}
