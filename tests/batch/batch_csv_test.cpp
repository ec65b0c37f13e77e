// Tests of results.csv: the column list, exact round trips of awkward strings
// and doubles, the truncated-last-line rule and errors that name the line.
#include "batch/batch_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "io/input_error.h"
#include "support/lot_figures.h"
#include "support/scratch_dir.h"

namespace hypark {
namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectSame(const BatchRow& a, const BatchRow& b) {
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.run_id, b.run_id);
  EXPECT_EQ(a.scenario, b.scenario);
  EXPECT_EQ(a.family, b.family);
  ASSERT_EQ(a.params.has_value(), b.params.has_value());
  if (a.params) {
    const LotFamilyParams &p = *a.params, &q = *b.params;
    EXPECT_EQ(p.layout, q.layout);
    EXPECT_EQ(p.rows, q.rows);
    EXPECT_EQ(p.spaces_per_row, q.spaces_per_row);
    EXPECT_TRUE(sameBits(p.space_width_m, q.space_width_m));
    EXPECT_TRUE(sameBits(p.space_length_m, q.space_length_m));
    EXPECT_TRUE(sameBits(p.aisle_width_m, q.aisle_width_m));
    EXPECT_TRUE(sameBits(p.occupancy, q.occupancy));
    EXPECT_EQ(p.goal_space, q.goal_space);
    EXPECT_EQ(p.maneuver, q.maneuver);
    EXPECT_TRUE(sameBits(p.traffic_per_hour, q.traffic_per_hour));
    EXPECT_EQ(p.traffic_direction, q.traffic_direction);
    EXPECT_EQ(p.seed, q.seed);
    EXPECT_TRUE(sameBits(p.arrivals_per_hour, q.arrivals_per_hour));
    EXPECT_TRUE(sameBits(p.simulated_s, q.simulated_s));
    EXPECT_TRUE(sameBits(p.mean_stay_s, q.mean_stay_s));
  }
  EXPECT_EQ(a.lot, b.lot);
  EXPECT_EQ(a.expected_solvable, b.expected_solvable);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.config, b.config);
  EXPECT_EQ(a.status(), b.status());
  EXPECT_EQ(a.outcome.reason, b.outcome.reason);
  for (const auto f : {&RunOutcome::plan_ms, &RunOutcome::length_m, &RunOutcome::maneuver_s, &RunOutcome::duration_s,
                       &RunOutcome::final_pos_err_m, &RunOutcome::final_heading_err_deg, &RunOutcome::min_clearance_m,
                       &RunOutcome::yield_s, &RunOutcome::lane_blocked_s, &RunOutcome::traffic_delay_s,
                       &RunOutcome::live_lane_intrusion_m, &RunOutcome::live_lane_s, &RunOutcome::longest_live_lane_s})
    EXPECT_TRUE(sameBits(a.outcome.*f, b.outcome.*f)) << a.outcome.*f << " vs " << b.outcome.*f;
  EXPECT_TRUE(sameBits(a.wall_s, b.wall_s)) << a.wall_s << " vs " << b.wall_s;
  for (const auto f : {&RunOutcome::cusps, &RunOutcome::collisions_hypark, &RunOutcome::collisions_sumo,
                       &RunOutcome::replans, &RunOutcome::vehicles_delayed, &RunOutcome::max_queue})
    EXPECT_EQ(a.outcome.*f, b.outcome.*f);
  EXPECT_EQ(a.max_rss_kb, b.max_rss_kb);
  EXPECT_EQ(a.log_file, b.log_file);
}

