// Captures in the GUI (issue 12 item 5): a recording opened (menu, drop) is shown
// like a run with the metrics `contourlab-cli analyse` writes; the scenario's
// simulated run is laid over it with the residual; a bad recording gives the
// core's located message; Identify recovers the plant off the GUI thread, can be
// cancelled, and its Apply is one undo step.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QMimeData>
#include <QPushButton>
#include <QSpinBox>
#include <QComboBox>
#include <QSignalSpy>
#include <QTest>
#include <QTableWidget>
#include <QUndoStack>
#include <QTimer>
#include <QUrl>

#include <cmath>
#include <cstdio>
#include <string>

#include "capture/analyse.h"
#include "capture/capture_session.h"
#include "capture/identify_dialog.h"
#include "document/scenario_document.h"
#include "export/report_pdf.h"
#include "export/result_export.h"
#include "plots/polar_plot.h"
#include "plots/series_plot.h"
#include "plots/xy_plot.h"
#include "runner/sim_runner.h"
#include "widget_test_util.h"
#include "window/central_views.h"
#include "window/main_window.h"
#include "window/run_status.h"

using namespace cl;
using namespace cl::gui;

namespace {

QString src(const char* rel) { return QString::fromStdString(test::sourceFile(rel)); }

void writeFile(const QString& file, const QByteArray& text) {
  QFile f(file);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(text);
}

// Seed 001 Table 2's type-1 axes, no friction: a noise-free recording of known plants.
const char* kScenario = R"({"name": "known plants", "sampling_time_s": 0.001,
  "path": {"type": "circle", "center": [0, 0], "radius": 10, "start_deg": 0, "ccw": true, "turns": 1},
  "feed": {"rate_mm_s": 62, "profile": "constant"}, "settle_time_s": 0.2,
  "axes": {"x": {"plant": {"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10.0},
                 "controller": {"type": "pid", "kp": 5, "ki": 0, "kd": 0.1}},
           "y": {"plant": {"type": "type1", "time_constant_s": 0.065, "gain_per_s": 11.5},
                 "controller": {"type": "pid", "kp": 5, "ki": 0, "kd": 0.1}}},
  "compare_estimators": ["tangent", "circle"]})";

// With the machine's controllers (the identified scenario re-simulates with them).
const char* kCaptureOfTrace = R"({"name": "recorded circle",
  "capture": {"file": "trace.csv", "format": "trace"},
  "path": {"type": "circle", "center": [0, 0], "radius": 10, "start_deg": 0, "ccw": true, "turns": 1},
  "axes": {"x": {"controller": {"type": "pid", "kp": 5, "ki": 0, "kd": 0.1}},
           "y": {"controller": {"type": "pid", "kp": 5, "ki": 0, "kd": 0.1}}},
  "compare_estimators": ["tangent", "circle"]})";

bool waitForRun(MainWindow& w) {
  return test::waitUntil([&]() { return w.runner()->latest() && !w.runner()->busy(); });
}

bool waitForCapture(MainWindow& /*w*/, QSignalSpy& shown, QSignalSpy& failed) {
  return test::waitUntil([&]() { return shown.count() + failed.count() > 0; }) && shown.count() == 1;
}

// The scenario opened and simulated, its trace written by the GUI's own export
// (the writer `run` uses) and described as a capture beside it.
struct Recorded {
  QString dir, scenario, capture;
};
Recorded recordKnownPlants(MainWindow& w) {
  Recorded r;
  r.dir = test::tempDir();
  r.scenario = r.dir + "/known.json";
  r.capture = r.dir + "/capture.json";
  writeFile(r.scenario, kScenario);
  EXPECT_TRUE(w.openScenario(r.scenario));
  EXPECT_TRUE(waitForRun(w));
  QString err;
  EXPECT_TRUE(exportTrace(*w.runner()->latest(), r.dir + "/trace.csv", &err)) << err.toStdString();
  writeFile(r.capture, kCaptureOfTrace);
  return r;
}

