// The perceptron of seed 000 (eqs 5-6) and its learning step (eqs 11-17): forward
// pass by hand, back-propagated gradients against finite differences, the
// momentum rule as printed, deterministic initialisation.
#include <gtest/gtest.h>

#include <cmath>

#include "control/neuro/mlp.h"

using cl::neuro::Mlp;
using cl::neuro::MlpActivations;

namespace {

// A net with every parameter non-zero (randomize() leaves W and xi_out at 0).
Mlp denseNet(int l1, int l2, int k, double phase) {
  Mlp net(l1, l2, k);
  Eigen::VectorXd p(net.parameterCount());
  for (Eigen::Index i = 0; i < p.size(); ++i) p[i] = 0.9 * std::sin(1.3 * static_cast<double>(i) + phase);
  net.setParameters(p);
  return net;
}

}  // namespace

TEST(NeuroMlp, ForwardIsEquationsFiveAndSix) {
  Mlp net(2, 2, 2);
  net.V() << 0.5, -1.0, 2.0, 0.25;
  net.xiHidden() << 0.1, -0.2;
  net.W() << 1.0, -2.0, 0.5, 3.0;
  net.xiOut() << 0.05, -0.5;
  MlpActivations a;
  net.prepare(a);
  a.z << 0.3, -0.7;
  net.forward(a);
  // eq 5 with f(q) = (1 - e^-q) / (1 + e^-q)
  auto f = [](double q) { return (1 - std::exp(-q)) / (1 + std::exp(-q)); };
  const double o1 = f(0.5 * 0.3 - 1.0 * -0.7 + 0.1);
  const double o2 = f(2.0 * 0.3 + 0.25 * -0.7 - 0.2);
  EXPECT_NEAR(a.o[0], o1, 1e-15);
  EXPECT_NEAR(a.o[1], o2, 1e-15);
  // eq 6, linear outputs with thresholds
  EXPECT_NEAR(a.u[0], 1.0 * o1 - 2.0 * o2 + 0.05, 1e-15);
  EXPECT_NEAR(a.u[1], 0.5 * o1 + 3.0 * o2 - 0.5, 1e-15);
}

TEST(NeuroMlp, GradientMatchesFiniteDifferences) {
  // Any cost of the outputs; here E = sum_k g_k u_k + u_k^2 / 2 so dE/du = g + u.
  Mlp net = denseNet(8, 5, 2, 0.4);
  MlpActivations a;
  net.prepare(a);
  a.z << 0.4, -1.2, 0.7, 0.05, 2.0, -0.3, 0.9, -0.6;
  const Eigen::Vector2d g(0.3, -1.7);
  auto cost = [&](const Mlp& m) {
    MlpActivations b;
    m.prepare(b);
    b.z = a.z;
    m.forward(b);
    return g.dot(b.u) + 0.5 * b.u.squaredNorm();
  };
  net.forward(a);
  const Eigen::VectorXd dEdu = g + a.u;
  Eigen::VectorXd grad(net.parameterCount());
  net.gradient(a, dEdu, grad);
  for (Eigen::Index i = 0; i < net.parameterCount(); ++i) {
    const double h = 1e-6;
    Eigen::VectorXd p = net.parameters();
    Mlp plus = net, minus = net;
    p[i] += h;
    plus.setParameters(p);
    p[i] -= 2 * h;
    minus.setParameters(p);
    const double fd = (cost(plus) - cost(minus)) / (2 * h);
    EXPECT_NEAR(grad[i], fd, 1e-8 * std::max(1.0, std::fabs(fd))) << "parameter " << i;
  }
}

TEST(NeuroMlp, MomentumStepIsEquationEleven) {
  // p(t+1) = p(t) - eta g(t) - alpha eta g(t-1): the momentum term is the previous
  // gradient step, as printed.
  Mlp net(1, 1, 1);
  Eigen::VectorXd g1(4), g2(4);
  g1 << 1.0, 2.0, -1.0, 0.5;
  g2 << -3.0, 0.0, 4.0, 1.0;
  const double eta = 0.1, alpha = 0.15;
  net.learn(g1, eta, alpha);
  EXPECT_DOUBLE_EQ(net.parameters()[0], -eta * 1.0);
  net.learn(g2, eta, alpha);
  for (int i = 0; i < 4; ++i)
    EXPECT_DOUBLE_EQ(net.parameters()[i], -eta * g1[i] - eta * g2[i] - alpha * eta * g1[i]) << i;
  // After clearMomentum() the next step has no momentum term.
  const Eigen::VectorXd before = net.parameters();
  net.clearMomentum();
  net.learn(g1, eta, alpha);
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(net.parameters()[i], before[i] - eta * g1[i]) << i;
}

TEST(NeuroMlp, RandomizeIsDeterministicAndLeavesTheOutputLayerAtZero) {
  Mlp a(8, 5, 2), b(8, 5, 2), c(8, 5, 2);
  a.randomize(7, 0.5);
  b.randomize(7, 0.5);
  c.randomize(8, 0.5);
  EXPECT_EQ(a.parameters(), b.parameters());
  EXPECT_NE(a.parameters(), c.parameters());
  EXPECT_LE(a.V().cwiseAbs().maxCoeff(), 0.5);
  EXPECT_GT(a.V().cwiseAbs().maxCoeff(), 0.25);  // 40 draws: not all tiny
  EXPECT_GT(a.xiHidden().cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(a.W().cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(a.xiOut().cwiseAbs().maxCoeff(), 0.0);
  // A fresh net outputs exactly zero whatever the inputs.
  MlpActivations act;
  a.prepare(act);
  act.z.setConstant(3.0);
  a.forward(act);
  EXPECT_EQ(act.u[0], 0.0);
  EXPECT_EQ(act.u[1], 0.0);
}

TEST(NeuroMlp, MaxAbsParameterSeesNaN) {
  Mlp net(2, 2, 2);
  Eigen::VectorXd p = net.parameters();
  p[3] = -5.0;
  net.setParameters(p);
  EXPECT_EQ(net.maxAbsParameter(), 5.0);
  p[1] = std::nan("");
  net.setParameters(p);
  EXPECT_TRUE(std::isnan(net.maxAbsParameter()));
}
