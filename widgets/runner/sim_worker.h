// The simulation worker: lives on its own QThread, takes the newest request from
// the mailbox, runs it and hands the result back by queued signal. The GUI thread
// never simulates (DESIGN.md, "worker object + newest-wins").
#pragma once

#include <QObject>

#include <memory>

#include "runner/mailbox.h"
#include "runner/run_types.h"

namespace cl::gui {

class SimWorker : public QObject {
  Q_OBJECT
 public:
  explicit SimWorker(std::shared_ptr<Mailbox> box, QObject* parent = nullptr);

 public slots:
  // Runs pending requests until the mailbox is empty. Invoked (queued) once per
  // post; extra invocations find nothing to do and return at once.
  void drain();

 signals:
  void started(quint64 id);
  void progressed(quint64 id, double fraction);
  void finished(cl::gui::RunOutputPtr out);
  void failed(cl::gui::RunFailure failure);

 private:
  RunOutputPtr run(const RunRequest& req);
  std::shared_ptr<const geo::Curve> pathFor(const RunRequest& req, std::vector<std::string>& warnings);

  std::shared_ptr<Mailbox> box_;
  // The last path built, reused while the scenario's path object stays the same
  // (tuning a gain must not re-read a G-code file).
  Json cachedJson_;
  std::string cachedBaseDir_;
  std::shared_ptr<const geo::Curve> cachedPath_;
  std::vector<geo::Vec3> cachedPolyline_;
  std::vector<std::string> cachedWarnings_;
};

}  // namespace cl::gui