/// A generated-scenario row with awkward values everywhere.
BatchRow awkwardRow() {
  BatchRow r;
  r.index = std::numeric_limits<int>::min();
  r.run_id = "fam,1/\"quoted\"/seed 3";
  r.scenario = "line one\nline two\r\nline three";
  r.family = " leading and trailing ";
  r.params = LotFamilyParams{.layout = "angled,45",
                             .rows = 1,
                             .spaces_per_row = 7,
                             .space_width_m = 0.1 + 0.2,
                             .space_length_m = 5e-324,
                             .aisle_width_m = -0.0,
                             .occupancy = 1.0 / 3.0,
                             .goal_space = -1,
                             .maneuver = "\"",
                             .traffic_per_hour = std::numeric_limits<double>::max(),
                             .traffic_direction = "same, \"really\"",
                             .seed = std::numeric_limits<std::uint64_t>::max()};
  r.expected_solvable = false;
  r.seed = std::numeric_limits<std::uint64_t>::max() - 1;
  r.config = "hybrid A*, reeds-shepp";
  r.abort = RunAbort::Crashed;
  r.outcome.reason = "signal 11 (\"SIGSEGV\"),\ncore dumped";
  r.outcome.plan_ms = 123456789.123456789;
  r.outcome.length_m = 1e-300;
  r.outcome.cusps = -3;
  r.outcome.maneuver_s = std::numeric_limits<double>::infinity();
  r.outcome.duration_s = 2.0 / 7.0;
  r.outcome.final_pos_err_m = -std::numeric_limits<double>::infinity();
  r.outcome.final_heading_err_deg = 2.0 / 3.0;
  r.outcome.min_clearance_m = std::numeric_limits<double>::denorm_min() * 3;
  r.outcome.collisions_hypark = 2147483647;
  r.outcome.collisions_sumo = 0;
  r.outcome.yield_s = 1e21;
  r.outcome.replans = 4;
  r.outcome.lane_blocked_s = 0.30000000000000004;
  r.outcome.traffic_delay_s = 1.0 / 3.0;
  r.outcome.vehicles_delayed = 7;
  r.outcome.max_queue = 2;
  r.outcome.live_lane_intrusion_m = 0.5600000000000001;
  r.outcome.live_lane_s = 1e-5;
  r.outcome.longest_live_lane_s = 2.5;
  r.wall_s = 12.5;
  r.max_rss_kb = std::numeric_limits<std::int64_t>::max();
  r.log_file = "logs/run \u00e9 1.pb";
  return r;
}

/// A whole-lot run's row: whole_lot parameters and lot figures that need
/// all their digits.
BatchRow lotRow() {
  BatchRow r;
  r.index = 3;
  r.run_id = "lots|perpendicular,whole_lot,arrivals=60|default|seed=2";
  r.scenario = "perpendicular_r1_s6_occ0.30_whole_lot_arr60_sim300_stay60_seed2";
  r.family = "lots";
  r.params = LotFamilyParams{.rows = 1,
                             .spaces_per_row = 6,
                             .occupancy = 0.3,
                             .maneuver = "whole_lot",
                             .seed = 2,
                             .arrivals_per_hour = 1.0 / 3.0,
                             .simulated_s = 300.1,
                             .mean_stay_s = 5e-324};
  r.seed = 2;
  r.config = "default";
  LotOutcome lot = test::lotFiguresNeedingAllDigits();
  lot.maneuvers = {{"arr_000", "park_in", RunOutcome{.status = RunStatus::NoPlan, .reason = "no way in"}}};
  r.setLotOutcome(lot);
  r.wall_s = 4.262928486;
  r.log_file = "logs/3.log";
  return r;
}

/// A listed-scenario row: no family parameters.
BatchRow listedRow() {
  BatchRow r;
  r.index = 7;
  r.run_id = "perp/s1/default";
  r.scenario = "scenarios/perp";
  r.config = "default";
  r.outcome.status = RunStatus::Parked;
  r.outcome.plan_ms = 12.25;
  r.outcome.cusps = 2;
  r.log_file = "logs/7.pb";
  return r;
}