double plantValue(const MainWindow& w, int axis, const char* key) {
  return w.document()->scenario().axes[static_cast<std::size_t>(axis)].plant.values.get(key);
}

}  // namespace

// A simulated run's trace opened as a capture shows the run's metrics (SPEC
// section 10: to 1e-9 mm), exactly the metrics.json `analyse` writes, and the
// scenario's own run overlaid on it leaves a residual at the trace's rounding.
TEST(CaptureGui, RecordedRunShowsTheRunsMetricsAndAZeroResidual) {
  MainWindow w(WindowOptions{false});
  const Recorded r = recordKnownPlants(w);
  const RunOutputPtr run = w.runner()->latest();
  QSignalSpy shown(&w, &MainWindow::captureShown), failed(&w, &MainWindow::captureFailed);
  ASSERT_TRUE(w.openCapture(r.capture));
  ASSERT_TRUE(waitForCapture(w, shown, failed)) << (failed.count() ? failed[0][0].toString().toStdString() : "");

  const RunOutputPtr cap = w.shownResult();
  ASSERT_NE(cap, run);
  ASSERT_EQ(cap, w.captureSession()->shown()->output);
  // The CLI's analyse: the same core calls on the same file, metrics.json equal.
  const capture::LoadedCapture lc = capture::readCaptureFile(r.capture.toStdString());
  const capture::Analysis an = capture::analyseCapture(lc);
  EXPECT_EQ(cap->metrics, capture::analysisMetricsJson(an, lc));
  EXPECT_EQ(cap->metrics.value("source", std::string()), "capture");
  // ... and the simulated run's own figures to 1e-9 mm.
  const Metrics& m = cap->result.metrics;
  const Metrics& s = run->result.metrics;
  EXPECT_EQ(m.samples, s.samples);
  EXPECT_NEAR(m.contour.peak, s.contour.peak, 1e-9);
  EXPECT_NEAR(m.contour.mean, s.contour.mean, 1e-9);
  EXPECT_NEAR(m.contour.rms, s.contour.rms, 1e-9);
  EXPECT_GT(m.contour.peak, 1e-3);  // a real error, not a trivially equal zero

  // The title and status say a capture is shown: name, samples, duration.
  EXPECT_TRUE(w.windowTitle().startsWith("capture recorded circle (")) << w.windowTitle().toStdString();
  EXPECT_TRUE(w.windowTitle().contains(QString("%1 samples").arg(cap->result.trace.size())));
  // Every view shows the capture (the result is the one the plots hold).
  w.views()->setView("time");
  ContourErrorPlot* ce = w.views()->contour();
  ASSERT_GE(ce->series().size(), 3u);
  EXPECT_EQ(ce->series()[0].name, "measured ε (exact, signed)");
  EXPECT_EQ(ce->series()[0].style, Qt::SolidLine);
  EXPECT_EQ(ce->series()[1].name, "simulated ε (exact, signed)");
  EXPECT_EQ(ce->series()[1].style, Qt::DashLine);
  EXPECT_EQ(ce->series()[1].color, ce->series()[0].color);
  EXPECT_EQ(ce->series()[2].name, "residual (meas. − sim.)");
  EXPECT_TRUE(w.views()->xy()->hasSimulatedOverlay());
  w.views()->polar()->replotNow();
  EXPECT_EQ(w.views()->polar()->directionCurves(), 1);
  EXPECT_EQ(w.views()->polar()->simulatedCurves(), 1);
  const OverlayPtr ov = w.captureSession()->overlay();
  ASSERT_TRUE(ov);
  EXPECT_EQ(ov->overlapSamples, cap->result.trace.size());
  // trace.csv holds 10 significant digits: the residual is that rounding only.
  EXPECT_LT(ov->residualPeak, 1e-8);
  EXPECT_EQ(ov->residual.size(), cap->result.trace.size());

  // The toggle hides the overlay; the plots keep the capture.
  w.captureSession()->setOverlayVisible(false);
  EXPECT_FALSE(w.views()->overlay());
  EXPECT_EQ(w.views()->contour()->series()[0].name, "real (exact, signed)");
  EXPECT_FALSE(w.views()->xy()->hasSimulatedOverlay());
  w.views()->polar()->replotNow();
  EXPECT_EQ(w.views()->polar()->simulatedCurves(), 0);
  w.captureSession()->setOverlayVisible(true);
  EXPECT_TRUE(w.views()->overlay());

  // An edit of the scenario re-runs it: the overlay follows, the capture stays.
  w.document()->setNumber(Target{Block::AxisController, 0}, "kp", 7.0);
  ASSERT_TRUE(test::waitUntil([&]() { return w.runner()->latest() != run && !w.runner()->busy(); }));
  EXPECT_EQ(w.shownResult(), cap);
  ASSERT_TRUE(w.captureSession()->overlay());
  EXPECT_GT(w.captureSession()->overlay()->residualPeak, 1e-5);  // the edited run differs from the recording

  // The report and the exports work on the capture.
  // CONTOURLAB_REPORT_OUT=FILE.pdf keeps the report to look at.
  const QString pdf = qEnvironmentVariableIsSet("CONTOURLAB_REPORT_OUT") ? qEnvironmentVariable("CONTOURLAB_REPORT_OUT")
                                                                         : r.dir + "/report.pdf";
  QString err;
  ASSERT_TRUE(w.exportReport(pdf, &err)) << err.toStdString();
  EXPECT_GT(QFileInfo(pdf).size(), 1000);
  const Report rep = runReport(*cap, w.views()->reportPlots(), "capture");
  ASSERT_GE(rep.paragraphs.size(), 1);
  EXPECT_TRUE(rep.paragraphs.contains(
      QString("Measured: trace.csv, 2 axes, %1 samples, nominal period 1 ms, 1.214 s.").arg(cap->result.trace.size())))
      << rep.paragraphs.join(" | ").toStdString();

  // Closing the capture brings back the simulated run.
  w.closeCapture();
  EXPECT_EQ(w.shownResult(), w.runner()->latest());
  EXPECT_FALSE(w.views()->overlay());
  EXPECT_FALSE(w.windowTitle().startsWith("capture"));
}

