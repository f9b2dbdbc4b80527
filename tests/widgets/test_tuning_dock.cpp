// The Tuning dock (issue 13 item 6): the margins it shows are the core's exact
// discrete-loop figures and follow the document; the step and ramp responses obey
// the loop's laws; autotune and optimiser Apply are one undo step each; Cancel
// stops the optimiser at once and leaves the document alone.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSlider>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>

#include <cmath>

#include "document/scenario_document.h"
#include "frequency/loop.h"
#include "io/scenario_io.h"
#include "panels/control_panel.h"
#include "panels/model_picker.h"
#include "panels/param_form.h"
#include "panels/slider_spin.h"
#include "plots/series_plot.h"
#include "tuning/autotune_page.h"
#include "tuning/curve_plot.h"
#include "tuning/loop_page.h"
#include "tuning/loop_response.h"
#include "tuning/optimise_page.h"
#include "tuning/variable_list.h"
#include "tuning/tuning_dock.h"
#include "util/number_format.h"
#include "widget_test_util.h"
#include "window/central_views.h"
#include "window/main_window.h"

using namespace cl;
using namespace cl::gui;

namespace {

struct Shown {
  explicit Shown(QSize size = QSize(1600, 1000)) : w(WindowOptions{false}) {
    w.resize(size);
    w.resetLayout();
    w.show();
    EXPECT_TRUE(w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/default.json"))));
    EXPECT_TRUE(w.raiseDock("tuning"));
    EXPECT_TRUE(test::waitUntil([&] { return loop()->upToDate(); }));
  }
  TuningDock* dock() const { return w.tuningDock(); }
  LoopPage* loop() const { return w.tuningDock()->loopPage(); }
  std::string json() const { return io::writeScenario(w.document()->scenario()); }
  MainWindow w;
};

double controller(const MainWindow& w, int axis, const char* key) {
  return w.document()->scenario().axes[static_cast<std::size_t>(axis)].controller.values.get(key);
}

}  // namespace

TEST(TuningDock, IsTabbedWithResultsAndShowsTheCoresMarginsOfTheDefaultMachine) {
  Shown s;
  auto* dock = s.w.findChild<QDockWidget*>("dock-tuning");
  ASSERT_TRUE(dock);
  EXPECT_EQ(dock->windowTitle(), "Tuning");
  auto* results = s.w.findChild<QDockWidget*>("dock-results");
  EXPECT_TRUE(s.w.tabifiedDockWidgets(results).contains(dock));
  EXPECT_EQ(s.dock()->axisCombo()->count(), 2);

  // The core's figures (contourlab-cli bode on default.json: x 66.12 deg, 38.78 dB, K_v 50).
  const freq::AxisAnalysis a = freq::analyseAxis(freq::loopModel(s.w.document()->scenario(), 0), 62.0);
  EXPECT_NEAR(a.m.phase_margin_deg, 66.12, 0.005);
  EXPECT_NEAR(a.m.gain_margin_db, 38.78, 0.005);
  EXPECT_NEAR(a.m.kv_per_s, 50.0, 1e-9);
  EXPECT_EQ(s.loop()->readoutText("phase_margin"), "66.12 deg");
  EXPECT_EQ(s.loop()->readoutText("gain_margin"), "38.78 dB");
  EXPECT_EQ(s.loop()->readoutText("kv"), "50.00 1/s");
  EXPECT_EQ(s.loop()->readoutText("crossover"), formatReadout(a.m.crossover_hz) + " Hz");
  EXPECT_EQ(s.loop()->readoutText("bandwidth"), formatReadout(a.m.bandwidth_hz) + " Hz");
  // 62 mm/s / 50 1/s = 1.24 mm of following error, shown in µm.
  EXPECT_NEAR(a.following_error_mm, 1.24, 1e-9);
  EXPECT_EQ(s.loop()->readoutText("following_error"), "1240 µm at 62 mm/s");
  EXPECT_EQ(s.loop()->readoutText("stable"), "yes");

  // The plots: L in the Bode pair (T, S on demand), Nyquist with the -1 point.
  ASSERT_FALSE(s.loop()->magnitudePlot()->curves().empty());
  EXPECT_EQ(s.loop()->magnitudePlot()->curves()[0].name, "L");
  EXPECT_EQ(s.loop()->magnitudePlot()->xLabel(), "frequency f [Hz]");
  EXPECT_EQ(s.loop()->phasePlot()->yLabel(), "phase [deg]");
  const std::size_t before = s.loop()->magnitudePlot()->curves().size();
  s.loop()->closedBox()->setChecked(true);
  s.loop()->sensitivityBox()->setChecked(true);
  EXPECT_EQ(s.loop()->magnitudePlot()->curves().size(), before + 2);
  bool minusOne = false;
  for (const Curve& c : s.loop()->nyquistPlot()->curves())
    minusOne = minusOne || (c.marker && c.x == std::vector<double>{-1.0} && c.y == std::vector<double>{0.0});
  EXPECT_TRUE(minusOne);
  // Nyquist on equal scales, so the unit circle is a circle.
  s.loop()->plots()->setCurrentWidget(s.loop()->nyquistPlot());
  s.loop()->nyquistPlot()->replotNow();
  EXPECT_NEAR(s.loop()->nyquistPlot()->pixelsPerUnitX() / s.loop()->nyquistPlot()->pixelsPerUnitY(), 1.0, 1e-6);
  // The magnitude at the shown crossover is 0 dB (to the grid's resolution).
  const LoopData& d = *s.loop()->shown();
  std::size_t k = 0;
  while (k + 1 < d.fHz.size() && d.fHz[k + 1] < a.m.crossover_hz) ++k;
  EXPECT_GT(d.lDb[k], 0.0);
  EXPECT_LT(d.lDb[k + 1], 0.0);
  // The phase at the crossover is -180 + PM.
  const double t = (a.m.crossover_hz - d.fHz[k]) / (d.fHz[k + 1] - d.fHz[k]);
  EXPECT_NEAR(d.lDeg[k] + t * (d.lDeg[k + 1] - d.lDeg[k]), -180.0 + a.m.phase_margin_deg, 0.5);
}

TEST(TuningDock, MarginsFollowTheDocumentAndTheAxisSelector) {
  Shown s;
  const QString pm0 = s.loop()->readoutText("phase_margin");
  s.w.document()->setNumber(Target{Block::AxisController, 0}, "kp", 12.0);
  ASSERT_TRUE(test::waitUntil([&] { return s.loop()->upToDate(); }));
  const freq::AxisMargins m = freq::margins(freq::loopModel(s.w.document()->scenario(), 0));
  EXPECT_NE(s.loop()->readoutText("phase_margin"), pm0);
  EXPECT_EQ(s.loop()->readoutText("phase_margin"), formatReadout(m.phase_margin_deg) + " deg");
  EXPECT_EQ(s.loop()->readoutText("kv"), formatReadout(m.kv_per_s) + " 1/s");
  EXPECT_NEAR(m.kv_per_s, 120.0, 1e-9);  // K_v = kp * gain of the type-1 plant
  // Undo brings the old margins back.
  s.w.document()->undoStack()->undo();
  ASSERT_TRUE(test::waitUntil([&] { return s.loop()->upToDate(); }));
  EXPECT_EQ(s.loop()->readoutText("phase_margin"), pm0);
  // A drag of the Control dock's kp slider: the readout follows every step of it.
  auto* kp = qobject_cast<SliderSpin*>(s.w.controlPanel()->axisPicker(0)->form()->editor("kp"));
  ASSERT_NE(kp, nullptr);
  QSlider* slider = kp->slider();
  for (int step = 1; step <= 3; ++step) {
    slider->setValue(slider->value() + 40);
    ASSERT_TRUE(test::waitUntil([&] { return s.loop()->upToDate(); }));
    const double now = controller(s.w, 0, "kp");
    EXPECT_GT(now, 5.0);
    EXPECT_EQ(s.loop()->readoutText("kv"), formatReadout(now * 10.0) + " 1/s") << "step " << step;
  }
  // The y axis: K_v 57.5 (kp 5 x 11.5 1/s).
  s.w.document()->undoStack()->undo();  // the drag: one merged step
  s.dock()->setAxis(1);
  ASSERT_TRUE(test::waitUntil([&] { return s.loop()->upToDate(); }));
  EXPECT_EQ(s.loop()->shown()->axisName, "y");
  EXPECT_EQ(s.loop()->readoutText("kv"), "57.50 1/s");
}

TEST(TuningDock, AnAxisWithoutALinearModelShowsTheCoresMessage) {
  Shown s;
  s.w.document()->edit("no viscous friction", [](Scenario& sc) {
    sc.axes[0].plant.type = "mass_friction";
    sc.axes[0].plant.values = ParamValues();
    sc.axes[0].plant.values.set("viscous", 0.0);
  });
  ASSERT_TRUE(test::waitUntil([&] { return s.loop()->upToDate(); }));
  EXPECT_TRUE(s.loop()->messageLabel()->isVisibleTo(s.loop()));
  EXPECT_TRUE(s.loop()->messageLabel()->text().contains("viscous = 0 has no linear model"))
      << s.loop()->messageLabel()->text().toStdString();
  EXPECT_EQ(s.loop()->readoutText("phase_margin"), "–");
  EXPECT_TRUE(s.loop()->magnitudePlot()->curves().empty());
}

TEST(TuningDock, StepAndRampResponsesObeyTheLoopsLaws) {
  const io::LoadedScenario ls = test::defaultScenario();
  const freq::LoopModel m = freq::loopModel(ls.scenario, 0);
  const freq::AxisAnalysis a = freq::analyseAxis(m, 62.0);
  const int n = tuning::responseSamples(m, a.m.crossover_hz);
  EXPECT_GE(n, 200);
  // Type-1 loop: a step settles at the reference, a ramp at f / K_v behind it.
  const tuning::TimeResponse st = tuning::stepResponse(m, 4 * n);
  EXPECT_EQ(st.y.front(), 0.0);  // the ZOH: the first output moves only at k = 1
  EXPECT_NEAR(st.y.back(), 1.0, 1e-6);
  const tuning::TimeResponse rp = tuning::rampResponse(m, 62.0, 4 * n);
  EXPECT_NEAR(rp.e.back(), a.following_error_mm, 1e-6 * a.following_error_mm);
  EXPECT_NEAR(rp.e.back(), 62.0 / 50.0, 1e-6);
  // Full velocity feed-forward removes the steady following error.
  Scenario ff = ls.scenario;
  ff.axes[0].controller.values.set("velocity_ff", 1.0);
  const freq::LoopModel mf = freq::loopModel(ff, 0);
  EXPECT_NEAR(tuning::rampResponse(mf, 62.0, 4 * n).e.back(), 0.0, 1e-6);
  // An integrator (type 2) also removes it, and the step still settles at 1.
  Scenario pi = ls.scenario;
  pi.axes[0].controller.values.set("ki", 2.0);
  const freq::LoopModel mi = freq::loopModel(pi, 0);
  EXPECT_NEAR(tuning::rampResponse(mi, 62.0, 20000).e.back(), 0.0, 1e-3);
  EXPECT_NEAR(tuning::stepResponse(mi, 20000).y.back(), 1.0, 1e-4);

  // The dock's plots say what they show, with units.
  Shown s;
  s.loop()->plots()->setCurrentIndex(2);
  ASSERT_EQ(s.loop()->rampPlot()->series().size(), 2u);
  EXPECT_NEAR(s.loop()->rampPlot()->series()[0].y.back(), 1240.0, 0.01);  // µm
  EXPECT_EQ(s.loop()->stepPlot()->series().size(), 2u);
}

TEST(TuningDock, AutotuneApplyIsOneUndoStepAndUndoRestoresTheGains) {
  Shown s;
  AutotunePage* at = s.dock()->autotunePage();
  s.dock()->pages()->setCurrentWidget(at);
  // A linear axis (no Coulomb friction), where the relay cycle sits at the linear
  // loop's phase crossover (autotune.h).
  s.w.document()->setNumber(Target{Block::Plant, 0}, "coulomb", 0.0);
  at->ruleCombo()->setCurrentIndex(at->ruleCombo()->findData("tl"));
  at->runButton()->click();
  ASSERT_TRUE(test::waitUntil([&] { return !at->running() && at->result(); }, 30000))
      << at->resultLabel()->text().toStdString();
  const freq::RelayResult& r = *at->result();
  EXPECT_GT(r.ku, 0);
  EXPECT_GT(r.tu, 0);
  // The relay finds the linear loop's phase crossover (autotune.h) within 2 %.
  ASSERT_GT(r.predictedKu, 0);
  EXPECT_NEAR(r.ku / r.predictedKu, 1.0, 0.02);
  double kp = 0, ki = 0, kd = 0;
  ASSERT_TRUE(at->gains(kp, ki, kd));
  EXPECT_NEAR(kp, r.ku / 2.2, 1e-12 * kp);  // Tyreus-Luyben
  EXPECT_TRUE(at->resultLabel()->text().contains(formatReadout(kp)));
  // The same figures as the core (contourlab-cli autotune) gives for these settings.
  freq::RelaySettings set;
  set.rule = "tl";
  const freq::RelayResult core = freq::relayAutotune(s.w.document()->scenario(), "x", set);
  EXPECT_EQ(r.ku, core.ku);
  EXPECT_EQ(r.tu, core.tu);
  ASSERT_TRUE(at->applyButton()->isEnabled());
  const int steps = s.w.document()->undoStack()->count();
  at->applyButton()->click();
  EXPECT_EQ(s.w.document()->undoStack()->count(), steps + 1);
  EXPECT_DOUBLE_EQ(controller(s.w, 0, "kp"), kp);
  EXPECT_DOUBLE_EQ(controller(s.w, 0, "ki"), ki);
  EXPECT_DOUBLE_EQ(controller(s.w, 0, "kd"), kd);
  EXPECT_TRUE(s.w.document()->undoStack()->undoText().startsWith("Autotune")) << s.w.document()->undoStack()->undoText().toStdString();
  s.w.document()->undoStack()->undo();
  EXPECT_EQ(controller(s.w, 0, "kp"), 5.0);
  EXPECT_EQ(controller(s.w, 0, "ki"), 0.0);
  EXPECT_EQ(controller(s.w, 0, "kd"), 0.1);
  ASSERT_TRUE(s.w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/seed001_table2_pid.json"))));
  EXPECT_FALSE(at->result());
  EXPECT_FALSE(at->applyButton()->isEnabled());
}

TEST(TuningDock, OptimiserVariablesArePreTickedFromTheSelectedAxis) {
  Shown s;
  OptimisePage* op = s.dock()->optimisePage();
  const std::vector<std::string> keys = op->variables()->keys();
  EXPECT_NE(std::find(keys.begin(), keys.end(), "axes.y.controller.kp"), keys.end());
  EXPECT_EQ(op->variables()->tickedKeys(), (std::vector<std::string>{"axes.x.controller.kp", "axes.x.controller.kd"}));
  s.dock()->setAxis(1);
  EXPECT_EQ(op->variables()->tickedKeys(), (std::vector<std::string>{"axes.y.controller.kp", "axes.y.controller.kd"}));
  // Bounds from the current value: /10 ... x10 on a log scale.
  QString err;
  const auto spec = op->buildSpec(&err);
  ASSERT_TRUE(spec) << err.toStdString();
  ASSERT_EQ(spec->variables.size(), 2u);
  EXPECT_DOUBLE_EQ(spec->variables[0].min, 0.5);
  EXPECT_DOUBLE_EQ(spec->variables[0].max, 50.0);
  EXPECT_TRUE(spec->variables[0].log);
  // With a contour controller (seed 001 Table 5: CCC gain 20) its tunable gains come ticked too.
  ASSERT_TRUE(s.w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/papers/seed001_table5_circle_ccc.json"))));
  s.dock()->setAxis(0);
  EXPECT_EQ(op->variables()->tickedKeys(), (std::vector<std::string>{"axes.x.controller.kp", "axes.x.controller.kd",
                                                                      "contour.controller.gain", "contour.controller.kp"}));
  ASSERT_TRUE(op->buildSpec(&err)) << err.toStdString();
  EXPECT_DOUBLE_EQ(op->buildSpec(&err)->variables[2].max, 200.0);  // gain 20 x 10
  // Bad bounds are refused with a reason, nothing runs.
  op->variables()->setBounds("axes.x.controller.kp", 5, 1, false);
  EXPECT_FALSE(op->buildSpec(&err));
  EXPECT_TRUE(err.contains("max must be greater than min")) << err.toStdString();
}

TEST(TuningDock, OptimiserCancelStopsWithinASecondAndLeavesTheDocumentAlone) {
  Shown s;
  OptimisePage* op = s.dock()->optimisePage();
  s.dock()->pages()->setCurrentWidget(op);
  op->evaluationsSpin()->setValue(100000);
  // 100 turns: about 100,000 samples a run, so the optimiser is still busy when
  // Cancel comes; Cancel must not wait for the budget, only for the run under way.
  s.w.document()->edit("100 turns", [](Scenario& sc) { sc.path["turns"] = 100; });
  const std::string before = s.json();
  const int steps = s.w.document()->undoStack()->count();
  op->runButton()->click();
  ASSERT_TRUE(op->running());
  ASSERT_TRUE(test::waitUntil([&] { return op->progressBar()->value() >= 3; }));
  QElapsedTimer t;
  t.start();
  op->cancelButton()->click();
  ASSERT_TRUE(test::waitUntil([&] { return !op->running(); }, 5000));
  EXPECT_LT(t.elapsed(), 1000);
  ASSERT_TRUE(op->outcome());
  EXPECT_TRUE(op->outcome()->cancelled);
  EXPECT_FALSE(op->applyButton()->isEnabled());
  EXPECT_EQ(s.json(), before);
  EXPECT_EQ(s.w.document()->undoStack()->count(), steps);
}

TEST(TuningDock, OptimiserImprovesTheContourErrorAndApplyIsOneUndoStep) {
  Shown s;
  OptimisePage* op = s.dock()->optimisePage();
  s.dock()->pages()->setCurrentWidget(op);
  op->evaluationsSpin()->setValue(40);
  ASSERT_TRUE(op->phaseBox()->isChecked());  // PM >= 45 deg on every axis
  op->runButton()->click();
  ASSERT_TRUE(test::waitUntil([&] { return !op->running(); }, 60000));
  ASSERT_TRUE(op->outcome() && op->outcome()->result) << op->statusLabel()->text().toStdString();
  const tune::TuneResult& r = *op->outcome()->result;
  EXPECT_TRUE(r.feasible);
  EXPECT_LT(r.best.objective, 0.9 * r.before.objective);
  for (const auto& f : r.best.scenarios.front().axes) EXPECT_GE(f.phaseMarginDeg, 45.0 - 1e-6) << f.axis;
  // The live plot got every evaluation that ran (the core's per-evaluation hook).
  const auto& curves = op->historyPlot()->curves();
  ASSERT_EQ(curves.size(), 3u);
  int ok = 0;
  for (const auto& h : r.history) ok += h.status == "ok";
  EXPECT_EQ(static_cast<int>(curves[0].x.size() + curves[1].x.size()), ok);
  EXPECT_EQ(op->historyPlot()->yLabel(), "peak ε [µm]");
  EXPECT_GT(op->resultTable()->rowCount(), 3);

  const int steps = s.w.document()->undoStack()->count();
  ASSERT_TRUE(op->applyButton()->isEnabled());
  op->applyButton()->click();
  EXPECT_EQ(s.w.document()->undoStack()->count(), steps + 1);
  EXPECT_DOUBLE_EQ(controller(s.w, 0, "kp"), r.best.values[0]);
  EXPECT_DOUBLE_EQ(controller(s.w, 0, "kd"), r.best.values[1]);
  s.w.document()->undoStack()->undo();
  EXPECT_EQ(controller(s.w, 0, "kp"), 5.0);
  EXPECT_EQ(controller(s.w, 0, "kd"), 0.1);
  EXPECT_TRUE(s.w.document()->undoStack()->redoText().startsWith("Optimiser: x kp 5 → "))
      << s.w.document()->undoStack()->redoText().toStdString();
  // Another scenario loaded: the old result is no longer offered.
  ASSERT_TRUE(s.w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/seed001_table2_pid.json"))));
  EXPECT_FALSE(op->applyButton()->isEnabled());
  EXPECT_FALSE(op->outcome());
}

TEST(TuningDock, At1024x700NothingInTheDockIsCutAndThePlotsKeepTheirRoom) {
  Shown s(QSize(1024, 700));
  for (int page = 0; page < s.dock()->pages()->count(); ++page) {
    s.dock()->pages()->setCurrentIndex(page);
    QTest::qWait(30);
    for (QWidget* c : s.dock()->findChildren<QWidget*>()) {
      if (!c->isVisible() || c->isWindow()) continue;
      const QSize hint = c->minimumSizeHint();
      if (!hint.isValid()) continue;
      EXPECT_GE(c->width(), hint.width()) << "page " << page << ": " << c->metaObject()->className() << " '"
                                          << c->objectName().toStdString() << "'";
    }
    auto* area = qobject_cast<QScrollArea*>(s.w.findChild<QDockWidget*>("dock-tuning")->widget());
    ASSERT_TRUE(area);
    EXPECT_LE(area->widget()->width(), area->viewport()->width()) << "page " << page;
  }
  EXPECT_GE(s.w.views()->width(), 480);
}

TEST(TuningDock, EveryInputSaysWhatItDoes) {
  Shown s;
  for (int page = 0; page < s.dock()->pages()->count(); ++page) {
    s.dock()->pages()->setCurrentIndex(page);
    QTest::qWait(20);
    int inputs = 0;
    for (QWidget* c : s.dock()->findChildren<QWidget*>()) {
      const bool input = qobject_cast<QAbstractSpinBox*>(c) || qobject_cast<QComboBox*>(c) ||
                         qobject_cast<QLineEdit*>(c) || qobject_cast<QAbstractButton*>(c) ||
                         qobject_cast<QAbstractSlider*>(c) || qobject_cast<QTableWidget*>(c);
      if (!input || !c->isVisibleTo(s.dock()) || qobject_cast<QScrollBar*>(c)) continue;
      // The parts of a compound editor (a spin box's line edit, a combo's list).
      QWidget* p = c->parentWidget();
      if (qobject_cast<QAbstractSpinBox*>(p) || qobject_cast<QComboBox*>(p)) continue;
      ++inputs;
      QString what = c->metaObject()->className();
      if (auto* b = qobject_cast<QAbstractButton*>(c)) what += " \"" + b->text() + "\"";
      EXPECT_FALSE(c->toolTip().isEmpty()) << "page " << page << ": " << what.toStdString();
    }
    EXPECT_GE(inputs, 3) << "page " << page;
  }
}

TEST(TuningDock, AutoRelayOnTheFrictionalDefaultMachine) {
  // The relay field starts at "auto": on the default machine (Coulomb 0.2 on x) the
  // relay is sized from the friction and K_u lands near the linear loop's, where a
  // relay of 1 read it five times too high.
  Shown s;
  AutotunePage* at = s.dock()->autotunePage();
  s.dock()->pages()->setCurrentWidget(at);
  at->runButton()->click();
  ASSERT_TRUE(test::waitUntil([&] { return !at->running() && at->result(); }, 30000))
      << at->resultLabel()->text().toStdString();
  const freq::RelayResult& r = *at->result();
  EXPECT_TRUE(r.relayAuto);
  EXPECT_DOUBLE_EQ(r.relay, 100.0);
  ASSERT_GT(r.predictedKu, 0);
  EXPECT_NEAR(r.ku / r.predictedKu, 1.0, 0.025);
  EXPECT_TRUE(at->resultLabel()->text().contains("(auto)")) << at->resultLabel()->text().toStdString();
}
