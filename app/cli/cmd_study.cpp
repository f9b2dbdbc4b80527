// contourlab-cli study STUDY.json --out DIR [--threads N] [--quiet]
// Runs the matrix of a study (core/study) and writes DIR/study.csv and DIR/study.md.
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "commands.h"
#include "study/study.h"
#include "util/error.h"

namespace cl::cli {

int cmdStudy(const Args& args) {
  ParsedArgs pa = parseArgs(args, {{"--out", true}, {"--threads", true}, {"--quiet", false}});
  if (pa.positional.size() != 1)
    return fail("usage: contourlab-cli study STUDY.json --out DIR [--threads N] [--quiet]");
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
  study::StudySpec spec = study::readStudyFile(pa.positional[0]);
  std::vector<study::CaseResult> results = study::runStudy(spec, opt);
  const std::string csv = study::studyCsv(spec, results), md = study::studyMarkdown(spec, results);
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
