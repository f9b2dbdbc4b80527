// Tools > Compare: a 2 estimators x 2 controllers matrix gives the baseline and
// two controller rows whose numbers are those of separate single runs; the
// button's count is the number of runs made; table exports (µm, as on screen);
// report.
#include <gtest/gtest.h>

#include <QFile>
#include <QLabel>
#include <QPixmap>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>

#include "compare/compare_dialog.h"
#include "control/contour_controller.h"
#include "estimate/contour_estimator.h"
#include "io/results_io.h"
#include "sim/simulation.h"
#include "util/number_format.h"
#include "widget_test_util.h"

using namespace cl;
using namespace cl::gui;

namespace {

ParamValues defaultsOf(const std::vector<const ModelDesc*>& t, const std::string& type) {
  const ModelDesc* d = findModel(t, type);
  return d ? defaultValues(*d) : ParamValues{};
}

}  // namespace

TEST(Compare, TwoByTwoMatrixEqualsSeparateSingleRuns) {
  const io::LoadedScenario base = test::defaultScenario();
  ASSERT_GE(estimatorDescs().size(), 2u);
  const std::string e1 = estimatorDescs()[0]->type, e2 = estimatorDescs()[1]->type;
  std::string ctl;
  for (const ModelDesc* d : contourControllerDescs())
    if (d->type != "none" && ctl.empty()) ctl = d->type;
  ASSERT_FALSE(ctl.empty());

  CompareDialog dlg(base.scenario, base.path);
  dlg.setSelection({QString::fromStdString(e1), QString::fromStdString(e2)}, {"none", QString::fromStdString(ctl)});
  // Without a contour controller nothing uses the estimate: one baseline row, not
  // one copy of it per estimator; the two skipped ones are named.
  EXPECT_EQ(dlg.runButton()->text(), "&Run 3 runs");
  if (qEnvironmentVariableIsSet("CONTOURLAB_SHOTS")) {
    dlg.show();
    dlg.grab().save(qEnvironmentVariable("CONTOURLAB_SHOTS") + "/compare_before_run.png");
  }
  EXPECT_EQ(dlg.progressBar()->text(), "Not started: 3 runs");
  EXPECT_TRUE(dlg.statusLabel()->text().contains("without a contour controller")) << dlg.statusLabel()->text().toStdString();
  QSignalSpy done(&dlg, &CompareDialog::finished);
  dlg.run();
  ASSERT_TRUE(dlg.busy());
  ASSERT_TRUE(test::waitUntil([&] { return done.count() == 1; }, 60000));
  ASSERT_TRUE(done.at(0).at(0).toBool()) << dlg.statusLabel()->text().toStdString();
  const CompareResult* r = dlg.result();
  ASSERT_NE(r, nullptr);
  ASSERT_EQ(r->results.size(), 3u);
  ASSERT_EQ(dlg.table()->rowCount(), 3);
  ASSERT_EQ(r->skipped.size(), 2u);

  // The baseline is what each estimator without a controller would have given.
  for (const std::string& e : {e1, e2}) {
    Scenario s = base.scenario;
    s.estimator = e;
    if (e != base.scenario.estimator) s.estimatorParams = defaultsOf(estimatorDescs(), e);
    s.contourController = ModelConfig{"none", {}};
    const SimResult single = simulate(s, *base.path, SimOptions{});
    EXPECT_NEAR(r->results[0].values[0], single.metrics.contour.peak, 1e-9 * single.metrics.contour.peak) << e;
  }
  // Names as in the check boxes, not ids.
  EXPECT_EQ(dlg.table()->item(1, 0)->text(), QString::fromStdString(findModel(estimatorDescs(), e1)->label));
  EXPECT_EQ(dlg.table()->item(1, 1)->text(), QString::fromStdString(findModel(contourControllerDescs(), ctl)->label));

  // Rows: controller (in the order given), then estimator.
  const std::pair<std::string, std::string> order[3] = {{"none", "none"}, {ctl, e1}, {ctl, e2}};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& [c, e] = order[i];
    EXPECT_EQ(r->spec.controllers[r->spec.cases[i].controller].config.type, c);
    EXPECT_EQ(r->spec.cases[i].estimator, e);
    Scenario s = base.scenario;
    s.estimator = e;
    if (e != base.scenario.estimator) s.estimatorParams = defaultsOf(estimatorDescs(), e);
    s.contourController = c == base.scenario.contourController.type
                              ? base.scenario.contourController
                              : ModelConfig{c, c == "none" ? ParamValues{} : defaultsOf(contourControllerDescs(), c)};
    const SimResult single = simulate(s, *base.path, SimOptions{});
    ASSERT_FALSE(r->results[i].unstable) << r->results[i].message;
    // The study reads its numbers from metrics.json (10 significant digits), as a
    // single `run` writes them: equal to those, and to the raw figures to 1e-9.
    const Json m = io::metricsJson(s, single.metrics);
    EXPECT_NEAR(r->results[i].values[0], m["contour_error"]["peak_mm"].get<double>(), 1e-12) << c << " / " << e;
    EXPECT_NEAR(r->results[i].values[2], m["contour_error"]["rms_mm"].get<double>(), 1e-12) << c << " / " << e;
    EXPECT_NEAR(r->results[i].values[3], m["contour_error"]["ise_mm2"].get<double>(), 1e-12) << c << " / " << e;
    EXPECT_NEAR(r->results[i].values[0], single.metrics.contour.peak, 1e-9 * single.metrics.contour.peak);
    EXPECT_EQ(dlg.table()->item(static_cast<int>(i), 2)->text(),
              formatNumber(m["contour_error"]["peak_mm"].get<double>() * 1000, 5));
  }

  const QString dir = test::tempDir();
  QString err;
  ASSERT_TRUE(dlg.exportTo(dir + "/c.csv", &err)) << err.toStdString();
  ASSERT_TRUE(dlg.exportTo(dir + "/c.md", &err)) << err.toStdString();
  ASSERT_TRUE(dlg.exportTo(dir + "/c.pdf", &err)) << err.toStdString();
  if (qEnvironmentVariableIsSet("CONTOURLAB_SHOTS")) {
    dlg.show();
    dlg.grab().save(qEnvironmentVariable("CONTOURLAB_SHOTS") + "/compare_after_run.png");
  }
  // The export has the screen's columns and units: µm, the same digits.
  const QStringList lines = QString::fromUtf8(test::readAll(dir + "/c.csv")).split('\n', Qt::SkipEmptyParts);
  ASSERT_EQ(lines.size(), 4);  // header + 3 rows
  EXPECT_EQ(lines[0], "Estimator,Contour controller,Peak [µm],Mean [µm],RMS [µm],ISE [mm²]");
  const double peakUm = lines[2].split(',')[2].toDouble();
  EXPECT_NEAR(peakUm, r->results[1].values[0] * 1000, 1e-6 * peakUm);
  EXPECT_NEAR(peakUm, dlg.table()->item(1, 2)->text().toDouble(), 1e-4 * peakUm);
  EXPECT_TRUE(QString::fromUtf8(test::readAll(dir + "/c.md")).contains("Peak [µm]"));
  QFile pdf(dir + "/c.pdf");
  ASSERT_TRUE(pdf.open(QIODevice::ReadOnly));
  EXPECT_TRUE(pdf.readAll().startsWith("%PDF-"));
  if (qEnvironmentVariableIsSet("CONTOURLAB_REPORT_OUT")) {
    QFile::remove(qEnvironmentVariable("CONTOURLAB_REPORT_OUT") + ".compare.pdf");
    QFile::copy(dir + "/c.pdf", qEnvironmentVariable("CONTOURLAB_REPORT_OUT") + ".compare.pdf");
    dlg.show();
    dlg.grab().save(qEnvironmentVariable("CONTOURLAB_REPORT_OUT") + ".compare.png");
  }
}

