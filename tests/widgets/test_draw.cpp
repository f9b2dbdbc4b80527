// Drawing a path: points added, dragged (one undo step per drag) and deleted,
// every step undoable, and the drawn path simulated.
#include <gtest/gtest.h>

#include <QTest>

#include <qcustomplot.h>

#include <cmath>
#include <vector>

#include "document/scenario_document.h"
#include "draw/draw_model.h"
#include "draw/draw_tool.h"
#include "plots/xy_plot.h"
#include "window/central_views.h"
#include "runner/sim_runner.h"
#include "widget_test_util.h"
#include "window/main_window.h"

using namespace cl;
using namespace cl::gui;

namespace {

Json points(const ScenarioDocument& d) { return d.scenario().path["points"]; }

struct Fixture {
  MainWindow w{WindowOptions{false}};
  Fixture() {
    w.show();
    EXPECT_TRUE(w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/default.json"))));
    w.drawTool()->setActive(true);
    w.drawTool()->setSnap(true);
    w.drawTool()->setGrid(1.0);
  }
  ScenarioDocument& doc() { return *w.document(); }
  DrawTool& tool() { return *w.drawTool(); }
};

}  // namespace

TEST(Draw, ClicksAddSnappedPointsAndTheDrawingBecomesThePath) {
  Fixture f;
  const Json circle = f.doc().scenario().path;
  f.w.drawModel()->startNew();
  f.tool().press({0.3, -0.2}, Qt::LeftButton);
  f.tool().release();
  // One point is no path yet: the circle stays.
  EXPECT_EQ(f.doc().scenario().path, circle);
  f.tool().press({10.4, 0.1}, Qt::LeftButton);
  f.tool().release();
  f.tool().press({9.6, 12.2}, Qt::LeftButton);
  f.tool().release();
  EXPECT_EQ(f.doc().scenario().path["type"], "polyline");
  EXPECT_EQ(points(f.doc()), Json::parse("[[0,0],[10,0],[10,12]]"));
  EXPECT_EQ(f.doc().undoStack()->count(), 3);
  // The drawn path is what runs next.
  ASSERT_TRUE(test::waitUntil([&] {
    return !f.w.runner()->busy() && f.w.runner()->latest()->scenario.path["type"] == "polyline";
  }));
  // Undo back to one point restores the circle; redo brings the drawing back.
  f.doc().undoStack()->undo();
  f.doc().undoStack()->undo();
  EXPECT_EQ(f.doc().scenario().path, circle);
  f.doc().undoStack()->redo();
  f.doc().undoStack()->redo();
  EXPECT_EQ(points(f.doc()), Json::parse("[[0,0],[10,0],[10,12]]"));
}

TEST(Draw, ADragIsOneUndoStep) {
  Fixture f;
  f.w.drawModel()->startNew();
  for (QPointF p : {QPointF(0, 0), QPointF(10, 0), QPointF(10, 10)}) {
    f.tool().press(p, Qt::LeftButton);
    f.tool().release();
  }
  const int before = f.doc().undoStack()->count();
  f.tool().press({10, 0}, Qt::LeftButton);  // on point 2
  for (double y = 0.5; y <= 5.0; y += 0.5) f.tool().drag({10 + y, y});
  f.tool().release();
  EXPECT_EQ(f.doc().undoStack()->count(), before + 1);
  EXPECT_EQ(points(f.doc()), Json::parse("[[0,0],[15,5],[10,10]]"));
  f.doc().undoStack()->undo();
  EXPECT_EQ(points(f.doc()), Json::parse("[[0,0],[10,0],[10,10]]"));
  f.doc().undoStack()->redo();
  EXPECT_EQ(points(f.doc()), Json::parse("[[0,0],[15,5],[10,10]]"));
}

TEST(Draw, DeleteAndShiftInsert) {
  Fixture f;
  f.w.drawModel()->startNew();
  for (QPointF p : {QPointF(0, 0), QPointF(10, 0), QPointF(10, 10)}) {
    f.tool().press(p, Qt::LeftButton);
    f.tool().release();
  }
  // Shift+click near the first segment inserts between points 1 and 2.
  f.tool().press({5, 1}, Qt::LeftButton, Qt::ShiftModifier);
  f.tool().release();
  EXPECT_EQ(points(f.doc()), Json::parse("[[0,0],[5,1],[10,0],[10,10]]"));
  // Right click on a point deletes it; undo puts it back in its place.
  f.tool().press({10, 0}, Qt::RightButton);
  EXPECT_EQ(points(f.doc()), Json::parse("[[0,0],[5,1],[10,10]]"));
  f.doc().undoStack()->undo();
  EXPECT_EQ(points(f.doc()), Json::parse("[[0,0],[5,1],[10,0],[10,10]]"));
  f.w.drawModel()->setSelected(0);
  f.tool().deleteSelected();
  EXPECT_EQ(points(f.doc()), Json::parse("[[5,1],[10,0],[10,10]]"));
}

TEST(Draw, KindChangeKeepsThePointsAndIsUndoable) {
  Fixture f;
  f.w.drawModel()->startNew();
  for (QPointF p : {QPointF(0, 0), QPointF(4, 8), QPointF(8, -8), QPointF(12, 0)}) {
    f.tool().press(p, Qt::LeftButton);
    f.tool().release();
  }
  f.w.drawModel()->setKind("bspline");
  EXPECT_EQ(f.doc().scenario().path["type"], "bspline");
  EXPECT_EQ(f.doc().scenario().path["degree"], 3);
  EXPECT_EQ(points(f.doc()), Json::parse("[[0,0],[4,8],[8,-8],[12,0]]"));
  ASSERT_TRUE(test::waitUntil([&] {
    return !f.w.runner()->busy() && f.w.runner()->latest()->scenario.path["type"] == "bspline";
  }));
  f.doc().undoStack()->undo();
  EXPECT_EQ(f.doc().scenario().path["type"], "polyline");
  EXPECT_EQ(f.w.drawModel()->kind(), "polyline");
}

// Issue 17: the view does not re-fit while drawing, so a click lands where it is
// aimed, on the screen as the user sees it, click after click.
TEST(Draw, AClickLandsWhereItIsAimed) {
  Fixture f;
  ASSERT_TRUE(test::waitUntil([&] { return f.w.runner()->latest() && !f.w.runner()->busy(); }));
  QTest::qWait(100);
  XyPlot* xy = f.w.views()->xy();
  QCustomPlot* cp = xy->customPlot();
  f.w.drawModel()->startNew();
  const QCPRange x0 = cp->xAxis->range(), y0 = cp->yAxis->range();
  // Whole millimetres (the grid snaps to 1 mm) spread over the view.
  std::vector<QPointF> aims;
  for (QPointF r : {QPointF(0.8, 0.2), QPointF(0.2, 0.7), QPointF(0.55, 0.9), QPointF(0.1, 0.1), QPointF(0.5, 0.5)})
    aims.emplace_back(std::round(x0.lower + r.x() * x0.size()), std::round(y0.lower + r.y() * y0.size()));
  int n = 0;
  for (QPointF aim : aims) {
    // Aimed on the screen as it is now (after the previous click's run and replot).
    const QPoint px(static_cast<int>(std::lround(cp->xAxis->coordToPixel(aim.x()))),
                    static_cast<int>(std::lround(cp->yAxis->coordToPixel(aim.y()))));
    QTest::mouseClick(cp, Qt::LeftButton, Qt::NoModifier, px);
    ++n;
    ASSERT_EQ(static_cast<int>(f.w.drawModel()->points().size()), n);
    EXPECT_EQ(f.w.drawModel()->points().back(), aim) << "click " << n;
    // The drawn path runs and is redrawn; the view stays where it was.
    if (n >= 2) {
      ASSERT_TRUE(test::waitUntil([&] {
        const RunOutputPtr out = f.w.runner()->latest();
        return !f.w.runner()->busy() && out->scenario.path.contains("points") &&
               static_cast<int>(out->scenario.path["points"].size()) == n;
      }));
    }
    QTest::qWait(2 * PlotWidget::kReplotMs + 20);
    EXPECT_EQ(cp->xAxis->range().lower, x0.lower) << "click " << n;
    EXPECT_EQ(cp->xAxis->range().upper, x0.upper) << "click " << n;
    EXPECT_EQ(cp->yAxis->range().lower, y0.lower) << "click " << n;
    EXPECT_EQ(cp->yAxis->range().upper, y0.upper) << "click " << n;
  }
  // Fit view is the explicit action that moves it.
  xy->fitView();
  QTest::qWait(2 * PlotWidget::kReplotMs + 20);
  EXPECT_NE(cp->xAxis->range().lower, x0.lower);
}
