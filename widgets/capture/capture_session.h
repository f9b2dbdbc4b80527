// The capture shown in the main window: loaded off the GUI thread (newest wins:
// a file opened while another loads supersedes it), and the overlay of the
// loaded scenario's simulated run on it, recomputed whenever that run changes.
#pragma once

#include <QObject>
#include <QString>

#include <memory>

#include "capture/capture_load.h"
#include "capture/overlay.h"

class QThread;

namespace cl::gui {

class CaptureSession : public QObject {
  Q_OBJECT
 public:
  explicit CaptureSession(QObject* parent = nullptr);
  // Waits for a load in progress (reading cannot be interrupted; its result is dropped).
  ~CaptureSession() override;

  // Starts reading and analysing `file`; opened() or failed() follows.
  void open(const QString& file);
  bool busy() const { return loading_ != 0; }
  // Back to the simulated run (the capture is dropped).
  void close();
  ShownCapturePtr shown() const { return shown_; }
  // The loaded scenario's latest run (null: none).
  void setSimulated(const RunOutputPtr& sim);
  RunOutputPtr simulated() const { return sim_; }
  // View > Simulated overlay: hidden overlays are not computed.
  void setOverlayVisible(bool on);
  bool overlayVisible() const { return overlayOn_; }
  // The overlay shown (null when hidden, without a capture or without a run).
  OverlayPtr overlay() const { return overlay_; }

 signals:
  void stage(const QString& file, const QString& what);
  void opened(const ShownCapturePtr& shown);
  void failed(const QString& message);
  void closed();
  void overlayChanged(const OverlayPtr& overlay);

 private:
  void deliver(quint64 generation, const ShownCapturePtr& shown, const QString& error);
  void updateOverlay();

  ShownCapturePtr shown_;
  RunOutputPtr sim_;
  OverlayPtr overlay_;
  bool overlayOn_ = true;
  quint64 generation_ = 0;  // of the newest open()
  int loading_ = 0;         // loads still running
  std::vector<QThread*> threads_;
};

}  // namespace cl::gui
