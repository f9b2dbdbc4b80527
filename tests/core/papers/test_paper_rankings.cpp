// For each paper table, our runs order the models and controllers as the paper
// does. Near-ties of the paper (differences of a few per cent, e.g. Koren and the
// knot-point model in Table 5) are not asserted either way; docs/reproduction.md
// has the numbers.
#include <gtest/gtest.h>

#include "papers_fixtures.h"

using namespace cl;

namespace {

std::string est(const std::string& m, const char* what) { return "estimators." + m + "." + what; }

}  // namespace

TEST(PaperRankings, Seed001Table3CircleModels) {
  Json m = test::runPreset("seed001_table3_circle_estimators.json");
  for (const char* w : {"peak_diff_mm", "ise_diff_mm2"}) {
    // Paper: proposed < Koren < Chuang < Srinivasan.
    EXPECT_LT(test::metric(m, est("knot_point", w)), test::metric(m, est("circle", w))) << w;
    EXPECT_LT(test::metric(m, est("circle", w)), test::metric(m, est("velocity", w))) << w;
    EXPECT_LT(test::metric(m, est("velocity", w)), test::metric(m, est("tangent", w))) << w;
  }
  // The knot-point model's error is the sagitta of the chord between two knots,
  // independent of the lag: (f T)^2 / (8 R) = (62 mm/s * 1 ms)^2 / (8 * 10 mm) =
  // 4.805e-5 mm, exactly (the paper prints 0.000063 for its own discretisation).
  const double sagitta = (62.0 * 0.001) * (62.0 * 0.001) / (8.0 * 10.0);
  EXPECT_NEAR(sagitta, 4.805e-5, 1e-12);
  EXPECT_NEAR(test::metric(m, est("knot_point", "peak_diff_mm")), sagitta, 0.01 * sagitta);
}

TEST(PaperRankings, Seed001Table4ParabolaModels) {
  Json m = test::runPreset("seed001_table4_parabola_estimators.json");
  for (const char* w : {"peak_diff_mm", "ise_diff_mm2"}) {
    // Paper: proposed best, Srinivasan worst, Koren and Chuang between (0.0033 vs 0.0032).
    for (const char* mid : {"circle", "velocity"}) {
      EXPECT_LT(test::metric(m, est("knot_point", w)), test::metric(m, est(mid, w))) << w;
      EXPECT_LT(test::metric(m, est(mid, w)), test::metric(m, est("tangent", w))) << w;
    }
  }
  // E_ISE: Koren 0.00067 < Chuang 0.00073.
  EXPECT_LT(test::metric(m, est("circle", "ise_diff_mm2")), test::metric(m, est("velocity", "ise_diff_mm2")));
}

TEST(PaperRankings, Seed001Tables5To7CrossCoupledControl) {
  test::StudyTable t = test::runStudy("seed001_tables5-7.study.json");
  auto v = [&](const char* path, const char* e, std::size_t metric) {
    return t.at(std::string(path) + "/" + e + "/CCC G=20", metric);
  };
  for (std::size_t m : {0u, 1u}) {  // peak, ISE
    // Table 5 (circle): Koren ~ proposed (0.0037 / 0.0037) < Chuang < Srinivasan.
    for (const char* best : {"knot_point", "circle"}) {
      EXPECT_LT(v("circle", best, m), v("circle", "velocity", m)) << m;
    }
    EXPECT_LT(v("circle", "velocity", m), v("circle", "tangent", m));
    // Table 6 (parabola): proposed < Koren ~ Chuang < Srinivasan.
    for (const char* mid : {"circle", "velocity"}) {
      EXPECT_LT(v("parabola", "knot_point", m), v("parabola", mid, m)) << m;
      EXPECT_LT(v("parabola", mid, m), v("parabola", "tangent", m)) << m;
    }
    // Table 7 (involute): proposed < Koren < Chuang < Srinivasan.
    EXPECT_LT(v("involute", "knot_point", m), v("involute", "circle", m)) << m;
    EXPECT_LT(v("involute", "circle", m), v("involute", "velocity", m)) << m;
    EXPECT_LT(v("involute", "velocity", m), v("involute", "tangent", m)) << m;
  }
  // Table 6 ISE: Koren 0.0011 < Chuang 0.0015.
  EXPECT_LT(v("parabola", "circle", 1), v("parabola", "velocity", 1));
}

TEST(PaperRankings, Seed001Fig11ErrorFallsWithTheGainAlikeForAllModels) {
  test::StudyTable t = test::runStudy("seed001_fig11.study.json");
  const std::vector<double> gains = {0, 0.5, 1, 2, 5, 10, 20, 50};
  auto ise = [&](const char* e, double g) { return t.at(std::string("base/") + e + "/CCC/" + std::to_string(g), 2); };
  for (const char* e : {"tangent", "circle", "knot_point"}) {
    for (std::size_t i = 1; i < gains.size(); ++i) EXPECT_LT(ise(e, gains[i]), ise(e, gains[i - 1])) << e << " G=" << gains[i];
    // Exact models on a line: the same run as the tangent model's.
    for (double g : gains) EXPECT_DOUBLE_EQ(ise(e, g), ise("tangent", g)) << e;
  }
  // The velocity model follows them while the tool moves along the line (up to
  // G = 5, within 10 %); with a stronger coupling the tool's sideways velocity
  // tilts its mean direction and the error grows again (seed 001 section IV: its
  // accuracy depends on the axis controllers).
  for (double g : {0.5, 1.0, 2.0, 5.0}) EXPECT_NEAR(ise("velocity", g), ise("tangent", g), 0.1 * ise("tangent", g));
  EXPECT_GT(ise("velocity", 50), 10 * ise("tangent", 50));
}

TEST(PaperRankings, Seed002Tables2And3CecBeatsVgcccAndPOnly) {
  test::StudyTable t = test::runStudy("seed002_tables2-3.study.json");
  for (std::size_t m : {0u, 1u, 2u}) {  // max, mean, RMS
    // Table 2 (parabola): CEC < VG-CCC.
    EXPECT_LT(t.at("parabola/parametric/CEC", m), t.at("parabola/circle/VG-CCC", m)) << m;
    // Table 3 (Bezier): CEC < P only.
    EXPECT_LT(t.at("bezier/parametric/CEC", m), t.at("bezier/parametric/P only", m)) << m;
    // By a large factor in both (the paper: 5x in max, 7x and 60x in mean).
    EXPECT_LT(t.at("parabola/parametric/CEC", m), 0.5 * t.at("parabola/circle/VG-CCC", m)) << m;
    EXPECT_LT(t.at("bezier/parametric/CEC", m), 0.1 * t.at("bezier/parametric/P only", m)) << m;
  }
}
