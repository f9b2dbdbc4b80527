// Edit-to-plot latency of live tuning (SPEC: <= 100 ms for presets of up to
// 20,000 samples). Prints the figures; asserts only that every edit arrived.
// Measured from the document edit (what a spin box or slider does) to the end
// of the XY plot's replot that shows the run of that edit.
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <QTest>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "document/scenario_document.h"
#include "plots/xy_plot.h"
#include "runner/sim_runner.h"
#include "widget_test_util.h"
#include "window/central_views.h"
#include "window/main_window.h"

using namespace cl;
using namespace cl::gui;

namespace {

void measure(const char* label, const std::string& scenarioText, const QString& view) {
  MainWindow w(WindowOptions{false});
  w.resize(1600, 1000);
  w.show();
  w.views()->setView(view);
  io::LoadedScenario ls = test::scenarioFromText(scenarioText);
  w.document()->load(std::move(ls), QString());
  ASSERT_TRUE(test::waitUntil([&] { return w.runner()->latest() && !w.runner()->busy(); }, 60000));
  PlotWidget* plot = w.views()->currentPlot();
  ASSERT_NE(plot, nullptr);
  std::vector<double> total, sim;
  for (int i = 0; i < 15; ++i) {
    const double kp = 4.0 + 0.1 * i;
    QElapsedTimer t;
    bool shown = false;
    double ms = 0;
    // Waits in an event loop, as the application does: QTest::qWaitFor sleeps 10 ms
    // between its polls without handling events, which added up to 10 ms per hop
    // (edit -> worker -> result -> replot timer) to what this measured.
    QEventLoop loop;
    auto c = QObject::connect(plot, &PlotWidget::replotted, [&]() {
      const RunOutputPtr& out = w.runner()->latest();
      if (out && out->scenario.axes[0].controller.values.get("kp") == kp && !shown) {
        shown = true;
        ms = static_cast<double>(t.nsecsElapsed()) / 1e6;
        loop.quit();
      }
    });
    QTimer::singleShot(60000, &loop, &QEventLoop::quit);
    t.start();
    w.document()->setNumber(Target{Block::AxisController, 0}, "kp", kp);
    if (!shown) loop.exec();
    ASSERT_TRUE(shown) << "the edit's result was not plotted within 60 s";
    total.push_back(ms);
    sim.push_back(w.runner()->latest()->simulateMs);
    QObject::disconnect(c);
    // Edits a user makes by hand are apart; let the replot throttle settle.
    QTest::qWait(60);
  }
  std::sort(total.begin(), total.end());
  std::sort(sim.begin(), sim.end());
  std::printf("[latency] %-44s samples %6zu  edit->plot median %6.1f ms  max %6.1f ms  (simulate median %6.1f ms)\n",
              label, w.runner()->latest()->result.trace.size(), total[total.size() / 2], total.back(),
              sim[sim.size() / 2]);
}

const char* kAxes = R"("axes": {
    "x": {"plant": {"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10.0, "coulomb": 0.2},
          "controller": {"type": "pid", "kp": 5, "ki": 0, "kd": 0.1}},
    "y": {"plant": {"type": "type1", "time_constant_s": 0.065, "gain_per_s": 11.5, "coulomb": 0.3},
          "controller": {"type": "pid", "kp": 5, "ki": 0, "kd": 0.1}}})";

}  // namespace

TEST(Latency, DefaultPreset) {
  measure("default (circle, 1 turn)", std::string(R"({"name": "l1", "path": {"type": "circle", "center": [0, 0],
    "radius": 10}, "feed": {"rate_mm_s": 62}, )") + kAxes + "}", "xy");
}

TEST(Latency, TwentyThousandSamples) {
  // 19.7 turns of R = 10 mm at 62 mm/s: 19,963 samples of 1 ms.
  measure("circle 19.7 turns, no estimators", std::string(R"({"name": "l2", "path": {"type": "circle",
    "center": [0, 0], "radius": 10, "turns": 19.7}, "feed": {"rate_mm_s": 62}, )") + kAxes + "}", "xy");
}

TEST(Latency, TwentyThousandSamplesSixEstimatorsAndCcc) {
  measure("circle 19.7 turns, CCC + 6 compared", std::string(R"({"name": "l3", "path": {"type": "circle",
    "center": [0, 0], "radius": 10, "turns": 19.7}, "feed": {"rate_mm_s": 62},
    "contour": {"estimator": "knot_point", "controller": {"type": "ccc", "gain": 1}},
    "compare_estimators": ["tangent", "circle", "velocity", "vector_estimate", "knot_point", "parametric"], )") +
              kAxes + "}", "xy");
}

TEST(Latency, TwentyThousandSamplesTimePlot) {
  measure("circle 19.7 turns, contour-error plot", std::string(R"({"name": "l4", "path": {"type": "circle",
    "center": [0, 0], "radius": 10, "turns": 19.7}, "feed": {"rate_mm_s": 62},
    "compare_estimators": ["tangent", "circle", "velocity", "vector_estimate", "knot_point", "parametric"], )") +
              kAxes + "}", "time");
}
