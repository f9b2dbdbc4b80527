#include "runner/mailbox.h"

namespace cl::gui {

void Mailbox::post(RunRequest req) {
  std::lock_guard<std::mutex> lock(m_);
  pending_ = std::move(req);
  if (runningId_ == 0) return;
  const double f = progress_.load(std::memory_order_relaxed);
  const double elapsed =
      std::chrono::duration<double, std::milli>(Clock::now() - runningSince_).count();
  // Remaining time from the rate so far; only a run nearly done may finish.
  const double remaining = f > 0 ? elapsed * (1.0 - f) / f : 1e300;
  if (f < 0.5 || remaining > kLetFinishMs) cancel_.store(true, std::memory_order_relaxed);
}

void Mailbox::cancelAll() {
  std::lock_guard<std::mutex> lock(m_);
  pending_.reset();
  if (runningId_ != 0) cancel_.store(true, std::memory_order_relaxed);
}

std::optional<RunRequest> Mailbox::take() {
  std::lock_guard<std::mutex> lock(m_);
  if (!pending_ || held_) return std::nullopt;
  std::optional<RunRequest> out = std::move(pending_);
  pending_.reset();
  runningId_ = out->id;
  runningSince_ = Clock::now();
  progress_.store(0.0, std::memory_order_relaxed);
  cancel_.store(false, std::memory_order_relaxed);
  return out;
}

void Mailbox::finishRunning() {
  std::lock_guard<std::mutex> lock(m_);
  runningId_ = 0;
}

void Mailbox::setHeld(bool held) {
  std::lock_guard<std::mutex> lock(m_);
  held_ = held;
}

bool Mailbox::hasPending() {
  std::lock_guard<std::mutex> lock(m_);
  return pending_.has_value();
}

}  // namespace cl::gui
