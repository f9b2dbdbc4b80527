// The ballbar.pdf writer as a module that contourlab-cli loads (dlopen) only when it
// writes the PDF: linking Qt into the CLI itself cost every command ~15 ms and
// ~12 MB at start-up (loading Qt's libraries), for a page only `ballbar` draws.
#include <QGuiApplication>

#include <cstring>
#include <iostream>

#include "report/ballbar_page.h"
#include "report/ballbar_pdf_plugin.h"

extern "C" int contourlab_write_ballbar_pdf(const cl::analysis::CircularTestResult* r, const char* title,
                                            const char* file, char* error, std::size_t errorSize) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  // Qt's notes about the desktop session (XDG_RUNTIME_DIR and the like) mean nothing
  // to a PDF; only real failures reach stderr.
  qInstallMessageHandler([](QtMsgType type, const QMessageLogContext&, const QString& msg) {
    if (type == QtCriticalMsg || type == QtFatalMsg) std::cerr << "qt: " << msg.toStdString() << "\n";
  });
  static int argc = 1;
  static char name[] = "contourlab-cli";
  static char* argv[] = {name, nullptr};
  if (!QGuiApplication::instance()) new QGuiApplication(argc, argv);  // fonts need one; lives until exit
  QString err;
  if (cl::report::writeBallbarPdf(*r, QString::fromUtf8(title), QString::fromUtf8(file), &err)) return 1;
  if (error && errorSize > 0) {
    const QByteArray e = err.toUtf8();
    std::strncpy(error, e.constData(), errorSize - 1);
    error[errorSize - 1] = '\0';
  }
  return 0;
}
