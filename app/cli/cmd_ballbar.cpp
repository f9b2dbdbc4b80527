// contourlab-cli ballbar SCENARIO_OR_CAPTURE.json --out DIR [--quiet]
// A scenario runs its circular test (path type circular_test, or a full circle for
// one direction); a capture (a file with a "capture" object, SPEC section 10) holding
// the directions one after the other is cut at its reversals and analysed the same
// way. Writes DIR/ballbar.json (docs/ballbar.md), the one-page DIR/ballbar.pdf (when
// built with the GUI's Qt) and prints the diagnosis table.
#include <fstream>
#include <iostream>

#include "ballbar/circular_test.h"
#include "capture/capture_file.h"
#include "commands.h"
#include "io/scenario_io.h"
#include "util/error.h"

#ifdef CONTOURLAB_HAVE_REPORT
#include <dlfcn.h>

#include "report/ballbar_pdf_plugin.h"
#endif

namespace cl::cli {

namespace {

// A capture: its own "path" (a circular_test or a full circle) gives the test, else
// the least-squares circle of the commanded positions does.
analysis::CircularTestResult ballbarOfCapture(std::shared_ptr<JsonDoc> doc) {
  const capture::LoadedCapture c = capture::readCaptureDoc(std::move(doc));
  analysis::Recording rec;
  rec.t = &c.data.t;
  rec.ref = c.data.ref;
  rec.pos = c.data.pos;
  analysis::CircularTestSpec spec;
  if (!c.path.is_null()) {
    Scenario s;
    s.path = c.path;
    for (int a = 0; a < c.data.naxes; ++a) {
      AxisSpec ax;
      ax.name = std::string(1, "xyz"[a]);
      s.axes.push_back(ax);
    }
    const JsonNode pathNode = c.doc->root().at("path");
    spec = analysis::circularTestSpec(s, &pathNode);
  } else {
    spec = analysis::recordedCircleSpec(rec, c.doc->root().at("capture").loc());
  }
  const std::vector<int>& lines = c.data.line;
  const std::string file = c.data.file;
  return analysis::analyseRecordedCircularTest(spec, 0.0, rec, [&](std::size_t k) {
    return SourceLoc{file, k < lines.size() ? lines[k] : 0, k < lines.size() ? 1 : 0};
  });
}

#ifdef CONTOURLAB_HAVE_REPORT
// The one-page PDF, drawn by the module contourlab_ballbar_pdf.so (Qt, offscreen),
// found beside this program (build tree) or in LIBDIR/contourlab (installed).
void writePdf(const analysis::CircularTestResult& r, const std::string& title, const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exeDir = fs::read_symlink("/proc/self/exe", ec).parent_path();
  std::string tried;
  void* h = nullptr;
  for (const fs::path& dir : {exeDir, exeDir / CONTOURLAB_MODULE_RELDIR}) {
    const fs::path m = (dir / CONTOURLAB_BALLBAR_PDF_MODULE).lexically_normal();
    if ((h = dlopen(m.c_str(), RTLD_NOW | RTLD_LOCAL))) break;
    const char* why = dlerror();
    tried += (tried.empty() ? " " : "; ") + m.string() + (why ? std::string(": ") + why : std::string());
  }
  if (!h) throw InputError({file.string(), 0, 0}, "cannot write ballbar.pdf: its module was not found (tried:" + tried + ")");
  using Writer = int (*)(const analysis::CircularTestResult*, const char*, const char*, char*, std::size_t);
  auto write = reinterpret_cast<Writer>(dlsym(h, CONTOURLAB_BALLBAR_PDF_SYMBOL));
  if (!write) throw InputError({file.string(), 0, 0}, "cannot write ballbar.pdf: the module has no entry point");
  char err[512] = {0};
  if (!write(&r, title.c_str(), file.string().c_str(), err, sizeof err)) throw InputError({file.string(), 0, 0}, err);
  // The module stays loaded: Qt's application object lives until exit.
}
#endif

}  // namespace

int cmdBallbar(const Args& args) {
  ParsedArgs pa = parseArgs(args, {{"--out", true}, {"--quiet", false}});
  if (pa.positional.size() != 1)
    return fail("usage: contourlab-cli ballbar SCENARIO_OR_CAPTURE.json --out DIR [--quiet]");
  if (!pa.has("--out")) return fail("ballbar: --out DIR is required");
  auto doc = JsonDoc::load(pa.positional[0]);
  analysis::CircularTestResult r;
  std::string title;
  if (doc->root().has("capture")) {
    r = ballbarOfCapture(doc);
    title = doc->root().has("name") ? doc->root().at("name").string() : std::string();
  } else {
    io::LoadedScenario ls = io::readScenario(*doc);
    title = ls.scenario.name;
    const JsonNode pathNode = doc->root().at("path");
    const analysis::CircularTestSpec spec = analysis::circularTestSpec(ls.scenario, &pathNode);
    r = analysis::runCircularTest(ls.scenario, spec);
  }
  const Json j = analysis::ballbarJson(r);
  writeOutputsAtomically(pa.value("--out"), [&](const std::filesystem::path& dir) {
    std::ofstream f(dir / "ballbar.json");
    f << j.dump(2) << "\n";
    if (!f) throw InputError({pa.value("--out"), 0, 0}, "cannot write ballbar.json");
#ifdef CONTOURLAB_HAVE_REPORT
    writePdf(r, title.empty() ? "Circular test" : title, dir / "ballbar.pdf");
#endif
  });
  if (!pa.has("--quiet")) std::cout << analysis::ballbarSummary(r);
  return 0;
}

}  // namespace cl::cli
