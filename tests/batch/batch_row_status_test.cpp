// Tests of a batch row's status column: a run's own status, or crashed /
// timeout for a run the batch had to stop; read back exactly as written.
#include <gtest/gtest.h>

#include <string>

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

}  // namespace
}  // namespace hypark
