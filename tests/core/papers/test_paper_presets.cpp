// Every paper preset reads, runs, and names only metrics that exist; every study
// file reads and expands to the expected matrix.
#include <gtest/gtest.h>

#include <filesystem>

#include "papers_fixtures.h"

using namespace cl;

TEST(PaperPresets, EveryPresetRunsAndItsPaperKeysExist) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::paperFile(""))) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".json" || name.find(".study.") != std::string::npos) continue;
    ++n;
    Json m = test::runPreset(name);
    ASSERT_TRUE(m.contains("paper")) << name;
    EXPECT_FALSE(m["paper"].value("source", std::string()).empty()) << name;
    if (!m["paper"].contains("values")) continue;
    for (auto it = m["paper"]["values"].begin(); it != m["paper"]["values"].end(); ++it)
      EXPECT_GE(test::metric(m, it.key()), 0.0) << name << ": " << it.key();
  }
  // seed 001: 6, seed 002: 5, seed 000 (neuro, Tables 2-3: PID, 10 and 50 passes on line and
  // circle, and the trained circle net under a cutting force of Fig. 8): 7; seed 001 calibrated
  // (the same six with the fitted drive gain, docs/reproduction.md): 6.
  EXPECT_EQ(n, 24);
}

TEST(PaperPresets, StudiesExpandToTheirMatrices) {
  const std::vector<std::pair<std::string, std::size_t>> expect = {
      {"seed001_tables3-4.study.json", 2 * 6},
      {"seed001_tables5-7.study.json", 3 * 6},
      {"seed001_tables5-7_gain_sweep.study.json", 3 * 6 * 6},
      {"seed001_fig11.study.json", 4 * 8},
      {"seed002_tables2-3.study.json", 2 * 3},
      {"seed002_tables2-3_no_friction.study.json", 2 * 3}};
  for (const auto& [name, cases] : expect) {
    study::StudySpec spec = study::readStudyFile(test::paperFile(name));
    EXPECT_EQ(spec.cases.size(), cases) << name;
    EXPECT_FALSE(spec.source.empty()) << name;
  }
}

TEST(PaperPresets, Seed002Fig6PointLiesOnThePresetPath) {
  // The 350th knot of seed 002 Fig. 6 at 60 mm/s is knot index 349 of our run.
  io::LoadedScenario ls = io::readScenarioFile(test::paperFile("seed002_table2_cec.json"));
  SimResult r = simulate(ls.scenario, *ls.path);
  EXPECT_NEAR(r.trace.ref[0][349], 13.738, 0.06);
  EXPECT_NEAR(r.trace.ref[1][349], -14.894, 0.01);
}
