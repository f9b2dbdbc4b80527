// The Cutting dock: the cut's force at the scenario's feed, and applying it puts
// disturbance.cutting into the scenario (one undo step) that the next run uses.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QLabel>

#include "cutting/end_mill.h"
#include "document/scenario_document.h"
#include "panels/cutting_panel.h"
#include "panels/param_form.h"
#include "panels/slider_spin.h"
#include "plots/series_plot.h"
#include "runner/sim_runner.h"
#include "widget_test_util.h"
#include "window/main_window.h"
#include "window/run_status.h"
#include "util/number_format.h"

using namespace cl;
using namespace cl::gui;

TEST(CuttingPanel, ShowsTheModelForceAndAppliesTheCut) {
  MainWindow w(WindowOptions{false});
  w.show();
  ASSERT_TRUE(w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/default.json"))));
  ASSERT_TRUE(test::waitUntil([&] { return w.runner()->latest() && !w.runner()->busy(); }));
  // A milling feed (seed 003 Table 1: 85 mm/min); at the preset's 62 mm/s the chip
  // would be 3 mm per tooth and the force tens of kN.
  w.document()->setNumber(Target{Block::Feed, 0}, "rate_mm_s", 85.0 / 60.0);
  ASSERT_TRUE(test::waitUntil([&] { return !w.runner()->busy(); }));
  CuttingPanel* p = w.cuttingPanel();
  ASSERT_TRUE(w.document()->scenario().cutting.is_null());
  EXPECT_FALSE(p->applyBox()->isChecked());
  // Three series (F_x, F_y, |F|) over two revolutions of 360 steps.
  ASSERT_EQ(p->plot()->series().size(), 3u);
  EXPECT_EQ(p->plot()->series()[0].y.size(), 720u);
  // The mean in the summary is the closed form of seed 003 eq 7 at the scenario's feed.
  cutting::CuttingConditions c;  // the form's defaults: D 16, 2 flutes, RD 2, AD 20, 600 rpm, down
  c.feedMmMin = w.document()->scenario().feed.get("rate_mm_s") * 60.0;
  const cutting::Forces avg = cutting::averageForces(c, {4047.0, 0.5076});
  EXPECT_TRUE(p->summary()->text().contains(QString("F_x %1 N").arg(formatReadout(avg.fx)))) << p->summary()->text().toStdString();
  // The feed in the window's unit (issue 17.9), not the paper's mm/min.
  EXPECT_TRUE(p->summary()->text().contains("feed 1.417 mm/s (")) << p->summary()->text().toStdString();
  EXPECT_FALSE(p->summary()->text().contains("mm/min"));

  p->applyBox()->setChecked(true);
  ASSERT_TRUE(w.document()->scenario().cutting.is_object());
  EXPECT_EQ(w.document()->scenario().cutting["kt_n_per_mm2"], 4047.0);
  auto* ad = qobject_cast<SliderSpin*>(p->form()->editor("axial_depth_mm"));
  ASSERT_NE(ad, nullptr);
  ad->spin()->setValue(12);
  EXPECT_EQ(w.document()->scenario().cutting["axial_depth_mm"], 12.0);
  ASSERT_TRUE(test::waitUntil([&] {
    const RunOutputPtr& out = w.runner()->latest();
    return !w.runner()->busy() && out->scenario.cutting.is_object() &&
           out->scenario.cutting.value("axial_depth_mm", 0.0) == 12.0;
  })) << w.runStatus()->message().toStdString();
  // Undo twice: the depth, then the cut itself.
  w.document()->undoStack()->undo();
  w.document()->undoStack()->undo();
  EXPECT_TRUE(w.document()->scenario().cutting.is_null());
  EXPECT_FALSE(p->applyBox()->isChecked());
}
