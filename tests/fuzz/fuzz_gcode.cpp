// Fuzz target: G-code text, as `contourlab-cli gcode FILE --summary` reads it: the
// interpreter, the summary (lengths, cycle time) and the path the simulation follows.
#include "fuzz_common.h"
#include "gcode/gcode.h"
#include "gcode/path_build.h"
#include "gcode/summary.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cl::fuzz::guarded("gcode", [&] {
    cl::gcode::GcodeOptions o;
    // A loop of 10^5 iterations is legal; the default 10^6 would only make the
    // fuzzer slow, not find more.
    o.maxLoopIterations = 100'000;
    cl::gcode::Program p = cl::gcode::readGcode(cl::fuzz::text(data, size), "fuzz.ngc", o);
    cl::gcode::summarize(p, 100.0);
    bool feed = false;
    for (const auto& m : p.moves) feed = feed || m.kind != cl::gcode::MoveKind::Rapid;
    if (feed) {
      cl::gcode::BuildOptions bo;
      bo.fileForErrors = "fuzz.ngc";
      auto path = cl::gcode::buildPath(p, bo);
      (void)path->length();
    }
  });
  return 0;
}
