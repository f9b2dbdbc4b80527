// Fuzz target: scenario JSON as `contourlab-cli run` and the GUI read it (reader,
// validation, the path), then the round trip: what we write must read again.
// Relative files in the input resolve against the shipped presets' folder, so seeds
// that name G-code, DXF or weights files find them.
#include "fuzz_common.h"
#include "io/scenario_io.h"

#ifndef CONTOURLAB_SOURCE_DIR
#define CONTOURLAB_SOURCE_DIR "."
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string name = std::string(CONTOURLAB_SOURCE_DIR) + "/resources/scenarios/examples/fuzz.json";
  cl::fuzz::guarded("scenario", [&] {
    cl::io::LoadedScenario ls = cl::io::readScenarioText(cl::fuzz::text(data, size), name);
    const std::string again = cl::io::writeScenario(ls.scenario);
    try {
      cl::io::readScenarioText(again, name);
    } catch (const cl::InputError& e) {
      std::fprintf(stderr, "fuzz scenario: a written scenario does not read again: %s\n%s\n", e.formatted().c_str(),
                   again.c_str());
      std::abort();
    }
  });
  return 0;
}
