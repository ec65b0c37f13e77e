#include "scenario/batch_row.h"

#include <algorithm>
#include <utility>

namespace hypark {

namespace {

constexpr std::string_view kCrashed = "crashed";
constexpr std::string_view kTimeout = "timeout";

}  // namespace

std::string BatchRow::status() const {
  switch (abort) {
    case RunAbort::Crashed:
      return std::string(kCrashed);
    case RunAbort::Timeout:
      return std::string(kTimeout);
    case RunAbort::None:
      break;
  }
  return toString(outcome.status);
}

bool BatchRow::setStatus(std::string_view text) {
  if (text == kCrashed || text == kTimeout) {
    abort = text == kCrashed ? RunAbort::Crashed : RunAbort::Timeout;
    outcome.status = RunStatus::Error;
    return true;
  }
  const std::optional<RunStatus> s = runStatusFromString(text);
  if (!s) return false;
  abort = RunAbort::None;
  outcome.status = *s;
  return true;
}

void BatchRow::setLotOutcome(const LotOutcome& run) {
  outcome = RunOutcome{};
  outcome.plan_ms = run.plan_ms;
  outcome.collisions_hypark = run.collisions_hypark;
  outcome.collisions_sumo = run.collisions_sumo;
  outcome.status = run.status;
  outcome.reason = run.reason;
  const int maneuvers = run.maneuvers_done + run.maneuvers_failed;
  const std::string failed =
      std::to_string(run.maneuvers_failed) + " of " + std::to_string(maneuvers) + " maneuvers failed";
  if (run.status != RunStatus::Parked) {
    // Stopped before its end: that is what the row says first.
  } else if (run.collisions_hypark > 0 || run.collisions_sumo > 0) {
    outcome.status = RunStatus::Collision;
    outcome.reason = std::to_string(run.collisions_hypark) + " collisions (hypark), " +
                     std::to_string(run.collisions_sumo) + " (SUMO); " + failed;
  } else if (run.maneuvers_failed > 0) {
    const auto first = std::find_if(run.maneuvers.begin(), run.maneuvers.end(),
                                    [](const LotManeuver& m) { return !succeeded(m.outcome.status); });
    // A failure the maneuver list does not show (a lot figure without its
    // maneuvers) is still no success.
    outcome.status = first != run.maneuvers.end() ? first->outcome.status : RunStatus::Blocked;
    outcome.reason = failed;
    if (first != run.maneuvers.end())
      outcome.reason += "; first " + first->vehicle + " " + first->kind + ": " + toString(first->outcome.status) +
                        (first->outcome.reason.empty() ? "" : " (" + first->outcome.reason + ")");
  } else {
    outcome.reason = std::to_string(run.maneuvers_done) + " maneuvers done";
  }
  setLotFigures(run);
}

void BatchRow::setLotFigures(LotOutcome figures) {
  figures.maneuvers.clear();
  figures.status = outcome.status;
  figures.reason = outcome.reason;
  figures.plan_ms = outcome.plan_ms;
  figures.collisions_hypark = outcome.collisions_hypark;
  figures.collisions_sumo = outcome.collisions_sumo;
  lot = std::move(figures);
}

}  // namespace hypark