TEST(Compare, ControllerNeedingAnEstimateIsNotRunWithNone) {
  const io::LoadedScenario base = test::defaultScenario();
  std::string ctl;
  for (const ModelDesc* d : contourControllerDescs())
    if (ctl.empty() && d->type != "none" &&
        makeContourController(ModelConfig{d->type, defaultValues(*d)})->needsEstimate())
      ctl = d->type;
  if (ctl.empty()) GTEST_SKIP() << "no contour controller needs an estimate";
  std::vector<std::string> skipped;
  const study::StudySpec spec = buildCompareStudy({base.scenario, base.path, {"none"}, {"none", ctl}}, &skipped);
  ASSERT_EQ(spec.cases.size(), 1u);
  ASSERT_EQ(skipped.size(), 1u);
  EXPECT_EQ(skipped[0],
            findModel(contourControllerDescs(), ctl)->label + " with no estimator: the controller needs an estimate");
}

TEST(Compare, CancelEndsWithoutAResult) {
  io::LoadedScenario base = test::defaultScenario();
  base.scenario.sim.set("iterations", 40);  // long enough to cancel midway
  CompareDialog dlg(base.scenario, base.path);
  QStringList all;
  for (const ModelDesc* d : estimatorDescs()) all << QString::fromStdString(d->type);
  QStringList controllers;
  for (const ModelDesc* d : contourControllerDescs())
    if (d->type != "none" && controllers.isEmpty()) controllers << QString::fromStdString(d->type);
  dlg.setSelection(all, controllers);
  QSignalSpy done(&dlg, &CompareDialog::finished);
  dlg.run();
  dlg.cancel();
  ASSERT_TRUE(test::waitUntil([&] { return done.count() == 1; }, 60000));
  EXPECT_FALSE(done.at(0).at(0).toBool());
  EXPECT_EQ(dlg.result(), nullptr);
  EXPECT_FALSE(dlg.busy());
}

