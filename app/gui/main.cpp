// contourlab: the desktop application (SPEC section 9).
//   contourlab [SCENARIO.json or PATH FILE] [--screenshot FILE.png] [--view xy|polar|time|tracking|effort|learning|3d]
//              [--dock path|machine|control|results|cutting|tuning] [--size WxH] [--magnify M]
//              [--capture CAPTURE.json|trace.csv|...]
// Wiring only: the window, the panels and the engine live in widgets/ and core/.
#include <QApplication>
#include <QByteArray>
#include <QCoreApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QRegularExpression>

#include <cstdio>

#include "capture/capture_session.h"
#include "contourlab_version.h"
#include "util/memory.h"
#include "window/app_setup.h"
#include "window/central_views.h"
#include "window/main_window.h"
#include "window/screenshot.h"

namespace {

int usageError(const QString& msg) {
  std::fprintf(stderr, "error: %s\n", msg.toLocal8Bit().constData());
  return 2;
}

// The command line, described once for both parsers below.
struct Options {
  QCommandLineOption shot{"screenshot", "Save the window as PNG after the first result and exit.", "file"};
  QCommandLineOption view{"view", "Central view: " + cl::gui::CentralViews::viewNames().join(", ") + ".", "name"};
  QCommandLineOption dock{"dock", "Dock to raise: path, machine, control, results, cutting or tuning.", "name"};
  QCommandLineOption size{"size", "Window size for the screenshot, e.g. 1600x1000.", "WxH"};
  QCommandLineOption magnify{"magnify", "Contour-error magnification of the XY view, 1 ... 10000.", "M"};
  QCommandLineOption capture{
      "capture", "Show a machine recording (capture JSON or a raw recording) like a run, over FILE's simulation.",
      "file"};