// Bad input: the core's located message, on the status line, no crash, and the
// plots keep what they showed.
TEST(CaptureGui, BadRecordingGivesTheLocatedMessage) {
  MainWindow w(WindowOptions{false});
  ASSERT_TRUE(w.openScenario(src("resources/captures/circle_scenario.json")));
  ASSERT_TRUE(waitForRun(w));
  const RunOutputPtr before = w.shownResult();
  const QString dir = test::tempDir();
  writeFile(dir + "/bad.csv", "t,xr,yr,x,y\n0,10,0,10,0\n0.001,10,0.06,nan,0\n0.002,9.9,0.12,9.9,0.1\n");
  writeFile(dir + "/bad.json", R"({"name": "bad", "capture": {"file": "bad.csv"}})");
  QSignalSpy shown(&w, &MainWindow::captureShown), failed(&w, &MainWindow::captureFailed);
  ASSERT_TRUE(w.openCapture(dir + "/bad.json"));
  ASSERT_TRUE(test::waitUntil([&]() { return failed.count() > 0; }));
  EXPECT_EQ(shown.count(), 0);
  const QString msg = failed[0][0].toString();
  EXPECT_TRUE(msg.startsWith("error: " + dir + "/bad.csv:3:")) << msg.toStdString();
  EXPECT_TRUE(w.runStatus()->isError());
  EXPECT_EQ(w.runStatus()->message(), msg);
  EXPECT_EQ(w.shownResult(), before);
  EXPECT_FALSE(w.captureSession()->shown());

  // A syntax error in the capture JSON is located in it.
  writeFile(dir + "/broken.json", "{\"name\": \"x\",\n \"capture\": {\"file\": }}\n");
  ASSERT_TRUE(w.openCapture(dir + "/broken.json"));
  ASSERT_TRUE(test::waitUntil([&]() { return failed.count() > 1; }));
  EXPECT_TRUE(failed[1][0].toString().startsWith("error: " + dir + "/broken.json:2:")) << failed[1][0].toString().toStdString();

  // A raw table whose columns cannot be guessed says a capture JSON is needed.
  writeFile(dir + "/raw.txt", "0 10 10 0 0\n1 9.99 9.99 0.06 0.05\n");
  QString err;
  EXPECT_FALSE(w.openCapture(dir + "/raw.txt", &err));
  EXPECT_TRUE(err.contains("capture JSON")) << err.toStdString();
  EXPECT_EQ(w.shownResult(), before);
}

