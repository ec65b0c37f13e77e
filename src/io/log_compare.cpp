#include "io/log_compare.h"

#include <google/protobuf/util/message_differencer.h>

#include <sstream>

#include "io/log_reader.h"
#include "proto/hypark.pb.h"

namespace hypark {

namespace {

// What differs between two runs of the same inputs on any machine: how
// long things took.
void clearWallClock(pb::LogRecord& r) {
  if (r.has_plan()) {
    r.mutable_plan()->mutable_result()->clear_plan_ms();
    r.mutable_plan()->mutable_result()->clear_timings();
  }
  if (r.has_outcome()) r.mutable_outcome()->clear_plan_ms();
}

std::string kindOf(const pb::LogRecord& r) {
  const auto* field = pb::LogRecord::descriptor()->FindFieldByNumber(static_cast<int>(r.record_case()));
  return field ? field->name() : std::string("empty");
}

std::string where(const pb::LogRecord& r, std::size_t index) {
  std::string w = "record " + std::to_string(index) + " (" + kindOf(r);
  if (r.has_vehicle() && !r.vehicle().empty()) w += ", car " + r.vehicle();
  return w + ")";
}

// The first line of what the differencer reports, e.g. "modified: step.reported.x: 28.88 -> 14.44".
std::string firstFieldDifference(const pb::LogRecord& logged, const pb::LogRecord& replayed) {
  std::string report;
  google::protobuf::util::MessageDifferencer d;
  d.ReportDifferencesToString(&report);
  d.Compare(logged, replayed);
  std::istringstream lines(report);
  std::string first;
  std::getline(lines, first);
  // "modified: FIELD: A -> B" reads, in the replay's words, as the log having A and the replay B.
  const std::string kModified = "modified: ";
  if (first.rfind(kModified, 0) == 0) {
    const std::string rest = first.substr(kModified.size());
    const std::size_t colon = rest.find(": ");
    const std::size_t arrow = rest.rfind(" -> ");
    if (colon != std::string::npos && arrow != std::string::npos && arrow > colon)
      return rest.substr(0, colon) + ": the log has " + rest.substr(colon + 2, arrow - colon - 2) + ", the replay " +
             rest.substr(arrow + 4);
  }
  return first;
}

}  // namespace

LogComparison compareRunLogs(const std::string& logged_path, const std::string& replayed_path) {
  LogReadResult logged = readLog(logged_path);
  LogReadResult replayed = readLog(replayed_path);
  LogComparison out;
  const std::size_t n = std::min(logged.records.size(), replayed.records.size());
  for (std::size_t i = 1; i < n; ++i, ++out.records_compared) {
    pb::LogRecord& a = logged.records[i];
    pb::LogRecord& b = replayed.records[i];
    clearWallClock(a);
    clearWallClock(b);
    if (google::protobuf::util::MessageDifferencer::Equals(a, b)) continue;
    out.first_difference = where(a, i) + ": " + firstFieldDifference(a, b);
    return out;
  }
  if (logged.records.size() == replayed.records.size()) return out;
  const bool log_longer = logged.records.size() > replayed.records.size();
  const pb::LogRecord& extra = log_longer ? logged.records[n] : replayed.records[n];
  out.first_difference = std::string(log_longer ? "the replay" : "the log") + " ends after " + std::to_string(n - 1) +
                         " records; the " + (log_longer ? "log" : "replay") + " goes on with " + where(extra, n);
  return out;
}

}  // namespace hypark
