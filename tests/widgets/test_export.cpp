// Exports: every plot as valid PNG, PDF and SVG; metrics and traces as the CLI
// writes them.
#include <gtest/gtest.h>

#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QSet>
#include <QSvgRenderer>
#include <QTest>

#include <qcustomplot.h>

#include <sstream>

#include "document/scenario_document.h"
#include "draw/draw_model.h"
#include "draw/draw_tool.h"
#include "export/image_export_dialog.h"
#include "export/result_export.h"
#include "plots/plot_widget.h"
#include "plots/xy_plot.h"
#include "runner/sim_runner.h"
#include "widget_test_util.h"
#include "window/central_views.h"
#include "window/main_window.h"

using namespace cl;
using namespace cl::gui;

namespace {

using test::readAll;

int distinctColours(const QImage& img) {
  QSet<QRgb> c;
  for (int y = 0; y < img.height(); y += 3)
    for (int x = 0; x < img.width(); x += 3) c.insert(img.pixel(x, y));
  return static_cast<int>(c.size());
}

struct Loaded {
  MainWindow w{WindowOptions{false}};
  Loaded(const char* scenario = "resources/scenarios/default.json") {
    w.show();
    EXPECT_TRUE(w.openScenario(QString::fromStdString(test::sourceFile(scenario))));
    EXPECT_TRUE(test::waitUntil([&] { return w.runner()->latest() && !w.runner()->busy(); }));
  }
};

}  // namespace

TEST(Export, EveryPlotWritesValidPngPdfAndSvg) {
  Loaded l;
  const QString dir = test::tempDir();
  for (PlotWidget* p : l.w.views()->plots()) {
    const std::string name = p->title().toStdString();
    ImageExport png{ImageFormat::Png, 600, 400, 192};
    const QString fp = plotFileName(dir + "/plot", p->title(), true, ImageFormat::Png);
    QString err;
    ASSERT_TRUE(p->exportTo(fp, png, &err)) << name << ": " << err.toStdString();
    const QImage img(fp);
    ASSERT_FALSE(img.isNull()) << name;
    // The size asked for is the file's size in pixels; 192 dpi draws text and
    // lines twice as large on it, it does not double the image (issue 17).
    EXPECT_EQ(img.size(), QSize(600, 400)) << name;
    EXPECT_GT(distinctColours(img), 8) << name;        // axes, labels and data, not a blank page
    EXPECT_NEAR(img.dotsPerMeterX(), 192 / 0.0254, 2) << name;

    const QString fpdf = plotFileName(dir + "/plot", p->title(), true, ImageFormat::Pdf);
    ASSERT_TRUE(p->exportTo(fpdf, {ImageFormat::Pdf, 600, 400, 96}, &err)) << name;
    const QByteArray pdf = readAll(fpdf);
    EXPECT_TRUE(pdf.startsWith("%PDF-")) << name;
    EXPECT_TRUE(pdf.trimmed().endsWith("%%EOF")) << name;

    const QString fsvg = plotFileName(dir + "/plot", p->title(), true, ImageFormat::Svg);
    ASSERT_TRUE(p->exportTo(fsvg, {ImageFormat::Svg, 600, 400, 96}, &err)) << name;
    QSvgRenderer svg(fsvg);
    EXPECT_TRUE(svg.isValid()) << name;
    EXPECT_EQ(svg.viewBox(), QRect(0, 0, 600, 400)) << name;
    // Vector drawing, not an embedded picture: the curves are polylines or paths
    // and the labels are text elements.
    const QByteArray svgText = readAll(fsvg);
    EXPECT_TRUE(svgText.contains("<polyline") || svgText.contains("<path")) << name;
    EXPECT_TRUE(svgText.contains("<text")) << name;
    EXPECT_FALSE(svgText.contains("<image")) << name;
  }
}

