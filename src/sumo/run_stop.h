#pragma once

#include <atomic>
#include <functional>
#include <string>

namespace hypark {

class SumoBridge;

/// Asks a running scenario to stop: returns why (e.g. "SIGTERM"), or "" to go
/// on. It is asked before every simulation step and after every plan, so a
/// run stops at the next step boundary.
using StopCheck = std::function<std::string()>;

/// How a run is stopped from outside (by a signal handler, say).
struct RunStop {
  StopCheck check;
  /// Set when a stop is asked for: a plan in progress gives up at its next
  /// look at the time budget instead of running to its end (optional).
  const std::atomic<bool>* cancel_planning{nullptr};
};

/// Thrown at a step boundary when the run was asked to stop; ends the run
/// with status interrupted.
struct StopRequested {
  std::string reason;
};

/// The simulation steps of one run: each asks the run's stop check first, so
/// every part of the run (waiting, driving, the hand-back) stops the same way.
class RunStepper {
 public:
  RunStepper(SumoBridge& sumo, const RunStop& stop) : sumo_(&sumo), stop_(&stop) {}

  /// Throws StopRequested ("<why> at t = ... s") when the stop check asks to stop.
  void checkStop() const;
  /// checkStop, then one simulation step.
  void step();
  SumoBridge& sumo() const { return *sumo_; }

 private:
  SumoBridge* sumo_;
  const RunStop* stop_;
};

}  // namespace hypark
