// GUI stress (issue 15): 1,000 random edits (gains, path type, estimator, contour
// controller, passes) through the window's document at full speed, offscreen.
// Afterwards the window shows the result of the last scenario, equal to a fresh
// core run of it (or, when that scenario is refused, the same refusal); no crash;
// resident memory grows by less than a bound.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QFile>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "control/contour_controller.h"
#include "document/scenario_document.h"
#include "estimate/contour_estimator.h"
#include "io/results_io.h"
#include "runner/sim_runner.h"
#include "runner/validate.h"
#include "sim/scenario.h"
#include "sim/simulation.h"
#include "widget_test_util.h"
#include "window/main_window.h"

using namespace cl;
using namespace cl::gui;

namespace {

double residentMb() {
  QFile f("/proc/self/statm");
  if (!f.open(QIODevice::ReadOnly)) return 0;
  const QList<QByteArray> v = f.readAll().split(' ');
  return v.size() > 1 ? v[1].toDouble() * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0) : 0;
}

}  // namespace

TEST(Stress, AThousandRandomEditsEndWithTheLastScenariosResult) {
  MainWindow w(WindowOptions{false});
  ASSERT_TRUE(w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/default.json"))));
  ScenarioDocument* doc = w.document();
  SimRunner* runner = w.runner();
  quint64 lastFailed = 0;
  RunFailure failure;
  QObject::connect(runner, &SimRunner::runFailed, [&](const RunFailure& f) {
    lastFailed = f.id;
    failure = f;
  });

  std::vector<std::string> estimators{"none"}, controllers;
  for (const ModelDesc* d : estimatorDescs()) estimators.push_back(d->type);
  for (const ModelDesc* d : contourControllerDescs()) controllers.push_back(d->type);
  if (std::find(controllers.begin(), controllers.end(), "none") == controllers.end()) controllers.push_back("none");
  const std::vector<std::string> paths{"circle", "line", "arc", "bezier", "bspline", "polyline"};

  std::mt19937 rng(15);
  auto pick = [&](const std::vector<std::string>& v) {
    return v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)];
  };
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double rssStart = 0;
  for (int i = 0; i < 1000; ++i) {
    switch (std::uniform_int_distribution<int>(0, 5)(rng)) {
      case 0:
      case 1:
        doc->setNumber(Target{Block::AxisController, static_cast<int>(rng() % 2)}, "kp", 1 + 19 * unit(rng));
        break;
      case 2: doc->setModelType(Target{Block::Path, 0}, pick(paths)); break;
      case 3: doc->setModelType(Target{Block::Estimator, 0}, pick(estimators)); break;
      case 4: doc->setModelType(Target{Block::ContourController, 0}, pick(controllers)); break;
      case 5: doc->setNumber(Target{Block::Simulation, 0}, "iterations", 1 + static_cast<int>(rng() % 2)); break;
    }
    QCoreApplication::processEvents();
    if (i == 99) rssStart = residentMb();  // after the allocator and caches warmed up
  }
  const quint64 last = runner->lastSubmitted();
  ASSERT_TRUE(test::waitUntil([&] { return !runner->busy(); }, 120000));
  const double rssEnd = residentMb();

  // The last scenario, run fresh by the core.
  const Scenario s = doc->scenario();
  std::string coreError;
  SimResult fresh;
  try {
    validateScenario(s);
    const auto path = buildScenarioPath(s);
    validateAgainstPath(s, *path);
    fresh = simulate(s, *path, SimOptions{});
  } catch (const std::exception& e) {
    coreError = e.what();
  }
  if (coreError.empty()) {
    ASSERT_NE(runner->latest(), nullptr);
    ASSERT_EQ(runner->latest()->id, last) << "the window does not show the last scenario's run";
    EXPECT_EQ(io::writeScenario(runner->latest()->scenario), io::writeScenario(s));
    const SimResult& shown = runner->latest()->result;
    EXPECT_EQ(shown.metrics.samples, fresh.metrics.samples);
    EXPECT_EQ(shown.metrics.contour.peak, fresh.metrics.contour.peak);  // the same computation, bit for bit
    EXPECT_EQ(shown.metrics.contour.rms, fresh.metrics.contour.rms);
    EXPECT_EQ(io::metricsJson(s, shown.metrics).dump(), io::metricsJson(s, fresh.metrics).dump());
  } else {
    EXPECT_EQ(lastFailed, last) << "the core refused the last scenario (" << coreError << "), the window did not";
    EXPECT_NE(failure.kind, RunFailure::Kind::Internal) << failure.message;
  }
  // Memory: the undo history of 1,000 small scenarios and the last results, not
  // a leak per run (a leaked trace per run would be 1000 x ~1 MB).
  RecordProperty("rss_start_mb", std::to_string(rssStart));
  RecordProperty("rss_end_mb", std::to_string(rssEnd));
  std::printf("[ stress ] RSS after 100 edits %.1f MB, after 1000 edits %.1f MB\n", rssStart, rssEnd);
  EXPECT_LT(rssEnd - rssStart, 150.0);
}
