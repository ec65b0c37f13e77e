#include "io/log_json.h"

#include <google/protobuf/util/json_util.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "core/number_format.h"

namespace hypark {

namespace {

std::string orDash(const std::string& s) { return s.empty() ? "-" : s; }

}  // namespace

std::string recordToJson(const pb::LogRecord& record, bool pretty) {
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = pretty;
  options.always_print_primitive_fields = true;
  options.preserve_proto_field_names = true;
  std::string json;
  const auto status = google::protobuf::util::MessageToJsonString(record, &json, options);
  // Only a message that is not a hypark message could fail here.
  if (!status.ok()) throw std::runtime_error("cannot convert log record to JSON: " + status.ToString());
  // Pretty output ends with a newline, one-line output does not: make both end alike.
  while (!json.empty() && json.back() == '\n') json.pop_back();
  return json;
}

namespace {

constexpr double kPi = 3.14159265358979323846;

/// "(x, y, heading deg)" of a rear-axle pose.
std::string pose(const pb::Pose2& p) {
  // Appended piece by piece: `"(" + std::string` trips GCC 12's -Wrestrict false positive.
  std::string out = "(";
  out += fixedNumber(p.x(), 2);
  out += ", ";
  out += fixedNumber(p.y(), 2);
  out += ", ";
  out += fixedNumber(p.theta() * 180.0 / kPi, 1);
  out += " deg)";
  return out;
}

std::string joined(const google::protobuf::RepeatedPtrField<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

/// Step events are listed with their times up to this many; the rest are counted.
constexpr int kMaxEventsListed = 20;

}  // namespace

namespace {

/// A whole-lot log: after the usual counts, one line per car (in the order
/// it first appears) with each of its maneuvers' outcome, in order.
std::string lotSummary(const LogReadResult& log) {
  std::vector<std::string> order;
  std::map<std::string, std::string> lines;
  std::map<std::string, int> steps;
  for (const pb::LogRecord& r : log.records) {
    if (!r.has_vehicle()) continue;
    const std::string& v = r.vehicle();
    if (!lines.count(v)) order.push_back(v);
    std::string& line = lines[v];
    if (r.has_take_over())
      line += std::string(line.empty() ? "" : "; ") + "taken over at t " + fixedNumber(r.take_over().t_s(), 2) +
              " s for " + orDash(r.take_over().goal_description());
    if (r.has_step()) ++steps[v];
    if (r.has_outcome()) {
      const pb::Outcome& o = r.outcome();
      line += ": " + orDash(o.status()) + " (" + o.goal_kind() + ", " + fixedNumber(o.maneuver_s(), 2) + " s, " +
              fixedNumber(o.length_m(), 2) + " m, " + std::to_string(o.cusps()) + " cusps" +
              (o.reason().empty() ? "" : ", " + o.reason()) + ")";
    }
  }
  std::string out = "cars: " + std::to_string(order.size()) + "\n";
  for (const std::string& v : order) out += "  " + v + " (" + std::to_string(steps[v]) + " steps): " + lines[v] + "\n";
  return out;
}

}  // namespace

std::string summarizeLog(const LogReadResult& log) {
  if (std::any_of(log.records.begin(), log.records.end(), [](const pb::LogRecord& r) { return r.has_vehicle(); })) {
    std::string out;
    for (const pb::LogRecord& r : log.records)
      if (r.has_header()) {
        const pb::Header& h = r.header();
        out += "header: format " + std::to_string(h.format_version()) + ", hypark " + orDash(h.hypark_version()) +
               ", sumo " + orDash(h.sumo_version()) + ", created " + orDash(h.created_utc()) + "\n";
        out += "  command line: " + orDash(joined(h.command_line())) + "\n";
        if (h.has_scenario())
          out +=
              "  scenario: " + orDash(h.scenario().name()) + ", seed " + std::to_string(h.seed()) + " (a whole lot)\n";
      }
    out += "records: " + std::to_string(log.records.size()) + "\n";
    out += lotSummary(log);
    if (log.truncated_tail) out += "warning: " + log.warning + "\n";
    return out;
  }
  std::string out;
  // The header lines come first, the per-record lines after the counts, in file order.
  std::string details;
  int counts[16] = {};  // by LogRecord::RecordCase
  bool run_log = false;
  std::string events;
  int events_listed = 0, events_more = 0;
  double first_step_t = 0.0, last_step_t = 0.0;
  int steps = 0, sumo_driven = 0;
  auto flushSteps = [&] {
    if (steps == 0) return;
    details += "  steps: " + std::to_string(steps) + ", t " + fixedNumber(first_step_t, 2) + " to " +
               fixedNumber(last_step_t, 2) + " s" +
               (sumo_driven > 0 ? " (" + std::to_string(sumo_driven) + " driven by SUMO after the hand-back)" : "") +
               "\n";
    if (!events.empty() || events_more > 0)
      details +=
          "  events: " + events + (events_more > 0 ? ", and " + std::to_string(events_more) + " more" : "") + "\n";
    steps = sumo_driven = events_listed = events_more = 0;
    events.clear();
  };
  for (const pb::LogRecord& r : log.records) {
    const int kind = static_cast<int>(r.record_case());
    if (kind >= 0 && kind < 16) ++counts[kind];
    // One steps line per run, just before its outcome (or the next run's header).
    if (r.has_header() || r.has_outcome()) flushSteps();
    switch (r.record_case()) {
      case pb::LogRecord::kHeader: {
        const pb::Header& h = r.header();
        out += "header: format " + std::to_string(h.format_version()) + ", hypark " + orDash(h.hypark_version()) +
               ", protobuf " + orDash(h.protobuf_version()) + ", sumo " + orDash(h.sumo_version()) + ", created " +
               orDash(h.created_utc()) + "\n";
        out += "  command line: " + orDash(joined(h.command_line())) + "\n";
        run_log = run_log || h.has_scenario();
        if (h.has_scenario() || h.seed() != 0) {
          out += "  scenario: " + (h.has_scenario() ? orDash(h.scenario().name()) : std::string("-")) + ", seed " +
                 std::to_string(h.seed()) + "\n";
        }
        if (h.sumo_args_size() > 0) out += "  sumo options: " + joined(h.sumo_args()) + "\n";
        break;
      }
      case pb::LogRecord::kWorld:
        break;
      case pb::LogRecord::kPlan: {
        const pb::PlanResult& res = r.plan().result();
        details += "  plan " + orDash(r.plan().request().name());
        if (run_log) details += " at t " + fixedNumber(r.plan().t_s(), 2) + " s";
        details += ": " + orDash(res.status());
        // An unsolved query has no path: a length of 0 would read as a result.
        if (res.solved())
          details += ", length " + fixedNumber(res.metrics().length_m(), 2) + " m, cusps " +
                     std::to_string(res.metrics().cusps());
        else
          details += ", length -, cusps -";
        details += ", plan " + fixedNumber(res.plan_ms(), 1) + " ms";
        if (!res.solved() && !res.reason().empty()) details += " (" + res.reason() + ")";
        details += "\n";
        break;
      }
      case pb::LogRecord::kTakeOver: {
        const pb::TakeOver& t = r.take_over();
        details += "  take_over at t " + fixedNumber(t.t_s(), 2) + " s: start " + pose(t.start()) + ", " +
                   fixedNumber(t.speed_mps(), 2) + " m/s" + (t.was_parked() ? ", parked" : "") + "; goal " +
                   pose(t.goal()) + " " + orDash(t.goal_description()) + "\n";
        break;
      }
      case pb::LogRecord::kTrajectory:
        break;
      case pb::LogRecord::kStep: {
        const pb::Step& s = r.step();
        if (steps == 0) first_step_t = s.t_s();
        last_step_t = s.t_s();
        ++steps;
        if (s.sumo_driven()) ++sumo_driven;
        for (const std::string& e : s.events()) {
          if (events_listed >= kMaxEventsListed) {
            ++events_more;
            continue;
          }
          events += (events.empty() ? "" : ", ") + fixedNumber(s.t_s(), 2) + " " + e;
          ++events_listed;
        }
        break;
      }
      case pb::LogRecord::kOutcome: {
        const pb::Outcome& o = r.outcome();
        details += "  outcome: " + orDash(o.status()) + ", length " + fixedNumber(o.length_m(), 2) + " m, cusps " +
                   std::to_string(o.cusps()) + ", maneuver " + fixedNumber(o.maneuver_s(), 2) + " s, yield " +
                   fixedNumber(o.yield_s(), 2) + " s, replans " + std::to_string(o.replans()) + ", collisions " +
                   std::to_string(o.collisions_hypark()) + " hypark / " + std::to_string(o.collisions_sumo()) +
                   " sumo, final error " + fixedNumber(o.final_pos_err_m(), 2) + " m / " +
                   fixedNumber(o.final_heading_err_deg(), 1) + " deg";
        if (!o.reason().empty()) details += " (" + o.reason() + ")";
        details += "\n";
        break;
      }
      case pb::LogRecord::RECORD_NOT_SET:
        break;
    }
  }
  flushSteps();
  using R = pb::LogRecord;
  out += "records: " + std::to_string(log.records.size()) + " (" + std::to_string(counts[R::kHeader]) + " header, " +
         std::to_string(counts[R::kWorld]) + " world, " + std::to_string(counts[R::kPlan]) + " plan, " +
         std::to_string(counts[R::kTakeOver]) + " take_over, " + std::to_string(counts[R::kTrajectory]) +
         " trajectory, " + std::to_string(counts[R::kStep]) + " step, " + std::to_string(counts[R::kOutcome]) +
         " outcome)\n";
  out += details;
  if (run_log && counts[R::kOutcome] == 0) out += "  outcome: - (the log ends before the run's outcome)\n";
  if (log.truncated_tail) out += "warning: " + log.warning + "\n";
  return out;
}

}  // namespace hypark