// A capture JSON or a raw trace.csv dropped on the window opens as a capture.
TEST(CaptureGui, DroppedCaptureFilesOpen) {
  MainWindow w(WindowOptions{false});
  ASSERT_TRUE(w.openScenario(src("resources/captures/circle_scenario.json")));
  ASSERT_TRUE(waitForRun(w));
  QSignalSpy shown(&w, &MainWindow::captureShown), failed(&w, &MainWindow::captureFailed);
  auto drop = [&](const QString& file) {
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(file)});
    QDragEnterEvent enter(QPoint(400, 300), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &enter);
    EXPECT_TRUE(enter.isAccepted()) << file.toStdString();
    QDropEvent ev(QPointF(400, 300), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &ev);
  };
  drop(src("resources/captures/circle_capture.json"));
  ASSERT_TRUE(test::waitUntil([&]() { return shown.count() + failed.count() >= 1; }));
  ASSERT_EQ(shown.count(), 1) << failed[0][0].toString().toStdString();
  EXPECT_EQ(w.captureSession()->shown()->samples(), 1215u);
  EXPECT_FALSE(w.captureSession()->shown()->synthesized);
  // The scenario was not replaced by the drop.
  EXPECT_EQ(w.document()->scenario().axes[0].plant.values.get("coulomb"), 0.2);

  // Our own trace.csv by itself: its columns are known, the path is the
  // polyline through the commanded samples.
  drop(src("resources/captures/circle_trace.csv"));
  ASSERT_TRUE(test::waitUntil([&]() { return shown.count() + failed.count() >= 2; }));
  ASSERT_EQ(shown.count(), 2) << (failed.count() ? failed[0][0].toString().toStdString() : "");
  EXPECT_TRUE(w.captureSession()->shown()->synthesized);
  EXPECT_EQ(w.captureSession()->shown()->name(), "circle_trace.csv");
  // The commanded polyline lies within the chord error of the circle (sagitta
  // (62 µm)^2 / 8R = 0.05 µm): the error matches that against the circle itself.
  const capture::LoadedCapture lc = capture::readCaptureFile(test::sourceFile("resources/captures/circle_trace.json"));
  const double circlePeak = capture::analyseCapture(lc).result.metrics.contour.peak;
  EXPECT_GT(circlePeak, 0.1);
  EXPECT_NEAR(w.shownResult()->result.metrics.contour.peak, circlePeak, 1e-4);
}

