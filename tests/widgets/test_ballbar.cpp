// The polar plot: its ring divisions (the figures themselves are tested in
// tests/core/analysis) and the view of a circular test.
#include <QCoreApplication>
#include <gtest/gtest.h>

#include <QTableWidget>

#include <cmath>
#include <optional>

#include "io/scenario_io.h"
#include "plots/polar_plot.h"
#include "util/number_format.h"
#include "sim/simulation.h"
#include "widget_test_util.h"

using namespace cl::gui;

TEST(Ballbar, NiceDivisions) {
  EXPECT_DOUBLE_EQ(niceCeil(0.0013), 0.002);
  EXPECT_DOUBLE_EQ(niceCeil(0.004), 0.005);
  EXPECT_DOUBLE_EQ(niceCeil(0.006), 0.01);
  EXPECT_DOUBLE_EQ(niceCeil(2.0), 2.0);
}

// The polar view of the combined preset (a circular_test: backlash 6 um on X, K_v
// 30 / 32.4 1/s, squareness 30 um/m, scale 40 ppm on Y): both directions as two
// curves, and beside them the ranked diagnosis with the numbers of the core's
// analysis (the CLI's runCircularTest: each direction run on its own) and the truth.
namespace {

cl::gui::RunOutputPtr runOf(const cl::Scenario& s) {
  auto out = std::make_shared<cl::gui::RunOutput>();
  out->scenario = s;
  cl::SimOptions opt;
  opt.recordTrace = true;
  out->result = cl::simulate(s, opt);
  return out;
}

}  // namespace

TEST(Ballbar, PolarViewOfTheCombinedPresetShowsBothDirectionsAndTheDiagnosis) {
  const auto ls = cl::io::readScenarioFile(test::sourceFile("resources/scenarios/ballbar/combined.json"));
  PolarPlot polar;
  polar.resize(1100, 700);
  polar.show();
  polar.setResult(runOf(ls.scenario));
  polar.replotNow();
  ASSERT_TRUE(polar.circularTestResult().has_value());
  EXPECT_EQ(polar.directionCurves(), 2);
  const cl::analysis::CircularTestResult& shown = *polar.circularTestResult();
  ASSERT_EQ(shown.runs.size(), 2u);
  EXPECT_EQ(shown.runs[0].direction, 1);
  EXPECT_EQ(shown.runs[1].direction, -1);

  // The core's analysis of the same scenario (what `contourlab-cli ballbar` prints).
  const auto core = cl::analysis::runCircularTest(ls.scenario, cl::analysis::circularTestSpec(ls.scenario));
  EXPECT_NEAR(shown.report.Gb, core.report.Gb, 1e-3 * core.report.Gb);
  EXPECT_NEAR(shown.report.H, core.report.H, 1e-3 * core.report.H);

  const QTableWidget* t = polar.diagnosisTable();
  ASSERT_EQ(t->rowCount(), static_cast<int>(core.report.diagnostics.size()));
  const auto ranked = core.report.ranked();
  for (int r = 0; r < 4; ++r)  // the four injected errors lead, in the core's order
    EXPECT_EQ(t->item(r, 0)->data(Qt::UserRole).toString().toStdString(), ranked[static_cast<std::size_t>(r)]->key);
  // Each row: label, value, unit and share as the core prints them, and the truth.
  struct Truth {
    const char* key;
    double value, tol;
  };
  const Truth truths[] = {{"backlash_x_um", 6, 0.6},
                          {"servo_mismatch_ms", 1000 * (1 / 30.0 - 1 / 32.4), 0.1 * 2.469},
                          {"squareness_um_per_m", 30, 3},
                          {"scale_mismatch_ppm", -40, 4}};
  for (const Truth& tr : truths) {
    int row = -1;
    for (int r = 0; r < t->rowCount(); ++r)
      if (t->item(r, 0)->data(Qt::UserRole).toString() == tr.key) row = r;
    ASSERT_GE(row, 0) << tr.key;
    std::optional<cl::analysis::Diagnosis> d;
    for (const cl::analysis::Diagnosis& x : core.report.diagnostics)
      if (x.key == tr.key) d = x;
    ASSERT_TRUE(d.has_value()) << tr.key;
    EXPECT_EQ(t->item(row, 0)->text().toStdString(), d->label);
    const double v = t->item(row, 1)->text().toDouble();
    EXPECT_NEAR(v, d->value, 2e-3 * std::fabs(d->value) + 0.01) << tr.key;
    EXPECT_NEAR(v, tr.value, tr.tol) << tr.key;
    // The share as the core prints it (3 digits; the two analyses agree to 1e-4).
    EXPECT_NEAR(t->item(row, 3)->text().remove(" %").toDouble(), 100 * d->shareOfG, 0.01 * 100 * d->shareOfG) << tr.key;
  }
  EXPECT_EQ(t->item(0, 2)->text(), QString("ms"));
  EXPECT_TRUE(polar.poorFitNotice().isEmpty());

  // The figures beside the plot: G of each direction, G(b) and H, and the scale.
  const QString fig = polar.figuresText();
  EXPECT_TRUE(fig.contains("ccw: G ")) << fig.toStdString();
  EXPECT_TRUE(fig.contains("cw: G ")) << fig.toStdString();
  EXPECT_TRUE(fig.contains("G(b) (both directions): " + cl::gui::formatReadout(shown.report.Gb * 1000) + " µm"))
      << fig.toStdString();
  EXPECT_TRUE(fig.contains("Scale: ")) << fig.toStdString();
  EXPECT_GT(polar.division(), 0);
}

