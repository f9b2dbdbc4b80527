// The one-slot mailbox between the GUI thread and the simulation worker.
//
// Newest wins: the GUI overwrites the pending request; the worker takes whatever is
// pending when it is free, so intermediate edits are dropped without ever running.
// The run in progress is cancelled (SimOptions::cancel, checked between chunks of
// samples) when a newer request arrives, unless it is about to finish anyway: a run
// past half-way whose remaining time is estimated below kLetFinishMs goes on, so a
// continuous slider drag still shows frames instead of cancelling every run.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>

#include "runner/run_types.h"

namespace cl::gui {

class Mailbox {
 public:
  static constexpr double kLetFinishMs = 40.0;

  // GUI thread: replaces the pending request and cancels a stale run in progress.
  void post(RunRequest req);
  // GUI thread: drops the pending request and cancels the run in progress.
  void cancelAll();
  // Worker: takes the pending request (if any) and marks it running.
  std::optional<RunRequest> take();
  // Worker: the running request has ended (any way).
  void finishRunning();
  // Worker: progress of the running request in [0, 1].
  void setProgress(double f) { progress_.store(f, std::memory_order_relaxed); }

  const std::atomic<bool>* cancelFlag() const { return &cancel_; }
  bool hasPending();
  // While held the worker takes nothing (posts still replace the pending request),
  // so what a burst of posts leaves to run does not depend on thread timing.
  void setHeld(bool held);

 private:
  std::mutex m_;
  std::optional<RunRequest> pending_;
  std::uint64_t runningId_ = 0;
  Clock::time_point runningSince_;
  bool held_ = false;
  std::atomic<bool> cancel_{false};
  std::atomic<double> progress_{0.0};
};

}  // namespace cl::gui
