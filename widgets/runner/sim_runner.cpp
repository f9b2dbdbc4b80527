#include "runner/sim_runner.h"

#include "runner/sim_worker.h"

namespace cl::gui {

SimRunner::SimRunner(QObject* parent) : QObject(parent), box_(std::make_shared<Mailbox>()) {
  qRegisterMetaType<RunOutputPtr>("cl::gui::RunOutputPtr");
  qRegisterMetaType<RunFailure>("cl::gui::RunFailure");
  thread_.setObjectName("contourlab-sim");
  worker_ = new SimWorker(box_);
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(worker_, &SimWorker::finished, this, &SimRunner::onFinished, Qt::QueuedConnection);
  connect(worker_, &SimWorker::failed, this, &SimRunner::onFailed, Qt::QueuedConnection);
  connect(worker_, &SimWorker::progressed, this, [this](quint64 id, double f) {
    if (id == lastSubmitted_) emit progress(f);
  }, Qt::QueuedConnection);
  thread_.start();
}

SimRunner::~SimRunner() {
  box_->cancelAll();
  thread_.quit();
  thread_.wait();
}

quint64 SimRunner::submit(const Scenario& s, std::shared_ptr<const geo::Curve> pathHint) {
  const bool wasBusy = busy();
  RunRequest req;
  req.id = ++lastSubmitted_;
  req.scenario = s;
  req.path = std::move(pathHint);
  req.submitted = Clock::now();
  box_->post(std::move(req));
  QMetaObject::invokeMethod(worker_, &SimWorker::drain, Qt::QueuedConnection);
  if (!wasBusy) emit busyChanged(true);
  return lastSubmitted_;
}

void SimRunner::cancel() {
  if (!busy()) return;
  box_->cancelAll();
  RunFailure f;
  f.id = lastSubmitted_;
  f.kind = RunFailure::Kind::Cancelled;
  f.message = "cancelled";
  setEnded(lastSubmitted_);
  emit runFailed(f);
}

void SimRunner::hold() { box_->setHeld(true); }

void SimRunner::release() {
  box_->setHeld(false);
  QMetaObject::invokeMethod(worker_, &SimWorker::drain, Qt::QueuedConnection);
}

void SimRunner::setEnded(quint64 id) {
  if (id <= endedId_) return;
  const bool wasBusy = busy();
  endedId_ = id;
  if (wasBusy && !busy()) emit busyChanged(false);
}

void SimRunner::onFinished(const RunOutputPtr& out) {
  const quint64 id = out->id;
  if (id > shownId_) {
    shownId_ = id;
    latest_ = out;
    emit resultReady(out);
  }
  // Everything up to this id is settled: older requests were dropped or cancelled.
  setEnded(id);
}

void SimRunner::onFailed(const RunFailure& f) {
  if (f.id != lastSubmitted_ || f.id <= endedId_) return;
  setEnded(f.id);
  emit runFailed(f);
}

}  // namespace cl::gui