// A halscope log opens by itself: its joint.N.motor-pos-cmd / -fb channels are
// the commanded and actual X and Y, its sampling period the time base.
TEST(CaptureGui, HalscopeLogOpensWithItsChannelNames) {
  const QString dir = test::tempDir();
  QByteArray text = "# Sampling period is 1000000 ns\n"
                    "joint.1.motor-pos-fb;joint.0.motor-pos-cmd;spindle.0.speed-out;joint.0.motor-pos-fb;"
                    "joint.1.motor-pos-cmd\n";
  for (int k = 0; k < 500; ++k) {
    const double a = k * 0.003, b = (k - 20) * 0.003;  // 20 samples of lag on a 10 mm circle
    const double bb = std::max(b, 0.0);
    text += QString::asprintf("%.14f;%.14f;%.14f;%.14f;%.14f\n", 10.005 * std::sin(bb), 10 * std::cos(a), 1000.0,
                              10.005 * std::cos(bb), 10 * std::sin(a))
                .toUtf8();
  }
  writeFile(dir + "/scope.txt", text);
  EXPECT_EQ(captureKind(dir + "/scope.txt"), CaptureKind::Halscope);
  MainWindow w(WindowOptions{false});
  QSignalSpy shown(&w, &MainWindow::captureShown), failed(&w, &MainWindow::captureFailed);
  ASSERT_TRUE(w.openAnyFile(dir + "/scope.txt"));
  ASSERT_TRUE(waitForCapture(w, shown, failed)) << (failed.count() ? failed[0][0].toString().toStdString() : "");
  const ShownCapturePtr c = w.captureSession()->shown();
  EXPECT_EQ(c->samples(), 500u);
  EXPECT_NEAR(c->durationS(), 0.499, 1e-12);
  EXPECT_NEAR(c->capture->data.ref[0][1], 10 * std::cos(0.003), 1e-13);  // %.14f as halscope prints
  EXPECT_NEAR(c->capture->data.pos[1][30], 10.005 * std::sin(0.03), 1e-13);
}

// Identify on a noise-free recording of known plants recovers them; Apply to
// Machine writes them into the document as ONE undo step, and undo restores.
TEST(CaptureGui, IdentifyRecoversThePlantAndApplyIsOneUndoStep) {
  MainWindow w(WindowOptions{false});
  const Recorded r = recordKnownPlants(w);
  QSignalSpy shown(&w, &MainWindow::captureShown), failed(&w, &MainWindow::captureFailed);
  ASSERT_TRUE(w.openCapture(r.capture));
  ASSERT_TRUE(waitForCapture(w, shown, failed));
  // The document's plants edited away from the truth (two edits, two steps).
  w.document()->edit("detune", [](Scenario& s) {
    s.axes[0].plant.values.set("time_constant_s", 0.1);
    s.axes[1].plant.values.set("gain_per_s", 20.0);
  });
  const int steps = w.document()->undoStack()->count();

  IdentifyDialog* dlg = w.showIdentify();
  ASSERT_NE(dlg, nullptr);
  dlg->familyBox()->setCurrentIndex(dlg->familyBox()->findData("type1"));
  QSignalSpy done(dlg, &IdentifyDialog::finished);
  dlg->start();
  EXPECT_TRUE(dlg->busy());
  ASSERT_TRUE(test::waitUntil([&]() { return done.count() > 0; }, 60000));
  ASSERT_TRUE(done[0][0].toBool()) << dlg->statusText().toStdString();
  const capture::Identification* id = dlg->result();
  ASSERT_NE(id, nullptr);
  ASSERT_EQ(id->axes.size(), 2u);
  EXPECT_TRUE(id->converged());
  const double truth[2][2] = {{0.045, 10.0}, {0.065, 11.5}};
  for (int a = 0; a < 2; ++a) {
    ASSERT_EQ(id->axes[a].keys[0], "time_constant_s");
    ASSERT_EQ(id->axes[a].keys[1], "gain_per_s");
    EXPECT_NEAR(id->axes[a].params[0] / truth[a][0], 1.0, 1e-6) << "tau " << a;
    EXPECT_NEAR(id->axes[a].params[1] / truth[a][1], 1.0, 1e-6) << "K " << a;
  }
  // The table shows every parameter with its standard error and the NRMSE.
  EXPECT_EQ(dlg->table()->rowCount(), 4);
  EXPECT_FALSE(dlg->table()->item(0, 3)->text().isEmpty());
  EXPECT_TRUE(dlg->applyButton()->isEnabled());

  if (qEnvironmentVariableIsSet("CONTOURLAB_SHOTS"))
    dlg->grab().save(qEnvironmentVariable("CONTOURLAB_SHOTS") + "/identify_dialog.png");
  dlg->applyButton()->click();
  EXPECT_EQ(w.document()->undoStack()->count(), steps + 1);
  EXPECT_EQ(plantValue(w, 0, "time_constant_s"), id->axes[0].params[0]);
  EXPECT_EQ(plantValue(w, 0, "gain_per_s"), id->axes[0].params[1]);
  EXPECT_EQ(plantValue(w, 1, "gain_per_s"), id->axes[1].params[1]);
  EXPECT_TRUE(w.document()->undoStack()->undoText().startsWith("Apply identified type1 plants (X, Y)"))
      << w.document()->undoStack()->undoText().toStdString();
  w.document()->undoStack()->undo();
  EXPECT_EQ(plantValue(w, 0, "time_constant_s"), 0.1);
  EXPECT_EQ(plantValue(w, 1, "gain_per_s"), 20.0);
  EXPECT_EQ(plantValue(w, 0, "gain_per_s"), 10.0);

  // Open as scenario: identified.json becomes the document (the unsaved edits
  // are asked about first), and its run overlays the capture closely.
  QStringList asked;
  w.ask = [&asked](const QString& title, const QString&, QMessageBox::StandardButtons) {
    asked << title;
    return QMessageBox::Discard;
  };
  const RunOutputPtr before = w.runner()->latest();
  ASSERT_TRUE(dlg->openButton()->isEnabled());
  dlg->openButton()->click();
  EXPECT_EQ(asked.size(), 1);
  EXPECT_EQ(w.document()->scenario().name, "identified from recorded circle");
  EXPECT_EQ(plantValue(w, 1, "time_constant_s"), id->axes[1].params[0]);
  ASSERT_TRUE(test::waitUntil([&]() { return w.runner()->latest() != before && !w.runner()->busy(); }));
  const OverlayPtr ov = w.captureSession()->overlay();
  ASSERT_TRUE(ov);
  EXPECT_EQ(ov->simulated, w.runner()->latest());
  EXPECT_GT(ov->overlapSamples, 1000u);
  // The re-simulation follows the recording to nanometres (the trace's 10
  // digits and the fitted plants' last digits; measured 1.6 nm peak).
  EXPECT_LT(ov->residualPeak, 1e-5);
  std::printf("identified scenario over its capture: residual rms %.3g um, peak %.3g um\n",
              ov->residualRms * 1000, ov->residualPeak * 1000);
}

