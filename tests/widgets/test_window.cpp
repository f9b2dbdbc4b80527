// The main window: bad files never crash and never replace the document,
// path files become the path, scenarios save and load back, paper numbers
// show beside ours.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <QFile>
#include <QTableWidget>

#include "document/scenario_document.h"
#include "io/scenario_io.h"
#include "panels/results_panel.h"
#include "plots/polar_plot.h"
#include "runner/sim_runner.h"
#include "widget_test_util.h"
#include "window/central_views.h"
#include "window/main_window.h"
#include "window/run_status.h"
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
  EXPECT_EQ(t->item(0, 1)->text(), QString::number(peak * 1000, 'g', 5));
  EXPECT_EQ(t->item(0, 2)->text(), "500");
  EXPECT_EQ(t->item(0, 3)->text(), QString::number(peak / 0.5, 'f', 3));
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
