// Fuzz target: CSV point lists (path type "csv", `gcode FILE.csv`), read as a
// polyline and as an interpolating B-spline, and built into the path.
#include "fuzz_common.h"
#include "gcode/csv_reader.h"
#include "gcode/path_build.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string t = cl::fuzz::text(data, size);
  for (bool spline : {false, true}) {
    cl::fuzz::guarded(spline ? "csv spline" : "csv polyline", [&] {
      cl::gcode::CsvOptions o;
      o.spline = spline;
      cl::gcode::Program p = cl::gcode::readCsvText(t, "fuzz.csv", o);
      cl::gcode::BuildOptions bo;
      bo.programFeed = false;
      bo.fileForErrors = "fuzz.csv";
      auto path = cl::gcode::buildPath(p, bo);
      (void)path->length();
    });
  }
  return 0;
}
