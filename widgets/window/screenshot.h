// `contourlab SCENARIO --screenshot FILE.png [--view xy|time|3d|polar ...]`:
// waits for the first result (or the first failure, which the status line then
// shows), lets the plots draw, saves the window as PNG and quits with 0 (1 when
// the file cannot be written or nothing arrives within the timeout).
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>

namespace cl::gui {

class MainWindow;

class ScreenshotTaker : public QObject {
  Q_OBJECT
 public:
  static constexpr int kTimeoutMs = 120000;
  // Time for the plots' replot timers and the 3-D view's first frames.
  static constexpr int kSettleMs = 400;

  ScreenshotTaker(MainWindow* window, const QString& file, QObject* parent = nullptr);
  // Takes the screenshot after the settle time (the first result does it too;
  // --capture calls it once the capture and its overlay are shown).
  void arm();

 private:
  void take();

  MainWindow* window_;
  QString file_;
  bool armed_ = false;
  QTimer timeout_;
};

}  // namespace cl::gui
