#include "window/screenshot.h"

#include <QCoreApplication>
#include <QImage>
#include <QPixmap>

#include <cstdio>

#include "plots/plot_widget.h"
#include "window/central_views.h"
#include "window/main_window.h"

namespace cl::gui {

ScreenshotTaker::ScreenshotTaker(MainWindow* window, const QString& file, QObject* parent)
    : QObject(parent), window_(window), file_(file) {
  connect(window_, &MainWindow::runEnded, this, [this](quint64, bool) { arm(); });
  timeout_.setSingleShot(true);
  connect(&timeout_, &QTimer::timeout, this, [this]() {
    std::fprintf(stderr, "error: no simulation result within %d s; no screenshot taken\n", kTimeoutMs / 1000);
    QCoreApplication::exit(1);
  });
  timeout_.start(kTimeoutMs);
}

void ScreenshotTaker::arm() {
  if (armed_) return;
  armed_ = true;
  timeout_.stop();
  QTimer::singleShot(kSettleMs, this, &ScreenshotTaker::take);
}

void ScreenshotTaker::take() {
  for (PlotWidget* p : window_->views()->plots())
    if (p->isVisible()) p->replotNow();
  const QImage img = window_->grab().toImage();
  if (img.isNull() || !img.save(file_, "PNG")) {
    std::fprintf(stderr, "error: %s: cannot write the screenshot\n", file_.toLocal8Bit().constData());
    QCoreApplication::exit(1);
    return;
  }
  QCoreApplication::exit(0);
}

}  // namespace cl::gui
