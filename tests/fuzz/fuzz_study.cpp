// Fuzz target: study files as `contourlab-cli study` reads them (the matrix is built
// and validated, not run). Relative base scenarios resolve against the CLI test
// cases' folder, where the seeds' base files are.
#include "fuzz_common.h"
#include "study/study.h"
#include "util/json_doc.h"

#ifndef CONTOURLAB_SOURCE_DIR
#define CONTOURLAB_SOURCE_DIR "."
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string name = std::string(CONTOURLAB_SOURCE_DIR) + "/tests/cli/study/cases/fuzz.study.json";
  cl::fuzz::guarded("study", [&] {
    auto doc = cl::JsonDoc::parse(cl::fuzz::text(data, size), name);
    cl::study::readStudy(*doc);
  });
  return 0;
}
