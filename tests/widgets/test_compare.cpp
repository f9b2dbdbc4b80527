// Tools > Compare: a 2 estimators x 2 controllers matrix gives 4 rows whose
// numbers are those of separate single runs; table exports; report.
#include <gtest/gtest.h>

#include <QFile>
#include <QLabel>
#include <QPixmap>
#include <QSignalSpy>
#include <QTableWidget>

#include "compare/compare_dialog.h"
#include "control/contour_controller.h"
#include "estimate/contour_estimator.h"
#include "io/results_io.h"
#include "sim/simulation.h"
#include "widget_test_util.h"

using namespace cl;
using namespace cl::gui;

namespace {

ParamValues defaultsOf(const std::vector<const ModelDesc*>& t, const std::string& type) {
  return defaultValues(*findModel(t, type));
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
  QSignalSpy done(&dlg, &CompareDialog::finished);
  dlg.run();
  ASSERT_TRUE(dlg.busy());
  ASSERT_TRUE(test::waitUntil([&] { return done.count() == 1; }, 60000));
  ASSERT_TRUE(done.at(0).at(0).toBool()) << dlg.statusLabel()->text().toStdString();
  const CompareResult* r = dlg.result();
  ASSERT_NE(r, nullptr);
  ASSERT_EQ(r->results.size(), 4u);
  ASSERT_EQ(dlg.table()->rowCount(), 4);

  // Rows: controller (in the order given), then estimator.
  const std::pair<std::string, std::string> order[4] = {{"none", e1}, {"none", e2}, {ctl, e1}, {ctl, e2}};
  for (std::size_t i = 0; i < 4; ++i) {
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
              QString::number(m["contour_error"]["peak_mm"].get<double>() * 1000, 'g', 5));
  }

  const QString dir = test::tempDir();
  QString err;
  ASSERT_TRUE(dlg.exportTo(dir + "/c.csv", &err)) << err.toStdString();
  ASSERT_TRUE(dlg.exportTo(dir + "/c.md", &err)) << err.toStdString();
  ASSERT_TRUE(dlg.exportTo(dir + "/c.pdf", &err)) << err.toStdString();
  QFile csv(dir + "/c.csv");
  ASSERT_TRUE(csv.open(QIODevice::ReadOnly));
  EXPECT_EQ(csv.readAll().count('\n'), 5);  // header + 4 rows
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
  EXPECT_EQ(skipped[0], ctl + " with none: the controller needs an estimate");
}

TEST(Compare, CancelEndsWithoutAResult) {
  io::LoadedScenario base = test::defaultScenario();
  base.scenario.sim.set("iterations", 40);  // long enough to cancel midway
  CompareDialog dlg(base.scenario, base.path);
  QStringList all;
  for (const ModelDesc* d : estimatorDescs()) all << QString::fromStdString(d->type);
  dlg.setSelection(all, {"none"});
  QSignalSpy done(&dlg, &CompareDialog::finished);
  dlg.run();
  dlg.cancel();
  ASSERT_TRUE(test::waitUntil([&] { return done.count() == 1; }, 60000));
  EXPECT_FALSE(done.at(0).at(0).toBool());
  EXPECT_EQ(dlg.result(), nullptr);
  EXPECT_FALSE(dlg.busy());
}
