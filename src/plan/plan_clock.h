#pragma once

#include <atomic>
#include <chrono>

namespace hypark {

/// The planner's clock: deadlines and phase timings (monotonic).
using Clock = std::chrono::steady_clock;

/// When a planning query gives up: the end of its time budget, or sooner when
/// `cancel` (optional) is set, e.g. by a signal handler stopping a run (a
/// lock-free std::atomic<bool> may be set there). Checked wherever the
/// planner looks at its time budget: between lazy iterations, roadmap rounds
/// and hybridization rounds.
class Deadline {
 public:
  // Implicit: a plain time point is a deadline that cannot be cancelled.
  Deadline(Clock::time_point at, const std::atomic<bool>* cancel = nullptr) : at_(at), cancel_(cancel) {}  // NOLINT
  bool cancelled() const { return cancel_ != nullptr && cancel_->load(std::memory_order_relaxed); }
  bool passed() const { return cancelled() || Clock::now() > at_; }

 private:
  Clock::time_point at_;
  const std::atomic<bool>* cancel_;
};

/// Milliseconds of wall time since `t0`.
inline double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace hypark
