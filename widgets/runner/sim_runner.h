// The GUI side of live simulation: owns the worker thread, posts the newest
// scenario snapshot, and forwards only results that are newer than anything shown.
#pragma once

#include <QObject>
#include <QThread>

#include <memory>

#include "runner/mailbox.h"
#include "runner/run_types.h"

namespace cl::gui {

class SimWorker;

class SimRunner : public QObject {
  Q_OBJECT
 public:
  explicit SimRunner(QObject* parent = nullptr);
  // Interrupts the running job, quits the thread and waits for it.
  ~SimRunner() override;

  // Posts a run of `s`; returns its id. `pathHint` is a path already built for
  // exactly s.path (saves re-reading a file), or null.
  quint64 submit(const Scenario& s, std::shared_ptr<const geo::Curve> pathHint = {});
  // Stops the running job and drops the pending one (the Cancel button).
  void cancel();
  // hold(): the worker starts nothing new until release(); submits meanwhile
  // only replace the pending request, so release() runs the newest one alone.
  // Tests use it to make "stale edits are dropped" independent of timing.
  void hold();
  void release();

  bool busy() const { return endedId_ < lastSubmitted_; }
  quint64 lastSubmitted() const { return lastSubmitted_; }
  const RunOutputPtr& latest() const { return latest_; }

 signals:
  void resultReady(cl::gui::RunOutputPtr out);
  // Only for the newest request: stale runs that were cancelled are silent.
  void runFailed(cl::gui::RunFailure failure);
  void progress(double fraction);
  void busyChanged(bool busy);

 private:
  void onFinished(const RunOutputPtr& out);
  void onFailed(const RunFailure& f);
  void setEnded(quint64 id);

  std::shared_ptr<Mailbox> box_;
  QThread thread_;
  SimWorker* worker_ = nullptr;  // lives on thread_
  quint64 lastSubmitted_ = 0;
  quint64 endedId_ = 0;
  quint64 shownId_ = 0;
  RunOutputPtr latest_;
};

}  // namespace cl::gui
