// Tests of results.pb for whole-lot rows: the lot figures and the whole-lot
// family parameters read back exactly; a one-ego row has none of them.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "io/batch_spec_reader.h"
#include "support/lot_figures.h"
#include "support/scratch_dir.h"

namespace hypark {
namespace {

BatchRow wholeLotRow() {
  BatchRow r;
  r.index = 1;
  r.run_id = "lots|...|seed=2";
  r.family = "lots";
  r.params = LotFamilyParams{
      .maneuver = "whole_lot", .seed = 2, .arrivals_per_hour = 1.0 / 3.0, .simulated_s = 300.1, .mean_stay_s = 61};
  r.seed = 2;
  LotOutcome lot = test::lotFiguresNeedingAllDigits();
  lot.maneuvers = {{"arr_000", "park_in", RunOutcome{.status = RunStatus::Blocked, .reason = "held"}}};
  lot.collisions_hypark = 1;
  r.setLotOutcome(lot);
  return r;
}

TEST(BatchResultsPb, AWholeLotRowReadsBackExactly) {
  BatchRow one_ego;
  one_ego.run_id = "perp|seed=1";
  one_ego.family = "perp";
  one_ego.params = LotFamilyParams{};
  one_ego.setStatus("parked");
  const std::string path = test::tempPath("batch_results_lot.pb");
  writeBatchResultsPb(path, {wholeLotRow(), one_ego});
  const std::vector<BatchRow> back = readBatchResultsPb(path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.size(), 2u);
  const BatchRow want = wholeLotRow();
  EXPECT_EQ(back[0].status(), "collision");
  EXPECT_EQ(back[0].outcome, want.outcome);
  ASSERT_TRUE(back[0].lot.has_value());
  EXPECT_EQ(back[0].lot, want.lot);
  ASSERT_TRUE(back[0].params.has_value());
  EXPECT_EQ(back[0].params->arrivals_per_hour, 1.0 / 3.0);
  EXPECT_EQ(back[0].params->simulated_s, 300.1);
  EXPECT_EQ(back[0].params->mean_stay_s, 61);
  EXPECT_FALSE(back[1].lot.has_value());
  ASSERT_TRUE(back[1].params.has_value());
  EXPECT_EQ(back[1].params->arrivals_per_hour, LotFamilyParams{}.arrivals_per_hour);
}

}  // namespace
}  // namespace hypark
