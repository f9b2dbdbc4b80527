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
#include <QGuiApplication>

#include "report/ballbar_page.h"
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
// The one-page PDF, drawn with QPainter on an offscreen QGuiApplication (fonts need
// one; no display is needed or used).
void writePdf(const analysis::CircularTestResult& r, const std::string& title, const std::filesystem::path& file) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  // Qt's notes about the desktop session (XDG_RUNTIME_DIR and the like) mean nothing
  // to a PDF; only real failures reach stderr.
  qInstallMessageHandler([](QtMsgType type, const QMessageLogContext&, const QString& msg) {
    if (type == QtCriticalMsg || type == QtFatalMsg) std::cerr << "qt: " << msg.toStdString() << "\n";
  });
  static int argc = 1;
  static char name[] = "contourlab-cli";
  static char* argv[] = {name, nullptr};
  if (!QGuiApplication::instance()) new QGuiApplication(argc, argv);  // lives until exit
  QString err;
  if (!report::writeBallbarPdf(r, QString::fromStdString(title), QString::fromStdString(file.string()), &err))
    throw InputError({file.string(), 0, 0}, err.toStdString());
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
