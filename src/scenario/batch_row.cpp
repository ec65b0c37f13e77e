#include "scenario/batch_row.h"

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

}  // namespace hypark
