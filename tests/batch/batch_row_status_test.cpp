// Tests of a batch row's status column: a run's own status, or crashed /
// timeout for a run the batch had to stop; read back exactly as written.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "batch/batch_csv.h"
#include "io/input_error.h"
#include "scenario/batch_row.h"

namespace hypark {
namespace {

TEST(BatchRowStatus, EveryStatusReadsBack) {
  for (const std::string text :
       {"parked", "exited", "no_plan", "blocked", "collision", "error", "interrupted", "crashed", "timeout"}) {
    BatchRow r;
    ASSERT_TRUE(r.setStatus(text)) << text;
    EXPECT_EQ(r.status(), text);
  }
}

TEST(BatchRowStatus, AbortedRunsHaveNoOutcomeStatusOfTheirOwn) {
  BatchRow r;
  ASSERT_TRUE(r.setStatus("timeout"));
  EXPECT_EQ(r.abort, RunAbort::Timeout);
  EXPECT_EQ(r.outcome.status, RunStatus::Error);
  ASSERT_TRUE(r.setStatus("parked"));
  EXPECT_EQ(r.abort, RunAbort::None);
  EXPECT_EQ(r.outcome.status, RunStatus::Parked);
}

TEST(BatchRowStatus, AnUnknownStatusLeavesTheRowAsItWas) {
  BatchRow r;
  ASSERT_TRUE(r.setStatus("crashed"));
  EXPECT_FALSE(r.setStatus("landed"));
  EXPECT_EQ(r.status(), "crashed");
}

TEST(BatchRowStatus, AnUnknownStatusInTheCsvNamesTheLineAndColumn) {
  BatchRow r;
  r.outcome.status = RunStatus::Parked;
  std::string row = csvRow(r);
  row.replace(row.find("parked"), 6, "landed");
  try {
    parseCsv(csvHeader() + row, "out/results.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "out/results.csv:2: column status: 'landed' is not a run status, crashed or timeout");
  }
}

/// A lot run that reached its end: 3 park-ins done, the given maneuvers after them.
LotOutcome lotRun(std::vector<LotManeuver> more = {}) {
  LotOutcome lot;
  lot.status = RunStatus::Parked;
  for (const char* car : {"arr_000", "arr_001", "arr_002"})
    lot.maneuvers.push_back({car, "park_in", RunOutcome{.status = RunStatus::Parked}});
  lot.maneuvers.insert(lot.maneuvers.end(), more.begin(), more.end());
  for (const LotManeuver& m : lot.maneuvers)
    (succeeded(m.outcome.status) ? lot.maneuvers_done : lot.maneuvers_failed)++;
  lot.refused = 2;
  lot.plan_ms = 42.5;
  lot.aisle_blocked_s = 30;
  return lot;
}

BatchRow rowOf(const LotOutcome& lot) {
  BatchRow r;
  r.setLotOutcome(lot);
  return r;
}

TEST(BatchRowStatus, ALotWhoseManeuversAllSucceededIsParkedThoughCarsWereRefused) {
  const BatchRow r = rowOf(lotRun({{"park_1", "park_out", RunOutcome{.status = RunStatus::Exited}}}));
  EXPECT_EQ(r.status(), "parked");
  EXPECT_EQ(r.outcome.reason, "4 maneuvers done");
  EXPECT_EQ(r.outcome.plan_ms, 42.5);
  ASSERT_TRUE(r.lot.has_value());
  EXPECT_EQ(r.lot->refused, 2);
  EXPECT_EQ(r.lot->aisle_blocked_s, 30);
  EXPECT_TRUE(r.lot->maneuvers.empty());  // they are in the run's log, not the row
  EXPECT_EQ(r.lot->status, r.outcome.status);
}

TEST(BatchRowStatus, ALotWithAFailedManeuverHasTheFirstFailuresStatus) {
  const BatchRow r = rowOf(lotRun({{"arr_003", "park_in", RunOutcome{.status = RunStatus::NoPlan, .reason = "no way"}},
                                   {"arr_004", "park_in", RunOutcome{.status = RunStatus::Blocked}}}));
  EXPECT_EQ(r.status(), "no_plan");
  EXPECT_EQ(r.outcome.reason, "2 of 5 maneuvers failed; first arr_003 park_in: no_plan (no way)");
  EXPECT_FALSE(succeeded(r.outcome.status));
}

TEST(BatchRowStatus, ALotWithACollisionIsACollisionWhateverElseFailed) {
  LotOutcome lot = lotRun({{"arr_003", "park_in", RunOutcome{.status = RunStatus::Blocked}}});
  lot.collisions_sumo = 1;
  const BatchRow r = rowOf(lot);
  EXPECT_EQ(r.status(), "collision");
  EXPECT_EQ(r.outcome.reason, "0 collisions (hypark), 1 (SUMO); 1 of 4 maneuvers failed");
  EXPECT_EQ(r.outcome.collisions_sumo, 1);
}

TEST(BatchRowStatus, ALotRunThatStoppedEarlyHasItsOwnStatus) {
  LotOutcome lot = lotRun({{"arr_003", "park_in", RunOutcome{.status = RunStatus::Blocked}}});
  lot.status = RunStatus::Error;
  lot.reason = "SUMO: connection closed";
  const BatchRow r = rowOf(lot);
  EXPECT_EQ(r.status(), "error");
  EXPECT_EQ(r.outcome.reason, "SUMO: connection closed");
}

}  // namespace
}  // namespace hypark
