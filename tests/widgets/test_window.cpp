// The main window: bad files never crash and never replace the document,
// path files become the path, scenarios save and load back, paper numbers
// show beside ours.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QSlider>
#include <QTabBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>

#include <qcustomplot.h>

#include "compare/compare_dialog.h"
#include "document/scenario_document.h"
#include "draw/draw_model.h"
#include "draw/draw_tool.h"
#include "export/report_pdf.h"
#include "io/results_io.h"
#include "io/scenario_io.h"
#include "panels/model_picker.h"
#include "panels/results_panel.h"
#include "plots/learning_plot.h"
#include "plots/polar_plot.h"
#include "plots/xy_plot.h"
#include "runner/sim_runner.h"
#include "util/number_format.h"
#include "widget_test_util.h"
#include "window/central_views.h"
#include "window/main_window.h"
#include "window/presets.h"
#include "window/run_status.h"
#include "window/scenario_title.h"
#include "window/session_store.h"

using namespace cl;
using namespace cl::gui;

namespace {

QString writeTemp(const QString& name, const std::string& text) {
  const QString f = test::tempDir() + "/" + name;
  QFile file(f);
  file.open(QIODevice::WriteOnly);
  file.write(text.data(), static_cast<qint64>(text.size()));
  return f;
}

QString src(const char* rel) { return QString::fromStdString(test::sourceFile(rel)); }

}  // namespace

TEST(Window, ABadScenarioFileIsALocatedErrorAndKeepsTheDocument) {
  MainWindow w(WindowOptions{false});
  ASSERT_TRUE(w.openScenario(src("resources/scenarios/default.json")));
  const std::string before = io::writeScenario(w.document()->scenario());
  const QString bad = writeTemp("bad.json", "{\n  \"name\": \"x\",\n  \"sampling_time_s\": -1\n}\n");
  QString err;
  EXPECT_FALSE(w.openScenario(bad, &err));
  EXPECT_TRUE(err.startsWith("error: " + bad + ":3:")) << err.toStdString();
  EXPECT_TRUE(w.runStatus()->isError());
  EXPECT_EQ(io::writeScenario(w.document()->scenario()), before);
  EXPECT_FALSE(w.openScenario(test::tempDir() + "/missing.json", &err));
  EXPECT_TRUE(err.startsWith("error: ")) << err.toStdString();
}

TEST(Window, APathFileBecomesThePathAndA3DPathNeedsZ) {
  MainWindow w(WindowOptions{false});
  ASSERT_TRUE(w.openScenario(src("resources/scenarios/default.json")));
  ASSERT_TRUE(test::waitUntil([&] { return !w.runner()->busy(); }));
  ASSERT_TRUE(w.openAnyFile(src("resources/scenarios/3d/helices_g17_g18.ngc")));
  EXPECT_EQ(w.document()->scenario().path["type"], "gcode");
  ASSERT_TRUE(test::waitUntil([&] { return !w.runner()->busy(); }));
  EXPECT_TRUE(w.runStatus()->isError());
  EXPECT_TRUE(w.runStatus()->message().contains("no Z axis")) << w.runStatus()->message().toStdString();
  w.document()->setAxisCount(3);
  ASSERT_TRUE(test::waitUntil([&] {
    return !w.runner()->busy() && w.runner()->latest()->scenario.path["type"] == "gcode";
  }));
  EXPECT_EQ(w.runner()->latest()->path->dim(), 3);
  QString err;
  EXPECT_FALSE(w.openAnyFile("/tmp/picture.png", &err));
  EXPECT_TRUE(err.startsWith("not a path file")) << err.toStdString();
}

TEST(Window, SavedScenarioReadsBackTheSame) {
  MainWindow w(WindowOptions{false});
  ASSERT_TRUE(w.openScenario(src("resources/scenarios/3d/gcode_helices_cec.json")));
  w.document()->setNumber(Target{Block::Feed, 0}, "rate_mm_s", 33.0);
  EXPECT_TRUE(w.document()->isModified());
  const QString f = test::tempDir() + "/saved.json";
  QString err;
  ASSERT_TRUE(w.saveScenario(f, &err)) << err.toStdString();
  EXPECT_FALSE(w.document()->isModified());
  // The G-code file is still found from the new folder.
  io::LoadedScenario back = io::readScenarioFile(f.toStdString());
  EXPECT_EQ(back.scenario.feed.get("rate_mm_s"), 33.0);
  EXPECT_EQ(io::scenarioToJson(back.scenario)["axes"], io::scenarioToJson(w.document()->scenario())["axes"]);
  EXPECT_EQ(back.path->dim(), 3);
}

