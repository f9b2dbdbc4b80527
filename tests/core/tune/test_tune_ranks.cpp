// Sharing the work out over ranks (study/ranks.h) gives every rank the result of
// one process. The ranks here are threads with an in-memory exchange, so the logic
// is tested without MPI (the MPI build runs tests/cli/tune's mpirun cases too).
#include <gtest/gtest.h>

#include <barrier>
#include <thread>

#include "study/ranks.h"
#include "study/study.h"
#include "tune/optimise.h"
#include "tune/tune.h"
#include "tune/tune_report.h"
#include "tune_test_util.h"

namespace cl::tune {
namespace {

// N ranks as threads: allGather() posts into a shared table and waits for all.
class ThreadExchange {
 public:
  explicit ThreadExchange(int n) : slots_(static_cast<std::size_t>(n)), sync_(n) {}
  std::vector<std::string> gather(int rank, const std::string& mine) {
    slots_[static_cast<std::size_t>(rank)] = mine;
    sync_.arrive_and_wait();
    std::vector<std::string> all = slots_;
    sync_.arrive_and_wait();  // nobody posts again before everyone has read
    return all;
  }

 private:
  std::vector<std::string> slots_;
  std::barrier<> sync_;
};

class ThreadRank : public Ranks {
 public:
  ThreadRank(ThreadExchange& x, int rank, int size) : x_(x), rank_(rank), size_(size) {}
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  std::vector<std::string> allGather(const std::string& mine) const override { return x_.gather(rank_, mine); }

 private:
  ThreadExchange& x_;
  int rank_, size_;
};

// Runs f(ranks) on `n` rank threads and returns each rank's result.
template <class R, class F>
std::vector<R> onRanks(int n, F f) {
  ThreadExchange x(n);
  std::vector<R> out(static_cast<std::size_t>(n));
  std::vector<std::thread> t;
  for (int r = 0; r < n; ++r)
    t.emplace_back([&, r] {
      ThreadRank me(x, r, n);
      out[static_cast<std::size_t>(r)] = f(me);
    });
  for (auto& th : t) th.join();
  return out;
}

std::string setText(const std::string& extra) {
  const std::string set = "\"" + testing::paperScenario("seed001_table5_circle_ccc.json") + "\", \"" +
                          testing::paperScenario("seed001_fig11_line_ccc.json") + "\", \"" +
                          testing::paperScenario("seed001_table6_parabola_ccc.json") + "\"";
  return "{\"scenarios\": [" + set + R"(],
    "variables": [{"key": "axes.x.controller.kp", "min": 1, "max": 30, "log": true},
                  {"key": "contour.controller.gain", "min": 1, "max": 100, "log": true}],
    "objective": "ise", "max_evaluations": 24)" + extra + "}";
}

std::string files(const TuneSpec& spec, const TuneResult& r) {
  return resultJson(spec, r).dump() + historyCsv(spec, r) + tunedScenarioText(spec, r);
}

TEST(TuneRanks, ScenariosSharedOutPerEvaluationGiveTheSingleProcessResult) {
  const TuneSpec spec = readTuneFile(testing::writeTune("ranks_set", setText(R"(, "constraints": {"phase_margin_deg": 40})")));
  const std::string one = files(spec, runTune(spec));
  const auto two = onRanks<std::string>(2, [&](const Ranks& r) {
    TuneOptions o;
    o.ranks = &r;
    o.threads = 1;
    return files(spec, runTune(spec, o));
  });
  EXPECT_EQ(two[0], one);
  EXPECT_EQ(two[1], one);
}

TEST(TuneRanks, StartsSharedOutGiveTheSingleProcessResult) {
  const TuneSpec spec = readTuneFile(testing::writeTune("ranks_starts", setText(R"(, "algorithm": "neldermead", "starts": 3)")));
  const std::string one = files(spec, runTune(spec));
  for (int n : {2, 3, 4}) {
    const auto many = onRanks<std::string>(n, [&](const Ranks& r) {
      TuneOptions o;
      o.ranks = &r;
      return files(spec, runTune(spec, o));
    });
    for (int r = 0; r < n; ++r) EXPECT_EQ(many[static_cast<std::size_t>(r)], one) << n << " ranks, rank " << r;
  }
}

TEST(StudyRanks, CasesSharedOutGiveTheSingleProcessTable) {
  const study::StudySpec spec =
      study::readStudyFile(std::string(CONTOURLAB_SOURCE_DIR) + "/tests/cli/study/cases/matrix.study.json");
  const std::string one = study::studyCsv(spec, study::runStudy(spec));
  const auto two = onRanks<std::string>(2, [&](const Ranks& r) {
    study::RunOptions o;
    o.ranks = &r;
    return study::studyCsv(spec, study::runStudy(spec, o));
  });
  EXPECT_EQ(two[0], one);
  EXPECT_EQ(two[1], one);
}

}  // namespace
}  // namespace cl::tune