// Issue 17.12: whatever is checked, the button's count is the number of runs the
// comparison makes, and an empty table has the real column names.
TEST(Compare, TheButtonsCountIsTheNumberOfRunsMade) {
  io::LoadedScenario base = test::defaultScenario();
  base.scenario.sim.set("iterations", 1);
  CompareDialog dlg(base.scenario, base.path);
  ASSERT_EQ(dlg.table()->columnCount(), 6);
  EXPECT_EQ(dlg.table()->horizontalHeaderItem(0)->text(), "Estimator");
  EXPECT_EQ(dlg.table()->horizontalHeaderItem(2)->text(), "Peak [µm]");
  QStringList ests{"none"}, ctls{"none"};
  for (const ModelDesc* d : estimatorDescs()) ests << QString::fromStdString(d->type);
  for (const ModelDesc* d : contourControllerDescs())
    if (d->type != "none") ctls << QString::fromStdString(d->type);
  // A few selections: everything, controllers without "none", estimators only "none".
  const std::vector<std::pair<QStringList, QStringList>> cases = {
      {ests.mid(0, 3), ctls.mid(0, 3)}, {ests.mid(1, 2), ctls.mid(1, 2)}, {{"none"}, ctls.mid(0, 3)}};
  for (const auto& [e, c] : cases) {
    dlg.setSelection(e, c);
    const ComparePlan plan = dlg.plan();
    const int n = static_cast<int>(plan.runs.size());
    EXPECT_EQ(dlg.runButton()->text(), n == 0 ? QString("&Run comparison")
                                              : QString("&Run %1 run%2").arg(n).arg(n == 1 ? "" : "s"));
    if (n == 0) continue;
    QSignalSpy done(&dlg, &CompareDialog::finished);
    dlg.run();
    ASSERT_TRUE(test::waitUntil([&] { return done.count() == 1; }, 120000));
    ASSERT_NE(dlg.result(), nullptr) << dlg.statusLabel()->text().toStdString();
    EXPECT_EQ(static_cast<int>(dlg.result()->results.size()), n) << e.join(",").toStdString() << " x "
                                                                 << c.join(",").toStdString();
    EXPECT_EQ(dlg.table()->rowCount(), n);
    EXPECT_EQ(dlg.result()->skipped.size(), plan.skipped.size());
    EXPECT_EQ(dlg.progressBar()->text(), QString("%1 of %1 runs done").arg(n));
  }
}
