// Tests of the whole-lot JSON line (`hypark run --json` of a managed lot,
// read back by `hypark batch`): an exact round trip, and a refusal naming the
// field for every lot figure that is missing or of the wrong type.
#include "io/lot_outcome_json.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "io/input_error.h"
#include "io/outcome_json.h"

namespace hypark {
namespace {

/// Every field away from its default, doubles that need all their digits.
LotOutcome everyFieldSet() {
  LotOutcome lot;
  lot.status = RunStatus::Interrupted;
  lot.reason = "stopped by \"SIGTERM\",\nat 12 s \u00e9";
  RunOutcome in;
  in.status = RunStatus::Parked;
  in.goal_kind = "park_in";
  in.length_m = 0.1 + 0.2;
  in.cusps = 2;
  in.maneuver_s = 2.0 / 7.0;
  in.steps = 123;
  RunOutcome out;
  out.status = RunStatus::Blocked;
  out.reason = "still held by \"arr_000\"";
  out.traffic_delay_s = 1e-300;
  lot.maneuvers = {{"arr_000", "park_in", in}, {"park_3", "park_out", out}};
  lot.maneuvers_done = 1;
  lot.maneuvers_failed = 1;
  lot.refused = 3;
  lot.median_maneuver_s = 1.0 / 3.0;
  lot.max_maneuver_s = 50.80000000000001;
  lot.aisle_blocked_s = 100.69999999999855;
  lot.max_queue = 4;
  lot.through_delay_s = 5e-324;
  lot.longest_hold_s = 11.099999999999977;
  lot.collisions_hypark = 2147483647;
  lot.collisions_sumo = 2;
  lot.sumo_lane_overlaps = 7;
  lot.deadlocks = 5;
  lot.simulated_s = 1200.1;
  lot.plan_ms = 3895.932053;
  return lot;
}

std::string refusalOf(const std::string& line) {
  try {
    parseLotOutcomeJson(line);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(LotOutcomeJson, EveryFieldRoundTripsExactly) {
  const LotOutcome lot = everyFieldSet();
  EXPECT_EQ(parseLotOutcomeJson(lotOutcomeJsonLine(lot, "whole_lot", 9)), lot);
  EXPECT_EQ(parseLotOutcomeJson(lotOutcomeJsonLine(LotOutcome{}, "", 1)), LotOutcome{});
}

TEST(LotOutcomeJson, TellsALotLineFromAOneEgoLine) {
  EXPECT_TRUE(isLotOutcomeJson(lotOutcomeJsonLine(everyFieldSet(), "whole_lot", 1)));
  EXPECT_FALSE(isLotOutcomeJson(outcomeJsonLine(RunOutcome{}, "perp", 1)));
  EXPECT_FALSE(isLotOutcomeJson("not json {"));
  EXPECT_FALSE(isLotOutcomeJson("[\"lot\"]"));
}

TEST(LotOutcomeJson, AMissingFieldIsNamed) {
  const nlohmann::json full = nlohmann::json::parse(lotOutcomeJsonLine(everyFieldSet(), "whole_lot", 1));
  for (const char* key :
       {"maneuvers_done", "maneuvers_failed", "refused", "median_maneuver_s", "max_maneuver_s", "aisle_blocked_s",
        "max_queue", "through_delay_s", "longest_hold_s", "deadlocks", "simulated_s", "plan_ms"}) {
    nlohmann::json j = full;
    ASSERT_EQ(j["lot"].erase(key), 1u) << key;
    EXPECT_EQ(refusalOf(j.dump()), std::string("lot outcome JSON: lot.") + key + " is missing");
  }
  for (const char* key : {"hypark", "sumo", "sumo_lane_overlaps"}) {
    nlohmann::json j = full;
    ASSERT_EQ(j["collisions"].erase(key), 1u) << key;
    EXPECT_EQ(refusalOf(j.dump()), std::string("lot outcome JSON: collisions.") + key + " is missing");
  }
  for (const char* key : {"status", "reason", "collisions", "lot", "maneuvers"}) {
    nlohmann::json j = full;
    ASSERT_EQ(j.erase(key), 1u) << key;
    EXPECT_EQ(refusalOf(j.dump()), std::string("lot outcome JSON: ") + key + " is missing");
  }
  nlohmann::json j = full;
  j["maneuvers"][1].erase("kind");
  EXPECT_EQ(refusalOf(j.dump()), "lot outcome JSON: maneuvers[1].kind is missing");
}

TEST(LotOutcomeJson, AWrongTypeIsNamedWithItsValue) {
  const nlohmann::json full = nlohmann::json::parse(lotOutcomeJsonLine(everyFieldSet(), "whole_lot", 1));
  nlohmann::json j = full;
  j["lot"]["aisle_blocked_s"] = nullptr;  // what a NaN is written as
  EXPECT_EQ(refusalOf(j.dump()), "lot outcome JSON: lot.aisle_blocked_s is not a number: null");
  j = full;
  j["lot"]["max_queue"] = "4";
  EXPECT_EQ(refusalOf(j.dump()), "lot outcome JSON: lot.max_queue is not an integer: \"4\"");
  j = full;
  j["lot"]["maneuvers_done"] = 2.5;
  EXPECT_EQ(refusalOf(j.dump()), "lot outcome JSON: lot.maneuvers_done is not an integer: 2.5");
  j = full;
  j["lot"]["deadlocks"] = 1e12;
  EXPECT_EQ(refusalOf(j.dump()), "lot outcome JSON: lot.deadlocks is not an integer: 1000000000000.0");
  j = full;
  j["collisions"]["hypark"] = 18446744073709551615u;  // not -1
  EXPECT_EQ(refusalOf(j.dump()), "lot outcome JSON: collisions.hypark is not an integer: 18446744073709551615");
  j = full;
  j["collisions"]["hypark"] = 2147483648u;
  EXPECT_EQ(refusalOf(j.dump()), "lot outcome JSON: collisions.hypark is not an integer: 2147483648");
  j = full;
  j["collisions"] = 0;
  EXPECT_EQ(refusalOf(j.dump()), "lot outcome JSON: collisions is not an object: 0");
  j = full;
  j["maneuvers"] = nlohmann::json::object();
  EXPECT_EQ(refusalOf(j.dump()), "lot outcome JSON: maneuvers is not an array: {}");
  j = full;
  j["status"] = "landed";
  EXPECT_EQ(refusalOf(j.dump()), "lot outcome JSON: status \"landed\" is unknown");
  j = full;
  j["maneuvers"][0]["outcome"]["status"] = "landed";
  EXPECT_EQ(refusalOf(j.dump()),
            "lot outcome JSON: maneuvers[0].outcome is unreadable: outcome status \"landed\" is unknown");
  EXPECT_EQ(refusalOf("[1, 2]"), "lot outcome JSON is not an object: [1, 2]");
  EXPECT_EQ(refusalOf("{\"lot\": ").rfind("unreadable lot outcome JSON: ", 0), 0u);
}

}  // namespace
}  // namespace hypark
