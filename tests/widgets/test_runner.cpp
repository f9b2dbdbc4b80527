// The worker thread and newest-wins: results carry the scenario they ran, rapid
// edits end with the last one, bad values and unstable runs are reported.
#include <gtest/gtest.h>

#include <QSignalSpy>

#include "runner/sim_runner.h"
#include "widget_test_util.h"

using namespace cl;
using namespace cl::gui;

namespace {

double kp(const RunOutput& o) { return o.scenario.axes[0].controller.values.get("kp"); }

struct Collector {
  std::vector<RunOutputPtr> results;
  std::vector<RunFailure> failures;
  explicit Collector(SimRunner& r) {
    QObject::connect(&r, &SimRunner::resultReady, [this](const RunOutputPtr& o) { results.push_back(o); });
    QObject::connect(&r, &SimRunner::runFailed, [this](const RunFailure& f) { failures.push_back(f); });
  }
};

}  // namespace

TEST(Runner, AnEditedGainYieldsAResultCarryingIt) {
  SimRunner runner;
  Collector c(runner);
  io::LoadedScenario ls = test::defaultScenario();
  runner.submit(ls.scenario, ls.path);
  ASSERT_TRUE(test::waitUntil([&] { return !runner.busy(); }));
  ASSERT_EQ(c.results.size(), 1u);
  EXPECT_EQ(kp(*c.results[0]), 5.0);
  const double peak5 = c.results[0]->result.metrics.contour.peak;

  Scenario s = ls.scenario;
  s.axes[0].controller.values.set("kp", 9.0);
  const quint64 id = runner.submit(s, ls.path);
  ASSERT_TRUE(test::waitUntil([&] { return !runner.busy(); }));
  ASSERT_EQ(c.results.size(), 2u);
  EXPECT_EQ(c.results[1]->id, id);
  EXPECT_EQ(kp(*c.results[1]), 9.0);
  EXPECT_NE(c.results[1]->result.metrics.contour.peak, peak5);
  EXPECT_EQ(c.results[1]->result.trace.size(), c.results[1]->result.metrics.samples);
  EXPECT_EQ(c.results[1]->nearest[0].size(), c.results[1]->result.trace.size());
  EXPECT_TRUE(c.failures.empty());
}

TEST(Runner, TwoHundredRapidEditsEndWithTheLast) {
  SimRunner runner;
  Collector c(runner);
  io::LoadedScenario ls = test::defaultScenario();
  Scenario s = ls.scenario;
  double last = 0;
  // The worker is held while the edits arrive, as it would be busy with a long
  // run: only the newest request may run afterwards, whatever the thread timing.
  runner.hold();
  for (int i = 0; i < 200; ++i) {
    last = 2.0 + 0.025 * i;
    s.axes[0].controller.values.set("kp", last);
    runner.submit(s, ls.path);
  }
  EXPECT_TRUE(runner.busy());
  runner.release();
  ASSERT_TRUE(test::waitUntil([&] { return !runner.busy(); }, 60000));
  ASSERT_EQ(c.results.size(), 1u);  // the 199 stale edits were dropped, not run
  EXPECT_EQ(c.results.back()->id, runner.lastSubmitted());
  EXPECT_DOUBLE_EQ(kp(*c.results.back()), last);
  EXPECT_DOUBLE_EQ(kp(*runner.latest()), last);
  for (std::size_t i = 1; i < c.results.size(); ++i) EXPECT_GT(c.results[i]->id, c.results[i - 1]->id);
  EXPECT_TRUE(c.failures.empty());
}

TEST(Runner, OutOfRangeValueIsReportedWithItsKey) {
  SimRunner runner;
  Collector c(runner);
  io::LoadedScenario ls = test::defaultScenario();
  Scenario s = ls.scenario;
  s.axes[1].controller.values.set("kp", -1.0);
  runner.submit(s, ls.path);
  ASSERT_TRUE(test::waitUntil([&] { return !runner.busy(); }));
  ASSERT_EQ(c.failures.size(), 1u);
  EXPECT_EQ(c.failures[0].kind, RunFailure::Kind::BadInput);
  EXPECT_EQ(c.failures[0].message.rfind("error: axes.y.controller.kp = -1 is out of range", 0), 0u)
      << c.failures[0].message;
  EXPECT_TRUE(c.results.empty());
}

TEST(Runner, DivergingRunIsReportedAsUnstable) {
  SimRunner runner;
  Collector c(runner);
  io::LoadedScenario ls = test::defaultScenario();
  Scenario s = ls.scenario;
  s.sim.set("divergence_limit_mm", 1e-6);  // any tracking error "diverges"
  runner.submit(s, ls.path);
  ASSERT_TRUE(test::waitUntil([&] { return !runner.busy(); }));
  ASSERT_EQ(c.failures.size(), 1u);
  EXPECT_EQ(c.failures[0].kind, RunFailure::Kind::Unstable);
  EXPECT_EQ(c.failures[0].message.rfind("unstable: |error| exceeded 1e-06 mm at t = ", 0), 0u)
      << c.failures[0].message;
}

TEST(Runner, CancelStopsALongRun) {
  SimRunner runner;
  Collector c(runner);
  io::LoadedScenario ls = test::defaultScenario();
  Scenario s = ls.scenario;
  s.sim.set("iterations", 5000);  // minutes of work
  runner.submit(s, ls.path);
  QSignalSpy progress(&runner, &SimRunner::progress);
  ASSERT_TRUE(test::waitUntil([&] { return progress.count() > 0; }));
  runner.cancel();
  EXPECT_FALSE(runner.busy());
  ASSERT_EQ(c.failures.size(), 1u);
  EXPECT_EQ(c.failures[0].kind, RunFailure::Kind::Cancelled);
  // The worker is free again: the next run finishes.
  runner.submit(ls.scenario, ls.path);
  ASSERT_TRUE(test::waitUntil([&] { return !runner.busy(); }));
  ASSERT_EQ(c.results.size(), 1u);
  EXPECT_EQ(c.results[0]->scenario.iterations(), 1);
}
