// Tests of the one JSON encoding of a run's outcome (`hypark run --json`,
// read back by `hypark batch`): exact round trips and what a bad line says.
#include "io/outcome_json.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "io/input_error.h"

namespace hypark {
namespace {

/// Every field away from its default, doubles that need all their digits.
RunOutcome everyFieldSet() {
  RunOutcome o;
  o.status = RunStatus::Collision;
  o.reason = "touched \"car_3\",\nthen stopped \u00e9";
  o.goal_kind = "park_in";
  o.take_over_s = 12.1;
  o.plan_ms = 0.1 + 0.2;
  o.length_m = 1e-300;
  o.cusps = -3;
  o.maneuver_s = 2.0 / 7.0;
  o.duration_s = 1e21;
  o.final_pos_err_m = 5e-324;
  o.final_heading_err_deg = -0.0;
  o.min_clearance_m = 1.0 / 3.0;
  o.collisions_hypark = 2147483647;
  o.collisions_sumo = 2;
  o.yield_s = 4.5;
  o.replans = 4;
  o.lane_blocked_s = 0.30000000000000004;
  o.steps = 1234;
  o.max_command_err_m = 1e-9;
  o.traffic_delay_s = 12.345678901234567;
  o.vehicles_delayed = 3;
  o.max_queue = 5;
  o.live_lane_intrusion_m = 0.56;
  o.live_lane_s = 1.0 / 7.0;
  o.longest_live_lane_s = 0.1;
  return o;
}

TEST(OutcomeJson, EveryFieldRoundTripsExactly) {
  const RunOutcome o = everyFieldSet();
  EXPECT_EQ(parseOutcomeJson(outcomeJsonLine(o, "lot", 7)), o);
  EXPECT_EQ(parseOutcomeJson(outcomeJsonLine(RunOutcome{}, "", 1)), RunOutcome{});
}

TEST(OutcomeJson, EveryStatusRoundTrips) {
  for (const RunStatus s : {RunStatus::Parked, RunStatus::Exited, RunStatus::NoPlan, RunStatus::Blocked,
                            RunStatus::Collision, RunStatus::Error, RunStatus::Interrupted}) {
    RunOutcome o;
    o.status = s;
    EXPECT_EQ(parseOutcomeJson(outcomeJsonLine(o, "lot", 1)).status, s) << toString(s);
  }
}

// The line `hypark run --json` has always printed: one object, keys sorted.
TEST(OutcomeJson, TheLineKeepsItsKeys) {
  RunOutcome o;
  o.status = RunStatus::Parked;
  o.goal_kind = "park_in";
  o.cusps = 2;
  o.collisions_sumo = 1;
  EXPECT_EQ(
      outcomeJsonLine(o, "garage", 3),
      "{\"collisions\":{\"hypark\":0,\"sumo\":1},\"cusps\":2,\"duration_s\":0.0,\"final_heading_err_deg\":0.0,"
      "\"final_pos_err_m\":0.0,\"goal\":\"park_in\",\"lane_blocked_s\":0.0,\"length_m\":0.0,"
      "\"maneuver_s\":0.0,\"max_command_err_m\":0.0,\"min_clearance_m\":0.0,\"plan_ms\":0.0,\"reason\":\"\","
      "\"replans\":0,\"scenario\":\"garage\",\"seed\":3,\"status\":\"parked\",\"steps\":0,\"take_over_s\":0.0,"
      "\"traffic\":{\"delay_s\":0.0,\"live_lane_intrusion_m\":0.0,\"live_lane_s\":0.0,\"longest_live_lane_s\":0.0,"
      "\"max_queue\":0,\"vehicles_delayed\":0},\"yield_s\":0.0}");
}

TEST(OutcomeJson, MissingFieldsKeepTheDefaults) {
  const RunOutcome o = parseOutcomeJson(R"({"status": "no_plan", "cusps": 4})");
  EXPECT_EQ(o.status, RunStatus::NoPlan);
  EXPECT_EQ(o.cusps, 4);
  EXPECT_EQ(o.length_m, 0.0);
  EXPECT_EQ(parseOutcomeJson("{}").status, RunStatus::Error);
}

std::string errorOf(const std::string& line) {
  try {
    parseOutcomeJson(line);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OutcomeJson, BadLinesAreInputErrors) {
  EXPECT_EQ(errorOf(R"({"status": "landed"})"), "outcome status \"landed\" is unknown");
  EXPECT_NE(errorOf("not json").find("unreadable outcome JSON"), std::string::npos);
  EXPECT_NE(errorOf("[1, 2]").find("not an object"), std::string::npos);
  EXPECT_NE(errorOf(R"({"cusps": "two"})").find("unreadable outcome JSON"), std::string::npos);
  // A non-finite number is written as null, which is no number to read back.
  RunOutcome o;
  o.plan_ms = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(errorOf(outcomeJsonLine(o, "lot", 1)).find("unreadable outcome JSON"), std::string::npos);
}

}  // namespace
}  // namespace hypark
