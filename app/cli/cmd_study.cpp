// contourlab-cli study STUDY.json --out DIR [--threads N] [--quiet] [--max-samples N]
// Runs the matrix of a study (core/study) and writes DIR/study.csv and DIR/study.md.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <new>

#include "commands.h"
#include "sim/run_budget.h"
#include "study/study.h"
#include "util/error.h"

namespace cl::cli {

int cmdStudy(const Args& args) {
  ParsedArgs pa =
      parseArgs(args, {{"--out", true}, {"--threads", true}, {"--quiet", false}, {"--max-samples", true}});
  if (pa.positional.size() != 1)
    return fail("usage: contourlab-cli study STUDY.json --out DIR [--threads N] [--quiet] [--max-samples N]");
  if (!pa.has("--out")) return fail("study: --out DIR is required");
  checkOutputFolder(pa.value("--out"));  // before the run, not after it
  study::RunOptions opt;
  if (pa.has("--threads")) {
    const std::string t = pa.value("--threads");
    char* end = nullptr;
    const long n = std::strtol(t.c_str(), &end, 10);
    if (t.empty() || *end || n < 1 || n > 1024) return fail("study: --threads needs a number from 1 to 1024");
    opt.threads = static_cast<int>(n);
  }
  if (pa.has("--max-samples")) {
    const auto limit = sim::parseSampleLimit(pa.value("--max-samples"));
    if (!limit) return fail("study: --max-samples needs a number >= 1 (e.g. 1e9)");
    opt.maxSamples = *limit;
  }
  opt.ranks = &cliRanks();  // under mpirun the cases are shared out over the ranks
  study::StudySpec spec = study::readStudyFile(pa.positional[0]);
  std::vector<study::CaseResult> results;
  try {
    results = study::runStudy(spec, opt);
  } catch (const sim::RunBudgetError& e) {
    throw InputError({spec.file, 1, 1}, "a case of the study: " + e.message());
  } catch (const std::bad_alloc&) {
    throw InputError({spec.file, 1, 1}, "the study needs more memory than this machine can give (try --threads 1)");
  }
  const std::string csv = study::studyCsv(spec, results), md = study::studyMarkdown(spec, results);
  if (cliRanks().rank() != 0) return 0;  // every rank holds the table; rank 0 writes it
  writeOutputsAtomically(pa.value("--out"), [&](const std::filesystem::path& dir) {
    std::ofstream c(dir / "study.csv");
    c << csv;
    std::ofstream m(dir / "study.md");
    m << md;
    if (!c || !m) throw InputError({pa.value("--out"), 0, 0}, "cannot write the study tables");
  });
  if (!pa.has("--quiet")) std::cout << md;
  std::size_t unstable = 0;
  for (const auto& r : results) unstable += r.unstable ? 1 : 0;
  if (unstable > 0)
    std::cerr << "warning: " << unstable << " of " << results.size()
              << " runs diverged; their rows are marked unstable\n";
  return 0;
}

}  // namespace cl::cli