TEST(Export, APngOf1200x800PixelsIsExactlyThatAtAnyResolution) {
  Loaded l;
  const QString dir = test::tempDir();
  for (int dpi : {96, 144, 150, 192, 300}) {
    const QString f = dir + QString("/xy-%1.png").arg(dpi);
    QString err;
    ASSERT_TRUE(l.w.views()->xy()->exportTo(f, {ImageFormat::Png, 1200, 800, dpi}, &err)) << err.toStdString();
    const QImage img(f);
    EXPECT_EQ(img.size(), QSize(1200, 800)) << dpi << " dpi";
    EXPECT_NEAR(img.dotsPerMeterX(), dpi / 0.0254, 2) << dpi << " dpi";
    EXPECT_GT(distinctColours(img), 8) << dpi << " dpi";
  }
  // The same plot at 96 and 192 dpi: the higher resolution draws larger text,
  // so fewer pixels stay white... and the image is not simply the same.
  EXPECT_NE(QImage(dir + "/xy-96.png"), QImage(dir + "/xy-192.png"));
}

// Exports show data only: no crosshair, no readout, no control points of a
// drawing; and the readout leaves with the mouse and with a new scenario.
TEST(Export, ExportsShowDataOnlyAndTheReadoutDoesNotOutstayTheMouse) {
  Loaded l;
  XyPlot* xy = l.w.views()->xy();
  QTest::qWait(100);
  const QImage clean = xy->renderImage(QSize(500, 400));
  const QString dir = test::tempDir();
  QString err;
  ASSERT_TRUE(xy->exportTo(dir + "/clean.svg", {ImageFormat::Svg, 500, 400, 96}, &err));
  QCustomPlot* cp = xy->customPlot();
  auto hover = [&] {
    const QPointF at = cp->axisRect()->center();
    QMouseEvent move(QEvent::MouseMove, at, cp->mapToGlobal(at), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QCoreApplication::sendEvent(cp, &move);
  };
  hover();
  ASSERT_TRUE(xy->crosshairVisible());
  // Screen helpers on: the crosshair, and a drawing's control points (draw mode
  // on, two points: not yet the path).
  l.w.drawTool()->setActive(true);
  l.w.drawModel()->startNew();
  l.w.drawTool()->press({1, 1}, Qt::LeftButton);
  l.w.drawTool()->release();
  // The same view as the clean picture (drawing freezes the view; fit it again).
  xy->fitView();
  QTest::qWait(100);
  hover();
  ASSERT_TRUE(xy->crosshairVisible());
  EXPECT_EQ(xy->renderImage(QSize(500, 400)), clean);
  ASSERT_TRUE(xy->exportTo(dir + "/helpers.svg", {ImageFormat::Svg, 500, 400, 96}, &err));
  EXPECT_EQ(readAll(dir + "/helpers.svg"), readAll(dir + "/clean.svg"));
  EXPECT_FALSE(readAll(dir + "/helpers.svg").contains("x = "));
  // The control points are for the drawing mode only: off, they are gone from
  // the screen too.
  l.w.drawTool()->setActive(false);
  // The mouse leaves: the readout goes.
  hover();
  ASSERT_TRUE(xy->crosshairVisible());
  QEvent leave(QEvent::Leave);
  QCoreApplication::sendEvent(cp, &leave);
  EXPECT_FALSE(xy->crosshairVisible());
  // Another scenario loads: the readout of the old one goes.
  hover();
  ASSERT_TRUE(xy->crosshairVisible());
  ASSERT_TRUE(l.w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/seed001_table2_pid.json"))));
  ASSERT_TRUE(test::waitUntil([&] { return !l.w.runner()->busy() && l.w.runner()->latest()->scenario.name == l.w.document()->scenario().name; }));
  QTest::qWait(100);
  EXPECT_FALSE(xy->crosshairVisible());
  for (PlotWidget* p : l.w.views()->plots()) EXPECT_FALSE(p->crosshairVisible()) << p->title().toStdString();
}

TEST(Export, AllPlotsGoToOneFileEach) {
  Loaded l;
  const QString dir = test::tempDir();
  ImageExportRequest r;
  r.all = true;
  r.image = {ImageFormat::Png, 400, 300, 96};
  r.file = dir + "/run.png";
  QString err;
  const QStringList files = exportPlots(l.w.views()->plots(), l.w.views()->currentPlot(), r, &err);
  ASSERT_EQ(files.size(), static_cast<int>(l.w.views()->plots().size())) << err.toStdString();
  EXPECT_TRUE(files.contains(dir + "/run-xy-path.png"));
  EXPECT_TRUE(files.contains(dir + "/run-polar-ballbar.png"));
  for (const QString& f : files) EXPECT_FALSE(QImage(f).isNull()) << f.toStdString();
}

TEST(Export, BadSizesAreRefused) {
  Loaded l;
  QString err;
  EXPECT_FALSE(l.w.views()->xy()->exportTo(test::tempDir() + "/x.png", {ImageFormat::Png, 5, 400, 96}, &err));
  EXPECT_EQ(err, "image size 5 x 400 is outside 16 ... 20000 pixels");
}

TEST(Export, MetricsAndTraceFiles) {
  Loaded l("resources/scenarios/seed001_table2_pid.json");
  const RunOutput& out = *l.w.runner()->latest();
  const QString dir = test::tempDir();
  QString err;
  ASSERT_TRUE(exportMetrics(out, dir + "/m.json", &err));
  EXPECT_EQ(Json::parse(readAll(dir + "/m.json").toStdString()), out.metrics);
  ASSERT_TRUE(exportMetrics(out, dir + "/m.csv", &err));
  const QString csv = QString::fromUtf8(readAll(dir + "/m.csv"));
  EXPECT_TRUE(csv.startsWith("key,quantity,value\n")) << csv.toStdString();
  const double peak = out.metrics["contour_error"]["peak_mm"].get<double>();
  char line[128];
  std::snprintf(line, sizeof line, "contour_error.peak_mm,Contour error peak,%.10g\n", peak);
  EXPECT_TRUE(csv.contains(line)) << csv.toStdString();
  ASSERT_TRUE(exportMetrics(out, dir + "/m.md", &err));
  const QString md = QString::fromUtf8(readAll(dir + "/m.md"));
  EXPECT_TRUE(md.contains("| Contour error peak | ")) << md.toStdString();
  ASSERT_TRUE(exportTrace(out, dir + "/trace.csv", &err));
  const QStringList rows = QString::fromUtf8(readAll(dir + "/trace.csv")).split('\n', Qt::SkipEmptyParts);
  ASSERT_EQ(rows.size(), static_cast<int>(out.result.trace.size()) + 1);
  EXPECT_TRUE(rows[0].startsWith("t,xr,yr,zr,x,y,z,ex,ey,ez,ux,uy,uz,eps_real,eps_real_signed"));
  EXPECT_FALSE(exportTrace(out, "/nonexistent-dir/trace.csv", &err));
  EXPECT_TRUE(err.startsWith("cannot write /nonexistent-dir/trace.csv")) << err.toStdString();
}

TEST(Export, DialogKeepsTheRequestAndDrawsAtItsSizeHint) {
  ImageExportDialog dlg("XY path", "/tmp/plot.png");
  ImageExportRequest r;
  r.all = true;
  r.image = {ImageFormat::Svg, 1600, 900, 150};
  r.file = "/tmp/figures/run.svg";
  dlg.setRequest(r);
  const ImageExportRequest back = dlg.request();
  EXPECT_TRUE(back.all);
  EXPECT_EQ(back.image.format, ImageFormat::Svg);
  EXPECT_EQ(back.image.width, 1600);
  EXPECT_EQ(back.image.height, 900);
  EXPECT_EQ(back.image.dpi, 150);
  EXPECT_EQ(back.file, r.file);
  dlg.show();
  const QImage img = dlg.grab().toImage();
  EXPECT_GE(img.width(), dlg.sizeHint().width());
  EXPECT_GT(distinctColours(img), 8);
  // For looking at the dialog: CONTOURLAB_SHOT_DIR=/tmp/shots test_widgets
  const QString dir = qEnvironmentVariable("CONTOURLAB_SHOT_DIR");
  if (!dir.isEmpty()) img.save(dir + "/export_dialog.png");
}
