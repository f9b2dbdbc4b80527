#include "capture/capture_session.h"

#include <QMetaObject>
#include <QThread>

#include <exception>

#include "util/error.h"

namespace cl::gui {

CaptureSession::CaptureSession(QObject* parent) : QObject(parent) {}

CaptureSession::~CaptureSession() {
  for (QThread* t : threads_) {
    t->wait();
    delete t;
  }
}

void CaptureSession::open(const QString& file) {
  const quint64 gen = ++generation_;
  ++loading_;
  // The worker only reads and analyses; it hands its result back by a queued call.
  QThread* t = QThread::create([this, file, gen]() {
    ShownCapturePtr shown;
    QString error;
    try {
      shown = loadCapture(file, [&](const QString& what) {
        QMetaObject::invokeMethod(this, [this, file, what, gen]() {
          if (gen == generation_) emit stage(file, what);
        }, Qt::QueuedConnection);
      });
    } catch (const InputError& e) {
      error = QString::fromStdString(e.formatted());
    } catch (const std::bad_alloc&) {
      error = "error: " + file + ": not enough memory to load this capture";
    } catch (const std::exception& e) {
      error = "error: " + file + ": " + QString::fromUtf8(e.what());
    }
    QMetaObject::invokeMethod(this, [this, gen, shown, error]() { deliver(gen, shown, error); },
                              Qt::QueuedConnection);
  });
  threads_.push_back(t);
  t->start();
}

void CaptureSession::deliver(quint64 generation, const ShownCapturePtr& shown, const QString& error) {
  --loading_;
  // Finished threads are reaped here (the one that called has ended its lambda).
  for (auto it = threads_.begin(); it != threads_.end();) {
    if ((*it)->isFinished()) {
      delete *it;
      it = threads_.erase(it);
    } else {
      ++it;
    }
  }
  if (generation != generation_) return;  // a newer open() superseded this one
  if (!shown) {
    emit failed(error);
    return;
  }
  shown_ = shown;
  updateOverlay();
  emit opened(shown_);
}

void CaptureSession::close() {
  ++generation_;  // a load still running is dropped
  if (!shown_) return;
  shown_.reset();
  overlay_.reset();
  emit overlayChanged(nullptr);
  emit closed();
}

void CaptureSession::setSimulated(const RunOutputPtr& sim) {
  sim_ = sim;
  if (shown_) {
    updateOverlay();
    emit overlayChanged(overlay_);
  }
}

void CaptureSession::setOverlayVisible(bool on) {
  if (on == overlayOn_) return;
  overlayOn_ = on;
  updateOverlay();
  if (shown_) emit overlayChanged(overlay_);
}

void CaptureSession::updateOverlay() {
  overlay_ = shown_ && overlayOn_ ? makeOverlay(*shown_->output, sim_) : nullptr;
}

}  // namespace cl::gui
