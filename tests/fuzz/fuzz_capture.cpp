// Fuzz target: recorded machine data (SPEC section 10). One input is read as each of
// the four capture formats (CSV by its header names, halsampler by column indices,
// halscope's log, our trace.csv); whatever parses is analysed as `analyse` does it,
// against the path through its commanded samples (polyline and spline).
#include <memory>

#include "capture/analyse.h"
#include "fuzz_common.h"

namespace {

cl::capture::CaptureSpec specFor(cl::capture::Format f) {
  using namespace cl::capture;
  CaptureSpec s;
  s.file = "fuzz.csv";
  s.format = f;
  s.columnsLoc = cl::SourceLoc{"fuzz.json", 1, 1};
  if (f == Format::Halsampler) {
    // halsampler -t: sample number, then xr yr x y.
    s.samplingTime = 1e-3;
    const int cols[] = {kT, kXr, kYr, kX, kY};
    for (int i = 0; i < 5; ++i) {
      ColumnRef& r = s.columns[static_cast<std::size_t>(cols[i])];
      r.given = true;
      r.byIndex = true;
      r.index = i;
      r.loc = s.columnsLoc;
    }
  }
  if (f == Format::Halscope) s.samplingTime = 0.0;
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cl::capture;
  const std::string t = cl::fuzz::text(data, size);
  for (Format f : {Format::Csv, Format::Halsampler, Format::Halscope, Format::Trace}) {
    cl::fuzz::guarded("capture", [&] {
      LoadedCapture c;
      c.name = "fuzz";
      c.fileName = "fuzz.json";
      c.spec = specFor(f);
      c.data = parseCapture(t, c.spec);
      for (bool spline : {false, true}) {
        cl::fuzz::guarded(spline ? "capture analyse spline" : "capture analyse", [&] {
          AnalyseOptions o;
          o.spline = spline;
          Analysis a = analyseCapture(c, o);
          (void)analysisMetricsJson(a, c);
        });
      }
    });
  }
  return 0;
}
