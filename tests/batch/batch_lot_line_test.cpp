// How a batch reads the line a whole-lot run prints: a run is a real child
// process (a stand-in for `hypark run` that prints a given line), its line a
// real lot outcome line; the row gets the lot figures, or, for a line with a
// figure missing, is an error row naming it.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch/batch_csv.h"
#include "batch/batch_runner.h"
#include "io/lot_outcome_json.h"
#include "support/scratch_dir.h"

namespace hypark {
namespace {

LotOutcome aLotWithAFailure() {
  LotOutcome lot;
  lot.status = RunStatus::Parked;
  lot.maneuvers = {{"arr_000", "park_in", RunOutcome{.status = RunStatus::Parked}},
                   {"arr_001", "park_in", RunOutcome{.status = RunStatus::Blocked, .reason = "held by arr_000"}}};
  lot.maneuvers_done = 1;
  lot.maneuvers_failed = 1;
  lot.aisle_blocked_s = 12.5;
  lot.max_queue = 2;
  lot.simulated_s = 300;
  lot.plan_ms = 80;
  return lot;
}

/// The rows of a one-run batch whose child prints `line` and exits `code`.
std::vector<BatchRow> batchOfALine(const test::ScratchDir& d, const std::string& line, int code) {
  d.write("line.json", line + "\n");
  const std::string run =
      d.write("run.sh", "#!/bin/sh\ncat '" + d.path("line.json") + "'\nexit " + std::to_string(code) + "\n");
  ::chmod(run.c_str(), 0755);
  BatchSpec spec;
  spec.scenarios = {"lot"};
  runBatch(spec, {.spec_file = "spec.pbtxt", .output = d.path("out"), .hypark_binary = run});
  return readCsvFile(d.path("out") + "/results.csv");
}

TEST(BatchLotLine, ARunsLotLineGivesItsRowTheLotFigures) {
  const test::ScratchDir d("hypark_batch_lot_line");
  const std::vector<BatchRow> rows = batchOfALine(d, lotOutcomeJsonLine(aLotWithAFailure(), "lot", 1), 2);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].status(), "blocked");
  EXPECT_EQ(rows[0].outcome.reason, "1 of 2 maneuvers failed; first arr_001 park_in: blocked (held by arr_000)");
  ASSERT_TRUE(rows[0].lot.has_value());
  EXPECT_EQ(rows[0].lot->aisle_blocked_s, 12.5);
  EXPECT_EQ(rows[0].lot->max_queue, 2);
  EXPECT_EQ(rows[0].outcome.plan_ms, 80);
}

TEST(BatchLotLine, ALotLineWithAFigureMissingIsAnErrorRowNamingIt) {
  const test::ScratchDir d("hypark_batch_lot_line_missing");
  nlohmann::json j = nlohmann::json::parse(lotOutcomeJsonLine(aLotWithAFailure(), "lot", 1));
  j["lot"].erase("aisle_blocked_s");
  const std::vector<BatchRow> rows = batchOfALine(d, j.dump(), 0);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].status(), "error");
  EXPECT_EQ(rows[0].outcome.reason, "exit 0: lot outcome JSON: lot.aisle_blocked_s is missing");
  EXPECT_FALSE(rows[0].lot.has_value());
}

}  // namespace
}  // namespace hypark