// The wrong family: a type-1 drive fitted to axes with Coulomb and Stribeck
// friction shows the core's plain verdict; the right family does not.
TEST(CaptureGui, IdentifySaysPlainlyWhenTheFamilyDoesNotFit) {
  MainWindow w(WindowOptions{false});
  const QString dir = test::tempDir();
  QByteArray scen(kScenario);
  scen.replace(R"({"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10.0})",
               R"({"type": "mass_friction", "mass_kg": 0.45, "viscous": 0.01, "coulomb_n": 3, "static_n": 1, "stribeck": 2})");
  scen.replace(R"({"type": "type1", "time_constant_s": 0.065, "gain_per_s": 11.5})",
               R"({"type": "mass_friction", "mass_kg": 0.65, "viscous": 0.01, "coulomb_n": 4, "static_n": 1.5, "stribeck": 2})");
  scen.replace(R"("ki": 0, "kd": 0.1)", R"("ki": 20, "kd": 0.01)");  // seed 000 Table 1
  ASSERT_TRUE(scen.contains("mass_friction"));
  writeFile(dir + "/friction.json", scen);
  ASSERT_TRUE(w.openScenario(dir + "/friction.json"));
  ASSERT_TRUE(waitForRun(w));
  ASSERT_TRUE(exportTrace(*w.runner()->latest(), dir + "/trace.csv"));
  writeFile(dir + "/capture.json", kCaptureOfTrace);
  QSignalSpy shown(&w, &MainWindow::captureShown), failed(&w, &MainWindow::captureFailed);
  ASSERT_TRUE(w.openCapture(dir + "/capture.json"));
  ASSERT_TRUE(waitForCapture(w, shown, failed));
  IdentifyDialog* dlg = w.showIdentify();
  QSignalSpy done(dlg, &IdentifyDialog::finished);
  dlg->familyBox()->setCurrentIndex(dlg->familyBox()->findData("type1"));
  dlg->start();
  ASSERT_TRUE(test::waitUntil([&]() { return done.count() > 0; }, 60000));
  ASSERT_NE(dlg->result(), nullptr);
  EXPECT_GT(dlg->result()->axes[0].nrmse, capture::Identification::kPoorNrmse);
  EXPECT_TRUE(dlg->verdictText().startsWith("X: POOR FIT")) << dlg->verdictText().toStdString();
  EXPECT_TRUE(dlg->verdictText().contains("does not explain the recording"));
  EXPECT_TRUE(dlg->verdictText().contains("try another plant family"));
  if (qEnvironmentVariableIsSet("CONTOURLAB_SHOTS"))
    dlg->grab().save(qEnvironmentVariable("CONTOURLAB_SHOTS") + "/identify_dialog_poor_fit.png");
  dlg->familyBox()->setCurrentIndex(dlg->familyBox()->findData("mass_friction"));
  dlg->start();
  ASSERT_TRUE(test::waitUntil([&]() { return done.count() > 1; }, 60000));
  ASSERT_NE(dlg->result(), nullptr);
  EXPECT_LT(dlg->result()->axes[0].nrmse, 0.01);
  EXPECT_EQ(dlg->verdictText(), QString());
}

