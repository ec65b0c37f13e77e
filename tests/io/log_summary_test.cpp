// summarizeLog on run-log records built by hand: every line it writes for
// the take-over, the plans of a run, the steps and their events, the outcome,
// and a run log that ends before its outcome.
#include <gtest/gtest.h>

#include <string>

#include "io/log_json.h"
#include "io/log_reader.h"

namespace hypark {
namespace {

pb::LogRecord header(const std::string& scenario, std::uint64_t seed) {
  pb::LogRecord r;
  pb::Header* h = r.mutable_header();
  h->set_format_version(1);
  h->set_hypark_version("0.1.0");
  h->add_command_line("hypark");
  h->add_command_line("run");
  if (!scenario.empty()) h->mutable_scenario()->set_name(scenario);
  h->set_seed(seed);
  h->add_sumo_args("-c");
  h->add_sumo_args("lot.sumocfg");
  return r;
}

pb::LogRecord takeOver() {
  pb::LogRecord r;
  pb::TakeOver* t = r.mutable_take_over();
  t->set_t_s(3.1);
  t->mutable_start()->set_x(20.24);
  t->mutable_start()->set_theta(-1e-9);  // prints as 0.0, not -0.0
  t->set_speed_mps(1.5);
  t->mutable_goal()->set_x(34.3);
  t->mutable_goal()->set_y(7.01);
  t->mutable_goal()->set_theta(-1.5707963267948966);
  t->set_goal_description("north_row:7");
  return r;
}

pb::LogRecord plan(double t_s, bool solved) {
  pb::LogRecord r;
  r.mutable_plan()->mutable_request()->set_name("lot");
  r.mutable_plan()->set_t_s(t_s);
  pb::PlanResult* res = r.mutable_plan()->mutable_result();
  res->set_solved(solved);
  res->set_status(solved ? "solved" : "no_path");
  if (!solved) res->set_reason("boxed in");
  res->mutable_metrics()->set_length_m(23.317);
  res->mutable_metrics()->set_cusps(2);
  res->set_plan_ms(140.54);
  return r;
}

pb::LogRecord step(double t_s, std::initializer_list<const char*> events, bool sumo_driven = false) {
  pb::LogRecord r;
  r.mutable_step()->set_t_s(t_s);
  r.mutable_step()->set_sumo_driven(sumo_driven);
  for (const char* e : events) r.mutable_step()->add_events(e);
  return r;
}

pb::LogRecord outcome(const std::string& status, const std::string& reason) {
  pb::LogRecord r;
  pb::Outcome* o = r.mutable_outcome();
  o->set_status(status);
  o->set_reason(reason);
  o->set_length_m(24.2936);
  o->set_cusps(4);
  o->set_maneuver_s(32.1);
  o->set_yield_s(9.1);
  o->set_replans(1);
  o->set_collisions_hypark(2);
  o->set_collisions_sumo(1);
  o->set_final_pos_err_m(0.031);
  o->set_final_heading_err_deg(1.26);
  return r;
}

LogReadResult runLog() {
  LogReadResult log;
  log.records = {header("perpendicular_lot", 7), takeOver(), plan(3.1, true)};
  log.records.push_back([] {
    pb::LogRecord r;
    r.mutable_world()->set_t_s(3.1);
    return r;
  }());
  log.records.push_back([] {
    pb::LogRecord r;
    r.mutable_trajectory()->set_t_s(3.1);
    return r;
  }());
  log.records.push_back(step(3.2, {"resume"}));
  log.records.push_back(step(12.8, {"yield through_1"}));
  log.records.push_back(plan(21.7, false));
  log.records.push_back(step(21.8, {"replan", "collision static"}));
  log.records.push_back(step(21.9, {}, true));
  log.records.push_back(outcome("collision", "2 collision(s) by hypark's checker, 1 reported by SUMO"));
  return log;
}

void expectLine(const std::string& summary, const std::string& line) {
  EXPECT_NE(("\n" + summary).find("\n" + line + "\n"), std::string::npos) << summary << "\nlacks the line: " << line;
}

TEST(LogSummary, RunLogLines) {
  const std::string s = summarizeLog(runLog());
  expectLine(s, "  command line: hypark run");
  expectLine(s, "  scenario: perpendicular_lot, seed 7");
  expectLine(s, "  sumo options: -c lot.sumocfg");
  expectLine(s, "records: 11 (1 header, 1 world, 2 plan, 1 take_over, 1 trajectory, 4 step, 1 outcome)");
  expectLine(s,
             "  take_over at t 3.10 s: start (20.24, 0.00, 0.0 deg), 1.50 m/s; goal (34.30, 7.01, -90.0 deg) "
             "north_row:7");
  expectLine(s, "  plan lot at t 3.10 s: solved, length 23.32 m, cusps 2, plan 140.5 ms");
  expectLine(s, "  plan lot at t 21.70 s: no_path, length -, cusps -, plan 140.5 ms (boxed in)");
  expectLine(s, "  steps: 4, t 3.20 to 21.90 s (1 driven by SUMO after the hand-back)");
  expectLine(s, "  events: 3.20 resume, 12.80 yield through_1, 21.80 replan, 21.80 collision static");
  expectLine(s,
             "  outcome: collision, length 24.29 m, cusps 4, maneuver 32.10 s, yield 9.10 s, replans 1, "
             "collisions 2 hypark / 1 sumo, final error 0.03 m / 1.3 deg "
             "(2 collision(s) by hypark's checker, 1 reported by SUMO)");
  EXPECT_EQ(s.find("warning"), std::string::npos) << s;
  // Header and counts first, then the records in file order, the outcome last.
  EXPECT_LT(s.find("records: "), s.find("  take_over"));
  EXPECT_LT(s.find("  take_over"), s.find("  plan lot at t 3.10"));
  EXPECT_LT(s.find("  plan lot at t 21.70"), s.find("  steps: "));
  EXPECT_LT(s.find("  events: "), s.find("  outcome: "));
}

TEST(LogSummary, RunLogWithoutOutcomeSaysSoAndWarnsOfTheCut) {
  LogReadResult log = runLog();
  log.records.pop_back();
  log.truncated_tail = true;
  log.warning = "run.log: last record at byte 900 is truncated";
  const std::string s = summarizeLog(log);
  expectLine(s, "records: 10 (1 header, 1 world, 2 plan, 1 take_over, 1 trajectory, 4 step, 0 outcome)");
  expectLine(s, "  outcome: - (the log ends before the run's outcome)");
  const std::string last = "warning: run.log: last record at byte 900 is truncated\n";
  ASSERT_GE(s.size(), last.size());
  EXPECT_EQ(s.substr(s.size() - last.size()), last) << s;
  expectLine(s, "  steps: 4, t 3.20 to 21.90 s (1 driven by SUMO after the hand-back)");
}

TEST(LogSummary, ManyEventsAreCapped) {
  LogReadResult log;
  log.records = {header("lot", 1)};
  for (int i = 0; i < 25; ++i) log.records.push_back(step(0.1 * (i + 1), {"yield car"}));
  const std::string s = summarizeLog(log);
  const std::string events = s.substr(s.find("  events: "));
  EXPECT_NE(events.find("2.00 yield car, and 5 more\n"), std::string::npos) << s;
  EXPECT_EQ(events.find("2.10 yield car"), std::string::npos) << s;
}

TEST(LogSummary, PlanLogHasNoRunLines) {
  LogReadResult log;
  log.records = {header("", 0), plan(0.0, true)};
  log.records[0].mutable_header()->clear_sumo_args();
  const std::string s = summarizeLog(log);
  expectLine(s, "records: 2 (1 header, 0 world, 1 plan, 0 take_over, 0 trajectory, 0 step, 0 outcome)");
  expectLine(s, "  plan lot: solved, length 23.32 m, cusps 2, plan 140.5 ms");
  for (const char* absent : {"scenario:", "sumo options", "take_over at", "steps:", "outcome:"})
    EXPECT_EQ(s.find(absent), std::string::npos) << absent << " in\n" << s;
}

}  // namespace
}  // namespace hypark