  void describe(QCommandLineParser& cli) const {
    cli.setApplicationDescription(
        "ContourLab: CNC contouring-control lab.\n"
        "FILE is a scenario (.json) or a path file (G-code .ngc, .dxf, .csv) that becomes the path of the last\n"
        "session's scenario. More: man contourlab, and Help > User guide in the window.");
    cli.addHelpOption();
    cli.addVersionOption();
    cli.addPositionalArgument("file", "Scenario file to open (JSON, as contourlab-cli reads it), or a path file.");
    cli.addOptions({shot, view, dock, size, magnify, capture});
  }
};

// --help and --version need no display: answered by a QCoreApplication, before a
// QApplication would abort for want of a platform (no X server, no Wayland).
void answerHelpWithoutDisplay(int argc, char** argv, const Options& o) {
  for (int i = 1; i < argc; ++i) {
    const QByteArray a(argv[i]);
    if (a == "--") return;
    if (a == "-h" || a == "--help" || a == "--help-all" || a == "-?" || a == "-v" || a == "--version") {
      QCoreApplication core(argc, argv);
      core.setApplicationName("ContourLab");  // as setupApplication names the window's
      core.setApplicationVersion(CONTOURLAB_VERSION_FULL);
      QCommandLineParser cli;
      o.describe(cli);
      cli.process(core);  // prints and exits
      return;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  cl::util::keepFreedMemoryForReuse();  // live tuning re-runs with same-sized buffers
  const Options o;
  answerHelpWithoutDisplay(argc, argv, o);
  cl::gui::prepareApplication();
  QApplication app(argc, argv);
  cl::gui::setupApplication(app);
  app.setApplicationVersion(CONTOURLAB_VERSION_FULL);  // --version and Help > About: CMake + git describe

  QCommandLineParser cli;
  o.describe(cli);
  const QCommandLineOption& shot = o.shot;
  const QCommandLineOption& view = o.view;
  const QCommandLineOption& dock = o.dock;
  const QCommandLineOption& size = o.size;
  const QCommandLineOption& magnify = o.magnify;
  const QCommandLineOption& captureOpt = o.capture;
  cli.process(app);

  const QStringList args = cli.positionalArguments();
  if (args.size() > 1) return usageError("give at most one scenario file");
  const bool screenshot = cli.isSet(shot);

  // Bad values are refused before any window exists.
  double magnification = 0;
  if (cli.isSet(magnify)) {
    bool ok = false;
    magnification = cli.value(magnify).toDouble(&ok);
    if (!ok || !(magnification >= 1 && magnification <= 10000))
      return usageError("--magnify needs a number from 1 to 10000");
  }

  // Screenshots are reproducible: no saved layout or session is read or written.
  cl::gui::WindowOptions opt;
  opt.persist = !screenshot;
  cl::gui::MainWindow w(opt);

  if (cli.isSet(size)) {
    const auto m = QRegularExpression("^(\\d+)x(\\d+)$").match(cli.value(size));
    if (!m.hasMatch()) return usageError("--size needs WIDTHxHEIGHT, e.g. 1600x1000");
    w.resize(m.captured(1).toInt(), m.captured(2).toInt());
  } else if (screenshot) {
    w.resize(1600, 1000);
  }
  // The docks take their share of the size asked for (View > Reset layout).
  if (screenshot || cli.isSet(size)) w.resetLayout();

  if (cli.isSet(view) && !w.views()->setView(cli.value(view)))
    return usageError("unknown view '" + cli.value(view) + "' (use " +
                      cl::gui::CentralViews::viewNames().join(", ") + ")");
  if (cli.isSet(dock) && !w.raiseDock(cli.value(dock)))
    return usageError("unknown dock '" + cli.value(dock) + "' (use path, machine, control, results, cutting or tuning)");
  if (cli.isSet(magnify)) w.views()->setMagnification(magnification);

  cl::gui::ScreenshotTaker* taker = nullptr;
  const bool withCapture = cli.isSet(captureOpt);
  if (screenshot && !withCapture) taker = new cl::gui::ScreenshotTaker(&w, cli.value(shot), &w);
  if (screenshot && withCapture) {
    // The picture waits for the capture and, with a scenario, its overlay.
    const bool scenarioGiven = !args.isEmpty();
    auto shoot = [&w, &taker, scenarioGiven, file = cli.value(shot)]() {
      if (taker || !w.captureSession()->shown()) return;
      if (scenarioGiven && w.captureSession()->overlayVisible() && !w.captureSession()->overlay()) return;
      taker = new cl::gui::ScreenshotTaker(&w, file, &w);
      taker->arm();
    };
    QObject::connect(&w, &cl::gui::MainWindow::captureShown, &w, shoot);
    QObject::connect(w.captureSession(), &cl::gui::CaptureSession::overlayChanged, &w, shoot);
    QObject::connect(&w, &cl::gui::MainWindow::captureFailed, &w, [](const QString& msg) {
      std::fprintf(stderr, "%s\n", msg.toLocal8Bit().constData());
      QCoreApplication::exit(2);
    });
  }

  if (!args.isEmpty() && !args.first().endsWith(".json", Qt::CaseInsensitive)) {
    // A path file (a double-clicked .ngc): the last session's scenario with that path.
    w.restoreLastSession();
    QString err;
    if (!w.openAnyFile(args.first(), &err) && screenshot) {
      std::fprintf(stderr, "%s\n", err.toLocal8Bit().constData());
      return 2;
    }
  } else if (!args.isEmpty()) {
    QString err;
    if (!w.openScenario(args.first(), &err) && screenshot) {
      // Headless use is scripted: the same one-line error and exit code as the CLI.
      std::fprintf(stderr, "%s\n", err.toLocal8Bit().constData());
      return 2;
    }
  } else {
    w.restoreLastSession();
  }
  // A file that cannot be a capture by itself fails at once (the message is printed).
  if (withCapture && !w.openCapture(cli.value(captureOpt)) && screenshot) return 2;
  (void)taker;
  w.show();
  return app.exec();
}