// Cancel stops a long fit within a second and leaves nothing to apply.
TEST(CaptureGui, IdentifyCancelStopsWithinASecond) {
  MainWindow w(WindowOptions{false});
  // A long recording (30 turns, 30,000 samples with the drive input) and a slow
  // family with a dead-time search: seconds of fitting, not milliseconds.
  const QString dir = test::tempDir();
  QByteArray scen(kScenario);
  scen.replace("\"turns\": 1", "\"turns\": 30");
  writeFile(dir + "/long.json", scen);
  ASSERT_TRUE(w.openScenario(dir + "/long.json"));
  ASSERT_TRUE(waitForRun(w));
  ASSERT_GT(w.runner()->latest()->result.trace.size(), 29000u);
  ASSERT_TRUE(exportTrace(*w.runner()->latest(), dir + "/trace.csv"));
  QByteArray cap(kCaptureOfTrace);
  cap.replace("\"turns\": 1", "\"turns\": 30");
  writeFile(dir + "/capture.json", cap);
  QSignalSpy shown(&w, &MainWindow::captureShown), failed(&w, &MainWindow::captureFailed);
  ASSERT_TRUE(w.openCapture(dir + "/capture.json"));
  ASSERT_TRUE(waitForCapture(w, shown, failed));
  IdentifyDialog* dlg = w.showIdentify();
  dlg->familyBox()->setCurrentIndex(dlg->familyBox()->findData("mass_friction"));
  dlg->deadTimeBox()->setValue(20);
  QSignalSpy done(dlg, &IdentifyDialog::finished);
  dlg->start();
  ASSERT_TRUE(dlg->busy());
  QTest::qWait(300);  // under way
  ASSERT_EQ(done.count(), 0) << "the fit ended before it could be cancelled: " << dlg->statusText().toStdString();
  QElapsedTimer clock;
  clock.start();
  dlg->cancel();
  ASSERT_TRUE(test::waitUntil([&]() { return done.count() > 0; }, 5000));
  EXPECT_LT(clock.elapsed(), 1000);
  std::printf("identify cancelled after %lld ms\n", static_cast<long long>(clock.elapsed()));
  EXPECT_FALSE(done[0][0].toBool());
  EXPECT_FALSE(dlg->busy());
  EXPECT_EQ(dlg->result(), nullptr);
  EXPECT_FALSE(dlg->applyButton()->isEnabled());
  EXPECT_TRUE(dlg->statusText().startsWith("Cancelled")) << dlg->statusText().toStdString();

  // Closing the capture during a fit cancels it too; nothing of it is shown.
  dlg->start();
  ASSERT_TRUE(dlg->busy());
  w.closeCapture();
  ASSERT_TRUE(test::waitUntil([&]() { return done.count() > 1; }, 5000));
  EXPECT_FALSE(done[1][0].toBool());
  EXPECT_EQ(dlg->result(), nullptr);
  EXPECT_EQ(dlg->table()->rowCount(), 0);
}