TEST(Ballbar, PoorFitIsShownInsteadOfConfidentNumbers) {
  // Not made of the diagnosed errors: a three-lobed deviation on a circular test.
  const auto ls = cl::io::readScenarioFile(test::sourceFile("resources/scenarios/ballbar/clean.json"));
  auto out = runOf(ls.scenario);
  auto mutableOut = std::const_pointer_cast<cl::gui::RunOutput>(out);
  cl::Trace& tr = mutableOut->result.trace;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const double a = std::atan2(tr.pos[1][k], tr.pos[0][k]);
    const double dr = 0.005 * std::cos(3 * a);
    tr.pos[0][k] += dr * std::cos(a);
    tr.pos[1][k] += dr * std::sin(a);
  }
  PolarPlot polar;
  polar.setResult(out);
  ASSERT_TRUE(polar.circularTestResult().has_value());
  ASSERT_TRUE(polar.circularTestResult()->report.fit.poor);
  EXPECT_TRUE(polar.poorFitNotice().startsWith("Poor fit: ")) << polar.poorFitNotice().toStdString();
  EXPECT_TRUE(polar.diagnosisTable()->item(0, 1)->text().endsWith("(?)"));
}

TEST(Ballbar, OneDirectionCircleStaysAsBefore) {
  auto ls = test::defaultScenario();
  ls.scenario.path = cl::Json::parse(R"({"type": "circle", "center": [0, 0], "radius": 5, "turns": 1})");
  PolarPlot polar;
  auto out = runOf(ls.scenario);
  polar.setResult(out);
  polar.replotNow();
  EXPECT_EQ(polar.circularTest(), nullptr);
  EXPECT_TRUE(polar.data().has_value());
  EXPECT_EQ(polar.directionCurves(), 1);
  EXPECT_TRUE(polar.diagnosisTable()->isHidden() || !polar.diagnosisTable()->isVisibleTo(&polar));
}

TEST(Ballbar, LabelsDoNotOverlapOrLeaveThePlot) {
  // The ring scale, the angle labels and the figures must stay legible at the
  // window's smallest useful size and at a large one, for a circular test and for a
  // plain circle; the figures are beside the plot, not over it.
  for (const char* file : {"resources/scenarios/ballbar/combined.json", "resources/scenarios/default.json"}) {
    const auto ls = cl::io::readScenarioFile(test::sourceFile(file));
    for (QSize size : {QSize(620, 620), QSize(1100, 800)}) {
      cl::gui::PolarPlot polar;
      polar.resize(size);
      polar.show();
      polar.setResult(runOf(ls.scenario));
      QCoreApplication::processEvents();
      polar.replotNow();
      ASSERT_TRUE(polar.data().has_value()) << file;
      EXPECT_FALSE(polar.labelsOverlap()) << file << " at " << size.width() << "x" << size.height();
      EXPECT_FALSE(polar.labelsClipped()) << file << " at " << size.width() << "x" << size.height();
      EXPECT_TRUE(polar.figuresInSidePanel()) << file;
    }
  }
}
