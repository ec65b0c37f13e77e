// `hypark batch` of a generated whole-lot family end to end: real lots, real
// SUMO runs of every car. The rows carry the lot figures (results.csv and
// results.pb alike), summary.md has the whole-lot table, the plot a point
// per arrival rate; resume and merge keep the lot columns.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "batch/batch_csv.h"
#include "io/batch_spec_reader.h"
#include "support/hypark_command.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;
using test::runHypark;

// A lot of 6 spaces, 5 simulated minutes, two arrival rates: two runs of a
// few seconds each.
const char* kTinyLots = R"(
families {
  name: "tiny"
  layout: "perpendicular"
  rows: 1
  spaces_per_row: 6
  occupancy: 0.3
  maneuver: "whole_lot"
  arrivals_per_hour: 60 arrivals_per_hour: 240
  simulated_s: 300
  mean_stay_s: 60
}
seeds: 1
configs { name: "default" }
jobs: 2
time_limit_s: 300
)";

std::string withoutWallClock(std::vector<BatchRow> rows) {
  std::string s;
  for (BatchRow& r : rows) {
    r.wall_s = 0;
    r.max_rss_kb = 0;
    s += csvRow(r);
  }
  return s;
}

void expectLotFigures(const BatchRow& r) {
  SCOPED_TRACE(r.run_id);
  ASSERT_TRUE(r.params.has_value());
  ASSERT_TRUE(r.lot.has_value()) << r.status() << ": " << r.outcome.reason;
  EXPECT_GE(r.lot->simulated_s, r.params->simulated_s);
  EXPECT_GT(r.lot->maneuvers_done + r.lot->maneuvers_failed, 0);
  EXPECT_GT(r.lot->aisle_blocked_s, 0.0);  // cars drove in over the aisle
  EXPECT_GT(r.outcome.plan_ms, 0.0);
  // Parked exactly when hypark run exits 0 for it: every maneuver done, no collision.
  EXPECT_EQ(r.status() == "parked",
            r.lot->maneuvers_failed == 0 && r.outcome.collisions_hypark == 0 && r.outcome.collisions_sumo == 0)
      << r.status() << ": " << r.outcome.reason;
}

TEST(WholeLotBatchCommand, RowsCarryTheLotFiguresAndTheReportHasTheLotTableAndPlot) {
  test::ScratchDir d("hypark_batch_whole_lot");
  const std::string spec = d.write("spec.pbtxt", kTinyLots), out = d.path("out");
  const auto r = runHypark("batch " + spec + " --output " + out);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const std::vector<BatchRow> rows = readCsvFile(out + "/results.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].params->arrivals_per_hour, 60);
  EXPECT_EQ(rows[1].params->arrivals_per_hour, 240);
  for (const BatchRow& row : rows) {
    expectLotFigures(row);
    EXPECT_TRUE(fs::exists(out + "/" + row.log_file)) << row.log_file;
  }
  EXPECT_EQ(withoutWallClock(readBatchResultsPb(out + "/results.pb")), withoutWallClock(rows));

  const std::string md = test::fileText(out + "/summary.md");
  EXPECT_NE(md.find("\nWhole lot (medians over the seeds):\n"), std::string::npos) << md;
  for (const char* line : {"| default | perpendicular | 60 | 1 | 0 | ", "| default | perpendicular | 240 | 1 | 0 | "})
    EXPECT_NE(md.find(line), std::string::npos) << line << "\n" << md;
  EXPECT_NE(md.find("(plot_aisle_blocked_vs_arrivals.svg)"), std::string::npos);

  const std::string svg = test::fileText(out + "/plot_aisle_blocked_vs_arrivals.svg");
  EXPECT_NE(svg.find("data-layout='perpendicular'"), std::string::npos) << svg;
  std::vector<std::string> points;
  for (auto at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1))
    points.push_back(
        svg.substr(svg.find("<title>", at) + 7, svg.find(" arrivals/h", at) - svg.find("<title>", at) - 7));
  EXPECT_EQ(points, (std::vector<std::string>{"60", "240"}));

  // Resume: the last row is lost (as if the batch had been stopped); running
  // again runs only that one, and the first row is kept as it was.
  const std::string csv = test::fileText(out + "/results.csv");
  test::writeFileText(out + "/results.csv", csv.substr(0, csv.size() - csvRow(rows[1]).size()));
  ASSERT_EQ(readCsvFile(out + "/results.csv").size(), 1u);
  ASSERT_EQ(runHypark("batch " + spec + " --output " + out).status, 0);
  const std::vector<BatchRow> resumed = readCsvFile(out + "/results.csv");
  ASSERT_EQ(resumed.size(), 2u);
  EXPECT_EQ(csvRow(resumed[0]), csvRow(rows[0]));
  expectLotFigures(resumed[1]);
}

TEST(WholeLotBatchCommand, ShardsMergeWithTheirLotColumns) {
  test::ScratchDir d("hypark_batch_whole_lot_shards");
  const std::string spec = d.write("spec.pbtxt", kTinyLots);
  ASSERT_EQ(runHypark("batch " + spec + " --shard 0/2 --output " + d.path("s0")).status, 0);
  ASSERT_EQ(runHypark("batch " + spec + " --shard 1/2 --output " + d.path("s1")).status, 0);
  const auto m = runHypark("merge " + d.path("s0") + " " + d.path("s1") + " --output " + d.path("merged"));
  ASSERT_EQ(m.status, 0) << m.err;
  std::vector<BatchRow> shards = readCsvFile(d.path("s0") + "/results.csv");
  for (const BatchRow& r : readCsvFile(d.path("s1") + "/results.csv")) shards.push_back(r);
  std::sort(shards.begin(), shards.end(), [](const BatchRow& a, const BatchRow& b) { return a.index < b.index; });
  const std::vector<BatchRow> merged = readCsvFile(d.path("merged") + "/results.csv");
  ASSERT_EQ(merged.size(), 2u);
  for (const BatchRow& r : merged) expectLotFigures(r);
  EXPECT_EQ(withoutWallClock(merged), withoutWallClock(shards));
  EXPECT_NE(test::fileText(d.path("merged") + "/summary.md").find("| default | perpendicular | 240 | 1 | 0 | "),
            std::string::npos);
}

}  // namespace
}  // namespace hypark