// A 10^6-row recording loads off the GUI thread: the event loop keeps turning
// (no gap over 200 ms between 10 ms timer ticks) while it is read and analysed,
// and the plots then show all of it.
TEST(CaptureGui, MillionRowCaptureLoadsWithoutBlockingTheWindow) {
  const QString dir = test::tempDir();
  constexpr int kRows = 1000000;
  const double w0 = 6.2;  // rad/s: 62 mm/s on R = 10 mm
  {
    std::string text = "t,xr,yr,x,y\n";
    text.reserve(static_cast<std::size_t>(kRows) * 48);
    char buf[160];
    for (int k = 0; k < kRows; ++k) {
      const double t = k * 0.001, a = w0 * t, b = w0 * (t - 0.02);
      const int n = std::snprintf(buf, sizeof buf, "%.3f,%.6f,%.6f,%.6f,%.6f\n", t, 10 * std::cos(a),
                                  10 * std::sin(a), 10.01 * std::cos(b), 10.01 * std::sin(b));
      text.append(buf, static_cast<std::size_t>(n));
    }
    writeFile(dir + "/big.csv", QByteArray::fromStdString(text));
  }
  const int turns = static_cast<int>(kRows * 0.001 * w0 / (2 * M_PI)) + 1;
  writeFile(dir + "/big.json",
            QString(R"({"name": "big", "capture": {"file": "big.csv"}, "path": {"type": "circle", "center": [0, 0],
                "radius": 10, "start_deg": 0, "ccw": true, "turns": %1}})")
                .arg(turns)
                .toUtf8());
  MainWindow w(WindowOptions{false});
  w.show();
  QTest::qWait(300);  // the window's first layout and paint are not the capture's
  QSignalSpy shown(&w, &MainWindow::captureShown), failed(&w, &MainWindow::captureFailed);
  QElapsedTimer clock, tick;
  qint64 maxGap = 0, maxGapAll = 0;  // while loading; including the hand-over to the plots
  QTimer beat;
  beat.setInterval(10);
  QObject::connect(&beat, &QTimer::timeout, [&]() {
    const qint64 gap = tick.restart();
    maxGapAll = std::max(maxGapAll, gap);
    if (w.captureSession()->busy()) maxGap = std::max(maxGap, gap);
  });
  clock.start();
  tick.start();
  beat.start();
  ASSERT_TRUE(w.openCapture(dir + "/big.json"));
  ASSERT_TRUE(test::waitUntil([&]() { return shown.count() + failed.count() > 0; }, 60000));
  beat.stop();
  ASSERT_EQ(shown.count(), 1) << (failed.count() ? failed[0][0].toString().toStdString() : "");
  const qint64 loadMs = clock.elapsed();
  const ShownCapturePtr c = w.captureSession()->shown();
  EXPECT_EQ(c->samples(), static_cast<std::size_t>(kRows));
  // The actual position is 10 um outside the circle everywhere: the exact error.
  EXPECT_NEAR(c->output->result.metrics.contour.peak, 0.01, 1e-6);
  EXPECT_NEAR(c->output->result.metrics.contour.mean, 0.01, 1e-6);
  std::printf("10^6-row capture: shown after %lld ms (read %.0f ms, analysed %.0f ms), longest GUI gap %lld ms "
              "while loading, %lld ms with the hand-over to the plots\n",
              static_cast<long long>(loadMs), c->readMs, c->analyseMs, static_cast<long long>(maxGap),
              static_cast<long long>(maxGapAll));
  EXPECT_LT(maxGap, 200);
  // Drawing it stays thinned to the pixel width.
  w.views()->setView("time");
  w.views()->contour()->replotNow();
  EXPECT_LT(w.views()->contour()->plottedPoints(), 20000);
}