std::string errorOf(const std::string& text, const std::string& source = "out/results.csv") {
  try {
    parseCsv(text, source);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(BatchCsvTest, HeaderListsEveryColumnInOrder) {
  EXPECT_EQ(csvHeader(),
            "index,run_id,scenario,family,layout,rows,spaces_per_row,space_width_m,space_length_m,aisle_width_m,"
            "occupancy,goal_space,maneuver,traffic_per_hour,traffic_direction,family_seed,expected_solvable,seed,"
            "config,status,reason,"
            "plan_ms,length_m,cusps,maneuver_s,duration_s,final_pos_err_m,final_heading_err_deg,min_clearance_m,"
            "collisions_hypark,collisions_sumo,yield_s,replans,lane_blocked_s,traffic_delay_s,vehicles_delayed,"
            "max_queue,live_lane_intrusion_m,live_lane_s,longest_live_lane_s,wall_s,max_rss_kb,log_file,"
            "arrivals_per_hour,simulated_s,mean_stay_s,lot_maneuvers_done,lot_maneuvers_failed,lot_refused,"
            "lot_median_maneuver_s,lot_max_maneuver_s,lot_aisle_blocked_s,lot_max_queue,lot_through_delay_s,"
            "lot_longest_hold_s,lot_deadlocks,lot_simulated_s,lot_sumo_lane_overlaps\n");
  EXPECT_EQ(csvColumns().size(), 58u);
}

TEST(BatchCsvTest, ListedRowHasEmptyParameterColumns) {
  EXPECT_EQ(csvRow(listedRow()),
            "7,perp/s1/default,scenarios/perp,,,,,,,,,,,,,,true,1,default,parked,,12.25,0,2,0,0,0,0,0,0,0,0,0,0,0,0,"
            "0,0,0,0,0,0,logs/7.pb,,,,,,,,,,,,,,,\n");
}

TEST(BatchCsvTest, ALotRowHasTheLotColumnsAndTheLotsCollisions) {
  const std::string line = csvRow(lotRow());
  // status, reason, plan time and collisions in the columns every row has ...
  EXPECT_NE(line.find(",default,no_plan,1 of 7 maneuvers failed; first arr_000 park_in: no_plan (no way in),"
                      "3895.932053,0,0,0,0,0,0,0,0,0,"),
            std::string::npos)
      << line;
  // ... the whole-lot parameters and the lot figures after them.
  EXPECT_NE(line.find(",logs/3.log,0.3333333333333333,300.1,5e-324,6,1,2,23.249999999999986,50.80000000000001,"
                      "100.69999999999855,3,1e-300,11.099999999999977,4,360,9\n"),
            std::string::npos)
      << line;
}

TEST(BatchCsvTest, OneEgoRowsAreTheFirstVersionsRowsWithEmptyLotColumns) {
  // A one-ego row is the 43 columns it always had, then nothing in the
  // whole-lot ones; a results.csv of the first version (43 columns) reads
  // back as the same rows, so an old batch folder resumes and merges.
  const std::string empty_lot_columns(58 - 43, ',');
  std::string first_version = csvHeader().substr(0, csvHeader().find(",arrivals_per_hour")) + "\n";
  for (const BatchRow& r : {awkwardRow(), listedRow(), BatchRow{}}) {
    const std::string line = csvRow(r);
    ASSERT_EQ(line.substr(line.size() - empty_lot_columns.size() - 1), empty_lot_columns + "\n");
    first_version += line.substr(0, line.size() - empty_lot_columns.size() - 1) + "\n";
  }
  const std::vector<BatchRow> back = parseCsv(first_version, "old/results.csv");
  ASSERT_EQ(back.size(), 3u);
  expectSame(back[0], awkwardRow());
  expectSame(back[1], listedRow());
  expectSame(back[2], BatchRow{});
  // A first-version header takes first-version rows only.
  EXPECT_EQ(errorOf(first_version + csvRow(listedRow()), "old/results.csv"),
            "old/results.csv:8: 58 columns, expected 43");
}

TEST(BatchCsvTest, LotColumnsAreAllOrNothing) {
  std::string line = csvRow(lotRow());
  const std::string figure = ",100.69999999999855,";
  line.replace(line.find(figure), figure.size(), ",,");
  EXPECT_EQ(errorOf(csvHeader() + line), "out/results.csv:2: column lot_aisle_blocked_s: '' is not a number");
}

TEST(BatchCsvTest, QuotesFieldsWithCommasQuotesAndNewlines) {
  const std::string line = csvRow(awkwardRow());
  EXPECT_EQ(line.substr(0, line.find(", leading")),
            "-2147483648,\"fam,1/\"\"quoted\"\"/seed 3\",\"line one\nline two\r\nline three\"");
  EXPECT_NE(line.find(",\"angled,45\",1,7,0.30000000000000004,5e-324,-0,0.3333333333333333,-1,\"\"\"\","
                      "1.7976931348623157e+308,\"same, \"\"really\"\"\",18446744073709551615,false,"
                      "18446744073709551614,"
                      "\"hybrid A*, reeds-shepp\",crashed,"),
            std::string::npos)
      << line;
  EXPECT_EQ(line.back(), '\n');
}

TEST(BatchCsvTest, RoundTripIsExact) {
  const std::vector<BatchRow> rows{awkwardRow(), listedRow(), BatchRow{}, lotRow()};
  std::string text = csvHeader();
  for (const BatchRow& r : rows) text += csvRow(r);
  const std::vector<BatchRow> back = parseCsv(text, "results.csv");
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(i);
    expectSame(rows[i], back[i]);
    EXPECT_EQ(csvRow(back[i]), csvRow(rows[i]));
  }
}

TEST(BatchCsvTest, NanReadsBackAsNan) {
  BatchRow r = listedRow();
  r.outcome.plan_ms = std::numeric_limits<double>::quiet_NaN();
  const auto back = parseCsv(csvHeader() + csvRow(r), "x.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(std::isnan(back[0].outcome.plan_ms));
}

TEST(BatchCsvTest, ParameterColumnsWithEmptyStringsStillMakeParams) {
  BatchRow r = awkwardRow();
  r.params->layout = "";
  r.params->maneuver = "";
  const auto back = parseCsv(csvHeader() + csvRow(r), "x.csv");
  ASSERT_EQ(back.size(), 1u);
  ASSERT_TRUE(back[0].params.has_value());
  EXPECT_EQ(back[0].params->layout, "");
  EXPECT_EQ(back[0].params->rows, 1);
}

TEST(BatchCsvTest, IgnoresAnUnterminatedLastLine) {
  const std::string full = csvHeader() + csvRow(listedRow()) + csvRow(awkwardRow());
  // Cut the last record anywhere: in a plain field, inside a quoted field
  // spanning lines, and just before its newline.
  const std::size_t second = csvHeader().size() + csvRow(listedRow()).size();
  for (const std::size_t cut : {second + 3, second + 52, full.size() - 1}) {
    SCOPED_TRACE(cut);
    const auto rows = parseCsv(full.substr(0, cut), "results.csv");
    ASSERT_EQ(rows.size(), 1u);
    expectSame(rows[0], listedRow());
  }
  EXPECT_EQ(parseCsv(full, "results.csv").size(), 2u);
  EXPECT_TRUE(parseCsv(csvHeader(), "results.csv").empty());
}

TEST(BatchCsvTest, ReadsCrlfLineEnds) {
  std::string h = csvHeader(), r = csvRow(listedRow());
  h.insert(h.size() - 1, "\r");
  r.insert(r.size() - 1, "\r");
  const auto rows = parseCsv(h + r, "results.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].log_file, "logs/7.pb");
}

TEST(BatchCsvTest, ErrorsNameTheSourceAndLine) {
  const std::string h = csvHeader(), ok = csvRow(listedRow());
  // Lines 2 to 5 are one record (three newlines in quoted fields), so the bad one starts on line 6.
  const std::string multi = csvRow(awkwardRow());
  std::string bad_number = ok;
  bad_number.replace(bad_number.find("12.25"), 5, "12.2x");
  EXPECT_EQ(errorOf(h + multi + bad_number), "out/results.csv:6: column plan_ms: '12.2x' is not a number");

  std::string short_row = ok;
  short_row.erase(short_row.rfind(','), std::string::npos);
  short_row += '\n';
  EXPECT_EQ(errorOf(h + ok + short_row), "out/results.csv:3: 57 columns, expected 58");

  std::string bad_bool = ok;
  bad_bool.replace(bad_bool.find("true"), 4, "yes");
  EXPECT_EQ(errorOf(h + bad_bool), "out/results.csv:2: column expected_solvable: 'yes' is not true or false");

  std::string stray = ok;
  stray.replace(stray.find(",default,") + 1, 7, "def\"ault");
  EXPECT_EQ(errorOf(h + stray + ok), "out/results.csv:2: quote inside unquoted field 19");

  std::string after_quote = ok;
  after_quote.replace(after_quote.find(",default,") + 1, 7, "\"default\"x");
  EXPECT_EQ(errorOf(h + after_quote), "out/results.csv:2: unexpected character after the closing quote of field 19");

  // Some family parameters but not all: the empty numbers do not parse.
  std::string partial = ok;
  partial.replace(partial.find(",,,,,,,,,,,"), 11, ",,,,,,,0.5,,,,");
  EXPECT_EQ(errorOf(h + partial), "out/results.csv:2: column rows: '' is not a number");

  std::string overflow = ok;
  overflow.replace(0, 1, "99999999999");
  EXPECT_EQ(errorOf(h + overflow), "out/results.csv:2: column index: '99999999999' is out of range");

  EXPECT_EQ(errorOf(h + "\n"), "out/results.csv:2: 1 columns, expected 58");
}

TEST(BatchCsvTest, RejectsAWrongOrMissingHeader) {
  EXPECT_EQ(errorOf(""), "out/results.csv:1: no complete header line (expected index,run_id,...)");
  EXPECT_EQ(errorOf("index,run_id"), "out/results.csv:1: no complete header line (expected index,run_id,...)");
  std::string h = csvHeader();
  h.replace(h.find("seed,config"), 4, "sead");
  EXPECT_EQ(errorOf(h), "out/results.csv:1: not a results.csv header: column 18 is 'sead', expected 'seed'");
  EXPECT_EQ(errorOf(csvHeader().substr(0, csvHeader().size() - 1) + ",extra\n"),
            "out/results.csv:1: not a results.csv header: 59 columns, expected 58");
}

TEST(BatchCsvTest, ReadsAFileAndNamesAMissingOne) {
  const std::string path = test::tempPath("batch_csv_results.csv");
  {
    std::ofstream out(path, std::ios::binary);
    out << csvHeader() << csvRow(awkwardRow()) << csvRow(listedRow());
  }
  const auto rows = readCsvFile(path);
  ASSERT_EQ(rows.size(), 2u);
  expectSame(rows[0], awkwardRow());
  std::filesystem::remove(path);
  try {
    readCsvFile(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read results CSV " + path + ": No such file or directory");
  }
}

}  // namespace
}  // namespace hypark