TEST(Window, PaperNumbersShowBesideOursWithTheRatio) {
  const QString f = writeTemp("paper.json", R"({
    "name": "paper check",
    "path": {"type": "circle", "center": [0, 0], "radius": 10},
    "feed": {"rate_mm_s": 62},
    "axes": {"x": {"plant": {"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10}},
             "y": {"plant": {"type": "type1", "time_constant_s": 0.065, "gain_per_s": 11.5}}},
    "paper": {"source": "made-up check", "values": {"contour_error.peak_mm": 0.5}}
  })");
  MainWindow w(WindowOptions{false});
  w.show();
  ASSERT_TRUE(w.openScenario(f));
  ASSERT_TRUE(test::waitUntil([&] { return w.runner()->latest() && !w.runner()->busy(); }));
  QTableWidget* t = w.resultsPanel()->table();
  EXPECT_FALSE(t->isColumnHidden(2));
  const double peak = w.runner()->latest()->metrics["contour_error"]["peak_mm"].get<double>();
  ASSERT_EQ(t->item(0, 0)->text(), "Contour error peak [µm]");
  EXPECT_EQ(t->item(0, 1)->text(), formatReadout(peak * 1000));
  EXPECT_EQ(t->item(0, 2)->text(), "500");
  EXPECT_EQ(t->item(0, 3)->text(), formatReadout(peak / 0.5, 3));
  // A circle: the polar view has its ISO 230-4 style figures.
  ASSERT_TRUE(w.views()->polar()->data().has_value());
  EXPECT_GT(w.views()->polar()->data()->fig.radialRange, 0.0);
}

TEST(Window, ViewsByName) {
  MainWindow w(WindowOptions{false});
  for (const QString& v : CentralViews::viewNames()) {
    EXPECT_TRUE(w.views()->setView(v));
    EXPECT_EQ(w.views()->viewName(), v);
  }
  EXPECT_FALSE(w.views()->setView("sideways"));
  EXPECT_TRUE(w.raiseDock("control"));
  EXPECT_FALSE(w.raiseDock("kitchen"));
}

TEST(Window, SessionStoreRemembersRecentFilesAndTheLastScenario) {
  SessionStore s(true);
  const QString a = writeTemp("a.json", "{}"), b = writeTemp("b.json", "{}");
  s.addRecent(a);
  s.addRecent(b);
  s.addRecent(a);
  EXPECT_EQ(s.recentFiles().mid(0, 2), QStringList({a, b}));
  s.saveLast({"", "{\"name\": 1}", "/tmp"});
  EXPECT_EQ(s.last().text, "{\"name\": 1}");
  EXPECT_EQ(s.last().baseDir, "/tmp");
  SessionStore off(false);
  EXPECT_TRUE(off.recentFiles().isEmpty());
}

// A plot on a hidden tab gets no resize event, so exporting it at another aspect
// must still lay it out at the asked size: the polar trace keeps its shape (equal
// scales) whether the picture is tall or wide.
TEST(Window, HiddenPolarPlotKeepsEqualScalesInExports) {
  MainWindow w(WindowOptions{false});
  w.show();
  ASSERT_TRUE(w.openScenario(QString(CONTOURLAB_SOURCE_DIR) + "/resources/scenarios/default.json"));
  ASSERT_TRUE(test::waitUntil([&] { return w.runner()->latest() && !w.runner()->busy(); }));
  ASSERT_TRUE(w.views()->setView("xy"));
  ASSERT_TRUE(w.views()->polar()->data().has_value());
  auto redBoxAspect = [&](const QSize& size) {
    const QImage img = w.views()->polar()->renderImage(size).convertToFormat(QImage::Format_RGB32);
    int x0 = img.width(), x1 = -1, y0 = img.height(), y1 = -1;
    // Only inside the inscribed disk: the legend's red sample sits in a corner.
    const double cx = img.width() / 2.0, cy = img.height() / 2.0, r = std::min(cx, cy);
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) {
        if (std::hypot(x - cx, y - cy) > r) continue;
        const QColor c = img.pixelColor(x, y);
        if (c.red() > 150 && c.green() < 90 && c.blue() < 90) {
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
      }
    EXPECT_GT(x1 - x0, 50) << size.width() << "x" << size.height();
    return double(x1 - x0) / std::max(1, y1 - y0);
  };
  const double tall = redBoxAspect(QSize(600, 1000)), wide = redBoxAspect(QSize(1000, 600));
  EXPECT_NEAR(tall / wide, 1.0, 0.03) << "tall " << tall << " wide " << wide;
}

// ---- issue 17: geometry you can trust, names that follow the path, one unit ----

namespace {

struct Shown {
  MainWindow w{WindowOptions{false}};
  explicit Shown(QSize size = QSize(1600, 1000), const char* scenario = "resources/scenarios/default.json") {
    w.resize(size);
    w.show();
    EXPECT_TRUE(w.openScenario(src(scenario)));
    settle();
  }
  void settle() {
    EXPECT_TRUE(test::waitUntil([&] { return w.runner()->latest() && !w.runner()->busy(); }));
    QTest::qWait(2 * PlotWidget::kReplotMs + 20);  // the replot throttle
  }
};

double aspect(const PlotWidget* p) { return p->pixelsPerUnitX() / p->pixelsPerUnitY(); }

}  // namespace

TEST(Window, XyAndPolarKeepEqualScalesAfterResizeZoomAndNewData) {
  Shown s;
  for (const char* view : {"xy", "polar"}) {
    ASSERT_TRUE(s.w.views()->setView(view));
    QTest::qWait(100);
    PlotWidget* p = s.w.views()->currentPlot();
    ASSERT_TRUE(p->equalAspect()) << view;
    EXPECT_NEAR(aspect(p), 1.0, 1e-6) << view;
    // Wide, tall, small and back: one unit is as many pixels on x as on y at
    // once after the resize, before any replot timer.
    for (QSize size : {QSize(1600, 600), QSize(900, 1000), QSize(1024, 700), QSize(1600, 1000)}) {
      s.w.resize(size);
      QCoreApplication::processEvents();
      EXPECT_NEAR(aspect(p), 1.0, 1e-6) << view << " at " << size.width() << "x" << size.height();
      QTest::qWait(60);
      EXPECT_NEAR(aspect(p), 1.0, 1e-6) << view << " at " << size.width() << "x" << size.height();
    }
  }
  // The user's zoom (x only, as a careless caller could) and a resize keep equal scales.
  XyPlot* xy = s.w.views()->xy();
  ASSERT_TRUE(s.w.views()->setView("xy"));
  QTest::qWait(60);
  xy->customPlot()->xAxis->setRange(-5, 5);
  xy->replotNow();
  EXPECT_FALSE(xy->autoFit());
  EXPECT_NEAR(aspect(xy), 1.0, 1e-6);
  s.w.resize(1200, 800);
  QCoreApplication::processEvents();
  EXPECT_NEAR(aspect(xy), 1.0, 1e-6);
  // New data: another path, and a re-tuned run of it.
  s.w.document()->setModelType(Target{Block::Path, 0}, "line");
  s.settle();
  EXPECT_NEAR(aspect(xy), 1.0, 1e-6);
  s.w.document()->setNumber(Target{Block::AxisController, 0}, "kp", 3.0);
  s.settle();
  EXPECT_NEAR(aspect(xy), 1.0, 1e-6);
}

TEST(Window, TitleResultsCompareAndReportNameThePathAfterASwitch) {
  Shown s;
  const QString name = QString::fromStdString(s.w.document()->scenario().name);
  EXPECT_TRUE(s.w.windowTitle().startsWith(name)) << s.w.windowTitle().toStdString();
  EXPECT_TRUE(s.w.resultsPanel()->headerText().contains(name.toHtmlEscaped()));
  // A line, a G-code file and a drawing: each is named; the old name only as
  // "edited from".
  auto check = [&](const QString& what) {
    s.settle();
    const RunOutputPtr out = s.w.runner()->latest();
    const QString t = s.w.titleOf(out->scenario);
    EXPECT_TRUE(t.startsWith(what)) << t.toStdString();
    EXPECT_TRUE(t.contains("edited from \"" + name + "\"")) << t.toStdString();
    EXPECT_TRUE(s.w.windowTitle().contains(t)) << s.w.windowTitle().toStdString();
    EXPECT_TRUE(s.w.resultsPanel()->headerText().contains(t.toHtmlEscaped())) << s.w.resultsPanel()->headerText().toStdString();
    EXPECT_EQ(runReport(*out, s.w.views()->reportPlots(), t).title, t);
    CompareDialog* c = s.w.showCompare();
    bool named = false;
    for (QLabel* l : c->findChildren<QLabel*>()) named = named || l->text().contains(t.toHtmlEscaped());
    EXPECT_TRUE(named) << "Compare does not name " << t.toStdString();
    c->close();
  };
  s.w.document()->setModelType(Target{Block::Path, 0}, "line");
  check("Line");
  ASSERT_TRUE(s.w.openAnyFile(src("resources/scenarios/examples/pocket.ngc")));
  check(pathSummary(s.w.document()->scenario().path));
  EXPECT_TRUE(pathSummary(s.w.document()->scenario().path).endsWith("pocket.ngc"));
  s.w.drawModel()->startNew();
  s.w.drawTool()->setActive(true);
  for (QPointF p : {QPointF(0, 0), QPointF(10, 0), QPointF(10, 10)}) {
    s.w.drawTool()->press(p, Qt::LeftButton);
    s.w.drawTool()->release();
  }
  check(pathSummary(s.w.document()->scenario().path));
  EXPECT_TRUE(pathSummary(s.w.document()->scenario().path).endsWith("3 points"));
  // Undone back to the loaded path, the scenario's own name is right again.
  while (s.w.document()->undoStack()->canUndo()) s.w.document()->undoStack()->undo();
  s.settle();
  EXPECT_EQ(s.w.titleOf(s.w.runner()->latest()->scenario), name);
}

TEST(Window, PathTypeBoxAndDrawKindFollowTheDocument) {
  Shown s;
  // A choice that does not happen (a file type whose dialog was cancelled) does
  // not stay in the box: the next sync shows the document's type.
  ModelPicker picker(pathTypeDescs(), QString());
  picker.setConfig("circle", {});
  picker.combo()->setCurrentIndex(picker.combo()->findData("gcode"));
  picker.setConfig("circle", {});
  EXPECT_EQ(picker.combo()->currentData().toString(), "circle");
  // Draw's curve kind starts again at a polyline with a new document.
  s.w.drawModel()->startNew();
  s.w.drawTool()->setActive(true);
  for (QPointF p : {QPointF(0, 0), QPointF(5, 5), QPointF(10, 0)}) {
    s.w.drawTool()->press(p, Qt::LeftButton);
    s.w.drawTool()->release();
  }
  s.w.drawModel()->setKind("bspline");
  EXPECT_EQ(s.w.drawModel()->kind(), "bspline");
  ASSERT_TRUE(s.w.openScenario(src("resources/scenarios/default.json")));
  EXPECT_EQ(s.w.drawModel()->kind(), "polyline");
}

TEST(Window, AnUnstableRunMarksPlotsAndResultsStaleUntilTheNextGoodRun) {
  Shown s;
  EXPECT_TRUE(s.w.views()->staleNote().isEmpty());
  EXPECT_FALSE(s.w.resultsPanel()->isStale());
  s.w.document()->setNumber(Target{Block::Simulation, 0}, "divergence_limit_mm", 1e-6);
  ASSERT_TRUE(test::waitUntil([&] { return !s.w.runner()->busy() && !s.w.views()->staleNote().isEmpty(); }));
  EXPECT_TRUE(s.w.views()->staleNote().contains("unstable"));
  EXPECT_TRUE(s.w.views()->xy()->staleNote().contains("unstable"));
  EXPECT_TRUE(s.w.resultsPanel()->isStale());
  EXPECT_TRUE(s.w.resultsPanel()->headerText().contains("Stale"));
  // Exports show data, not the note.
  EXPECT_EQ(s.w.views()->xy()->renderImage(QSize(400, 300)),
            [&] {
              s.w.views()->xy()->setStaleNote(QString());
              return s.w.views()->xy()->renderImage(QSize(400, 300));
            }());
  s.w.document()->undoStack()->undo();
  s.settle();
  EXPECT_TRUE(s.w.views()->staleNote().isEmpty());
  EXPECT_FALSE(s.w.resultsPanel()->isStale());
}

TEST(Window, PresetsAreScenariosOnlyAndErrorsAreReadableUntilTheNextSuccess) {
  const QStringList presets = presetFiles();
  EXPECT_TRUE(presets.contains("default.json"));
  EXPECT_TRUE(presets.contains("papers/seed001_table5_circle_ccc.json"));
  for (const QString& p : presets) {
    EXPECT_FALSE(p.contains("weights")) << p.toStdString();
    EXPECT_FALSE(p.endsWith(".study.json")) << p.toStdString();
    EXPECT_NO_THROW(io::readScenarioFile((presetDir() + "/" + p).toStdString())) << p.toStdString();
  }
  // The weights file the menu used to offer is refused with a located error,
  // shown whole above the plots (the status line would cut it off) ...
  Shown s;
  const QString weights = src("resources/scenarios/papers/seed000_weights/table3_circle_nn50.json");
  EXPECT_FALSE(isScenarioFile(weights));
  QString err;
  EXPECT_FALSE(s.w.openScenario(weights, &err));
  EXPECT_EQ(s.w.views()->banner(), err);
  EXPECT_TRUE(err.startsWith("error: ")) << err.toStdString();
  // ... and cleared by the next success.
  ASSERT_TRUE(s.w.openScenario(src("resources/scenarios/seed001_table2_pid.json")));
  EXPECT_TRUE(s.w.views()->banner().isEmpty());
}

namespace {

// Issue 17.8 at the window's current size: with each dock raised, no visible
// widget is narrower than its minimum size hint (spin, slider and combo arrows,
// tab bars), and the raised dock's form fits the dock's width (only the height
// scrolls: nothing is cut at the right edge).
void expectNothingCut(MainWindow& w, const std::string& when) {
  for (const char* dock : {"path", "machine", "control", "cutting", "results"}) {
    ASSERT_TRUE(w.raiseDock(dock));
    QTest::qWait(30);
    for (QWidget* c : w.findChildren<QWidget*>()) {
      if (!c->isVisible() || c->isWindow()) continue;
      // Qt's own dock title buttons are drawn smaller than their hint by Qt itself.
      if (c->objectName().startsWith("qt_dockwidget_")) continue;
      const QSize hint = c->minimumSizeHint();
      if (!hint.isValid()) continue;
      EXPECT_GE(c->width(), hint.width()) << when << ", " << dock << ": " << c->metaObject()->className() << " '"
                                          << c->objectName().toStdString() << "' " << c->width() << " < "
                                          << hint.width();
    }
    auto* d = w.findChild<QDockWidget*>(QString("dock-") + dock);
    ASSERT_TRUE(d);
    auto* area = qobject_cast<QScrollArea*>(d->widget());
    ASSERT_TRUE(area && area->widget());
    EXPECT_LE(area->widget()->width(), area->viewport()->width()) << when << ", " << dock << ": the form is cut";
    EXPECT_FALSE(area->horizontalScrollBar()->isVisible()) << when << ", " << dock;
  }
  QTabBar* bar = w.views()->tabs()->tabBar();
  const QRect last = bar->tabRect(bar->count() - 1);
  EXPECT_LE(last.right(), bar->width()) << when << ": the last tab is behind the scroll arrows";
  EXPECT_GE(w.views()->width(), 480) << when;
  // The magnification slider keeps a usable width (four decades by hand).
  const QList<QSlider*> sliders = w.views()->findChildren<QSlider*>();
  ASSERT_FALSE(sliders.isEmpty());
  EXPECT_GE(sliders.front()->width(), 140) << when;
}

}  // namespace

TEST(Window, At1024x700EveryWidgetHasItsMinimumSizeAndEveryTabIsReachable) {
  Shown s(QSize(1024, 700));
  expectNothingCut(s.w, "1024x700");
  // Back at 1600 x 1000 the docks take their share again, without Reset layout.
  s.w.resize(1600, 1000);
  QTest::qWait(50);
  expectNothingCut(s.w, "1600x1000 after 1024x700");
  for (QDockWidget* d : s.w.findChildren<QDockWidget*>())
    if (d->isVisible() && d->x() >= 0) {
      EXPECT_GE(d->width(), 340) << "back at 1600x1000: " << d->objectName().toStdString();
    }
  // And down again: the plots keep their room.
  s.w.resize(1024, 700);
  QTest::qWait(50);
  expectNothingCut(s.w, "1024x700 again");
  // View > Reset layout after a detour to 1600 x 1000 gives the docks their share.
  s.w.resize(1600, 1000);
  s.w.resetLayout();
  QTest::qWait(50);
  for (QDockWidget* d : s.w.findChildren<QDockWidget*>())
    if (d->isVisible()) {
      EXPECT_GE(d->width(), 230) << d->objectName().toStdString();
    }
  expectNothingCut(s.w, "1600x1000 after Reset layout");
}

// One unit per quantity: the same labels and units whatever the size of the
// error (a run of microns and one of millimetres).
TEST(Window, OneUnitPerQuantityInEveryPlotAndResultsRow) {
  Shown s;
  struct Expect {
    const char* plot;
    const char* x;
    const char* y;
  };
  const Expect table[] = {{"XY path", "x [mm]", "y [mm]"},
                          {"Polar (ballbar)", "", ""},
                          {"Contour error", "time t [s]", "contour error ε [µm]"},
                          {"Tracking error", "time t [s]", "tracking error [µm]"},
                          {"Control effort", "time t [s]", "control effort u [plant input]"},
                          {"Learning curve", "pass", "peak contour error [µm]"}};
  auto checkAll = [&](const char* run) {
    const std::vector<PlotWidget*> plots = s.w.views()->plots();
    ASSERT_EQ(plots.size(), std::size(table));
    for (std::size_t i = 0; i < plots.size(); ++i) {
      QTest::qWait(1);
      EXPECT_EQ(plots[i]->title(), table[i].plot) << run;
      EXPECT_EQ(plots[i]->customPlot()->xAxis->label(), table[i].x) << run << " " << table[i].plot;
      EXPECT_EQ(plots[i]->customPlot()->yAxis->label(), table[i].y) << run << " " << table[i].plot;
    }
    EXPECT_EQ(s.w.views()->learning()->customPlot()->yAxis2->label(), "ISE [mm²]") << run;
    const RunOutputPtr out = s.w.runner()->latest();
    for (const MetricRow& r : metricRows(*out)) {
      const QString l = r.label.toLower();
      if (l.contains("ise")) {
        EXPECT_EQ(r.unit, "mm²") << run << " " << r.label.toStdString();
      } else if (l.contains("error") || l.contains("peak") || l.contains("e_peak")) {
        EXPECT_EQ(r.unit, "µm") << run << " " << r.label.toStdString();
      }
      if (r.unit == "µm") {
        EXPECT_EQ(r.scale, 1000.0) << r.label.toStdString();
      }
      if (l.contains("feed")) {
        EXPECT_EQ(r.unit, "mm/s") << r.label.toStdString();
      }
    }
    // The Results table shows the same units.
    QTableWidget* t = s.w.resultsPanel()->table();
    for (int row = 0; row < t->rowCount(); ++row) {
      const QString l = t->item(row, 0)->text();
      if (l.contains("error", Qt::CaseInsensitive) && !l.contains("ISE")) {
        EXPECT_TRUE(l.endsWith("[µm]")) << run << " " << l.toStdString();
      }
    }
  };
  ASSERT_LT(s.w.runner()->latest()->result.metrics.contour.peak, 0.5);
  checkAll("microns");
  // Millimetres of error: a tenth of the gain at ten times the feed.
  s.w.document()->setNumber(Target{Block::Feed, 0}, "rate_mm_s", 400);
  s.w.document()->setNumber(Target{Block::AxisController, 0}, "kp", 0.5);
  s.w.document()->setNumber(Target{Block::AxisController, 1}, "kp", 0.5);
  s.settle();
  ASSERT_GT(s.w.runner()->latest()->result.metrics.contour.peak, 0.5);
  checkAll("millimetres");
}

TEST(Window, PolarTabSaysWhenThePathIsNotACircle) {
  Shown s;
  s.w.document()->setModelType(Target{Block::Path, 0}, "line");
  s.settle();
  ASSERT_TRUE(s.w.views()->setView("polar"));
  QTest::qWait(100);
  EXPECT_FALSE(s.w.views()->polar()->data().has_value());
  bool said = false;
  for (int i = 0; i < s.w.views()->polar()->customPlot()->itemCount(); ++i)
    if (auto* t = qobject_cast<QCPItemText*>(s.w.views()->polar()->customPlot()->item(i)))
      if (t->visible() && t->text().startsWith("The path is not a circle")) said = true;
  EXPECT_TRUE(said);
  // No empty ring scale: nothing drawn but the message.
  for (int i = 0; i < s.w.views()->polar()->customPlot()->plottableCount(); ++i)
    EXPECT_FALSE(s.w.views()->polar()->customPlot()->plottable(i)->visible()) << i;
}


// One number format on screen (issue 17.9): every Results row, on a paper
// preset with estimators compared, reads in the readout format -- plain
// decimals with four significant digits, no exponent, no group separator --
// and its quantity carries its unit.
TEST(Window, EveryResultsRowHasTheReadoutFormatAndItsUnit) {
  Shown s(QSize(1600, 1000), "resources/scenarios/papers/seed001_table3_circle_estimators.json");
  const RunOutputPtr out = s.w.runner()->latest();
  ASSERT_TRUE(out);
  const std::vector<MetricRow> rows = metricRows(*out);
  QTableWidget* t = s.w.resultsPanel()->table();
  ASSERT_EQ(t->rowCount(), static_cast<int>(rows.size()));
  ASSERT_GT(rows.size(), 12u);
  const QRegularExpression plain(QString::fromUtf8("^-?[0-9]+(\\.[0-9]+)?$|^-?[0-9]\\.[0-9]{3}×10⁻?[⁰¹²³⁴⁵⁶⁷⁸⁹]+$|^–$"));
  // Unit of each kind of row, by its metrics key: errors in µm, ISE in mm², the
  // path's length in mm (docs/gui.md "Units").
  struct Rule {
    const char* keyEnd;
    const char* unit;
  };
  const Rule rules[] = {{"_mm2", "mm²"}, {"length_mm", "mm"}, {"_mm", "µm"}, {"_s", "s"}, {".rms", "u"}, {"samples", ""}};
  for (int r = 0; r < t->rowCount(); ++r) {
    const MetricRow& row = rows[static_cast<std::size_t>(r)];
    const QString label = t->item(r, 0)->text();
    bool ruled = false;
    for (const Rule& rule : rules) {
      if (!QString::fromStdString(row.key).endsWith(rule.keyEnd)) continue;
      ruled = true;
      if (*rule.unit) {
        EXPECT_TRUE(label.endsWith(QString::fromUtf8(" [") + QString::fromUtf8(rule.unit) + "]"))
            << row.key << ": " << label.toStdString();
      } else {
        EXPECT_FALSE(label.contains('[')) << label.toStdString();
      }
      break;
    }
    EXPECT_TRUE(ruled) << "no unit rule for " << row.key;
    for (int c = 1; c < 4; ++c) {
      if (t->isColumnHidden(c) || !t->item(r, c) || t->item(r, c)->text().isEmpty()) continue;
      const QString v = t->item(r, c)->text();
      EXPECT_TRUE(plain.match(v).hasMatch()) << row.key << " column " << c << ": " << v.toStdString();
      EXPECT_FALSE(v.contains('e') || v.contains(',')) << v.toStdString();
    }
    // Ours is the metric in the row's unit, in that format.
    const Json* m = io::metricAt(out->metrics, row.key);
    if (m && m->is_number()) {
      EXPECT_EQ(t->item(r, 1)->text(), formatReadout(m->get<double>() * row.scale)) << row.key;
    }
  }
}
