// Tests of the batch report: exact numbers in summary.md from hand-built rows
// (success rates, medians, nearest-rank p95), the SVG plots' structure, and
// determinism.
#include "batch/batch_report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <pugixml.hpp>
#include <string>
#include <vector>

#include "support/scratch_dir.h"

namespace hypark {
namespace {

struct Spec {
  std::string family{};  ///< "" for a listed scenario
  std::string scenario{};
  std::string config{};
  std::string status{};
  double plan_ms{0}, length_m{0};
  int cusps{0};
  double maneuver_s{0}, yield_s{0};
  double occupancy{0.7};
  bool solvable{true};
  std::uint64_t seed{1};
  int coll_hypark{0}, coll_sumo{0};
  double aisle_width_m{6.5};
};

BatchRow make(const Spec& s) {
  BatchRow r;
  r.family = s.family;
  r.scenario = s.scenario.empty() ? s.family + "_occ" + std::to_string(s.occupancy) : s.scenario;
  if (!s.family.empty())
    r.params = LotFamilyParams{.aisle_width_m = s.aisle_width_m, .occupancy = s.occupancy, .seed = s.seed};
  r.config = s.config;
  if (!r.setStatus(s.status)) ADD_FAILURE() << "not a batch status: " << s.status;
  r.outcome.plan_ms = s.plan_ms;
  r.outcome.length_m = s.length_m;
  r.outcome.cusps = s.cusps;
  r.outcome.maneuver_s = s.maneuver_s;
  r.outcome.yield_s = s.yield_s;
  r.expected_solvable = s.solvable;
  r.seed = s.seed;
  r.outcome.collisions_hypark = s.coll_hypark;
  r.outcome.collisions_sumo = s.coll_sumo;
  return r;
}

/// Two generated families (lotA: two configs, occupancies 0.3 and 0.7;
/// lotB: one config, two aisle widths) and two listed scenarios.
std::vector<BatchRow> sampleRows() {
  std::vector<Spec> s{
      // lotA / fast
      {.family = "lotA",
       .config = "fast",
       .status = "parked",
       .plan_ms = 10,
       .length_m = 12,
       .cusps = 1,
       .maneuver_s = 20,
       .yield_s = 0,
       .occupancy = 0.3,
       .seed = 1},
      {.family = "lotA",
       .config = "fast",
       .status = "parked",
       .plan_ms = 20,
       .length_m = 14,
       .cusps = 3,
       .maneuver_s = 30,
       .yield_s = 2,
       .occupancy = 0.3,
       .seed = 2},
      {.family = "lotA", .config = "fast", .status = "no_plan", .plan_ms = 100, .occupancy = 0.7, .seed = 1},
      {.family = "lotA", .config = "fast", .status = "crashed", .occupancy = 0.7, .seed = 2},
      // lotA / slow
      {.family = "lotA",
       .config = "slow",
       .status = "parked",
       .plan_ms = 40,
       .length_m = 11,
       .cusps = 2,
       .maneuver_s = 25,
       .yield_s = 1,
       .occupancy = 0.3,
       .seed = 1,
       .coll_hypark = 1},
      {.family = "lotA",
       .config = "slow",
       .status = "collision",
       .plan_ms = 50,
       .length_m = 99,
       .cusps = 9,
       .occupancy = 0.3,
       .seed = 2,
       .coll_hypark = 2,
       .coll_sumo = 1},
      {.family = "lotA",
       .config = "slow",
       .status = "parked",
       .plan_ms = 60,
       .length_m = 13,
       .cusps = 0,
       .maneuver_s = 22,
       .yield_s = 3,
       .occupancy = 0.7,
       .solvable = false,
       .seed = 1},
      {.family = "lotA", .config = "slow", .status = "timeout", .occupancy = 0.7, .solvable = false, .seed = 2},
      // listed scenarios
      {.scenario = "perp_lot",
       .config = "fast",
       .status = "exited",
       .plan_ms = 5,
       .length_m = 8,
       .cusps = 0,
       .maneuver_s = 10,
       .yield_s = 0.5},
      {.scenario = "tight_lot",
       .config = "fast",
       .status = "parked",
       .plan_ms = 7,
       .length_m = 9,
       .cusps = 4,
       .maneuver_s = 12,
       .yield_s = 1.5},
      {.scenario = "perp_lot", .config = "slow", .status = "blocked", .plan_ms = 3.25},
      // lotB / fast
      {.family = "lotB",
       .config = "fast",
       .status = "parked",
       .plan_ms = 1,
       .length_m = 6,
       .cusps = 2,
       .maneuver_s = 8,
       .occupancy = 0.5,
       .aisle_width_m = 5.0},
      {.family = "lotB",
       .config = "fast",
       .status = "parked",
       .plan_ms = 2,
       .length_m = 7,
       .cusps = 2,
       .maneuver_s = 9,
       .occupancy = 0.5,
       .aisle_width_m = 6.5},
  };
  std::vector<BatchRow> rows;
  for (const Spec& x : s) rows.push_back(make(x));
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i].index = static_cast<int>(i);
  return rows;
}

/// The text from `heading` up to the next "## " heading.
std::string section(const std::string& md, const std::string& heading) {
  const std::size_t at = md.find(heading);
  if (at == std::string::npos) return "(no section " + heading + ")";
  const std::size_t end = md.find("\n## ", at + heading.size());
  return md.substr(at, end == std::string::npos ? std::string::npos : end + 1 - at);
}

const std::string kTableHead =
    "| config | runs | success | success (solvable) | plan ms p50 | plan ms p95 | length m p50 | cusps p50 "
    "| maneuver s p50 | yield s p50 | collisions hypark | collisions SUMO | crashed | timeout |\n"
    "|:--|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";

TEST(BatchReportTest, TotalsCountRunsByStatus) {
  const std::string md = summaryMarkdown(sampleRows(), "Batch nightly");
  EXPECT_EQ(md.substr(0, md.find("\n## All")),
            "# Batch nightly\n\n## Totals\n\n"
            "- runs: 13\n"
            "- succeeded (parked or exited): 8/13 (61.5%)\n"
            "- succeeded among expected-solvable runs: 7/11 (63.6%)\n"
            "- crashed: 1\n"
            "- timeout: 1\n"
            "- configurations: 2 (fast, slow)\n"
            "- families: 3 (lotA, lotB, scenarios)\n\n"
            "| status | runs |\n|:--|--:|\n"
            "| blocked | 1 |\n| collision | 1 |\n| crashed | 1 |\n| exited | 1 |\n| no_plan | 1 |\n"
            "| parked | 7 |\n| timeout | 1 |\n");
}

TEST(BatchReportTest, AllFamiliesTableByConfiguration) {
  const std::string md = summaryMarkdown(sampleRows(), "t");
  // fast: plan times of runs with an outcome 1 2 5 7 10 20 100 -> median 7, p95 rank ceil(6.65) = 7 -> 100;
  // successful lengths 6 7 8 9 12 14 -> 8.5; cusps 0 1 2 2 3 4 -> 2; maneuver 8 9 10 12 20 30 -> 11;
  // yield 0 0 0 0.5 1.5 2 -> 0.25.
  // slow: plan 3.25 40 50 60 -> median 45, p95 rank 4 -> 60; solvable runs: 3, one succeeded.
  EXPECT_EQ(
      section(md, "## All families"),
      "## All families\n\n" + kTableHead +
          "| fast | 8 | 6/8 (75.0%) | 6/8 (75.0%) | 7.00 | 100.00 | 8.50 | 2.0 | 11.00 | 0.25 | 0 | 0 | 1 | 0 |\n"
          "| slow | 5 | 2/5 (40.0%) | 1/3 (33.3%) | 45.00 | 60.00 | 12.00 | 1.0 | 23.50 | 2.00 | 3 | 1 | 0 | 1 |\n\n");
}

TEST(BatchReportTest, GeneratedFamilySectionListsVaryingParameters) {
  const std::string md = summaryMarkdown(sampleRows(), "t");
  EXPECT_EQ(
      section(md, "## Family lotA"),
      "## Family lotA\n\n"
      "- runs: 8 over 2 scenarios and 2 seeds\n"
      "- varying: occupancy 0.3, 0.7; family_seed 1, 2\n"
      "- fixed: layout perpendicular; rows 2; spaces_per_row 10; space_width_m 2.6; space_length_m 5.3; "
      "aisle_width_m 6.5; goal_space -1; maneuver park_in; traffic_per_hour 0; traffic_direction opposite\n\n" +
          kTableHead +
          "| fast | 4 | 2/4 (50.0%) | 2/4 (50.0%) | 20.00 | 100.00 | 13.00 | 2.0 | 25.00 | 1.00 | 0 | 0 | 1 | 0 |\n"
          "| slow | 4 | 2/4 (50.0%) | 1/2 (50.0%) | 50.00 | 60.00 | 12.00 | 1.0 | 23.50 | 2.00 | 3 | 1 | 0 | 1 |\n\n");
  EXPECT_NE(section(md, "## Family lotB").find("- varying: aisle_width_m 5, 6.5\n"), std::string::npos) << md;
}

TEST(BatchReportTest, ListedScenariosFormTheirOwnFamily) {
  const std::string md = summaryMarkdown(sampleRows(), "t");
  // fast: plan 5 7 -> median 6, p95 rank ceil(1.9) = 2 -> 7. slow: one blocked run, nothing succeeded.
  EXPECT_EQ(section(md, "## Family scenarios"),
            "## Family scenarios\n\n"
            "- runs: 3 over 2 scenarios and 1 seed\n"
            "- scenarios: perp_lot, tight_lot\n\n" +
                kTableHead +
                "| fast | 2 | 2/2 (100.0%) | 2/2 (100.0%) | 6.00 | 7.00 | 8.50 | 2.0 | 11.00 | 1.00 | 0 | 0 | 0 | 0 |\n"
                "| slow | 1 | 0/1 (0.0%) | 0/1 (0.0%) | 3.25 | 3.25 | - | - | - | - | 0 | 0 | 0 | 0 |\n\n");
}

TEST(BatchReportTest, P95IsTheNearestRank) {
  std::vector<BatchRow> rows;
  for (int i = 1; i <= 20; ++i)
    rows.push_back(make({.scenario = "s", .config = "c", .status = "parked", .plan_ms = double(21 - i)}));
  // 20 values: median (10 + 11) / 2, p95 the 19th smallest.
  EXPECT_NE(summaryMarkdown(rows, "t").find("| c | 20 | 20/20 (100.0%) | 20/20 (100.0%) | 10.50 | 19.00 |"),
            std::string::npos);
  rows.push_back(make({.scenario = "s", .config = "c", .status = "parked", .plan_ms = 21}));
  // 21 values: ceil(19.95) = 20th.
  EXPECT_NE(summaryMarkdown(rows, "t").find("| 11.00 | 20.00 |"), std::string::npos);
}

TEST(BatchReportTest, OutputDoesNotDependOnRowOrder) {
  std::vector<BatchRow> rows = sampleRows(), reversed(rows.rbegin(), rows.rend());
  EXPECT_EQ(summaryMarkdown(rows, "t"), summaryMarkdown(reversed, "t"));
  EXPECT_EQ(planTimePlotSvg(rows), planTimePlotSvg(reversed));
  EXPECT_EQ(cuspsPlotSvg(rows), cuspsPlotSvg(reversed));
  EXPECT_EQ(successVsOccupancySvg(rows), successVsOccupancySvg(reversed));
}

TEST(BatchReportTest, FewerRowsThanPlannedRunsMakeAPartialSummary) {
  const std::vector<BatchRow> rows = sampleRows();
  const int n = static_cast<int>(rows.size());
  const std::string partial = summaryMarkdown(rows, "t", n + 3);
  EXPECT_NE(partial.find("## Totals\n\n- partial: " + std::to_string(n) + " of " + std::to_string(n + 3) +
                         " runs (the others are in no table)\n- runs: " + std::to_string(n) + "\n"),
            std::string::npos)
      << partial;
  EXPECT_EQ(summaryMarkdown(rows, "t", n).find("partial"), std::string::npos);
  EXPECT_EQ(summaryMarkdown(rows, "t", n), summaryMarkdown(rows, "t"));
}

TEST(BatchReportTest, EmptyBatchStillMakesAReport) {
  const std::string md = summaryMarkdown({}, "empty");
  EXPECT_NE(md.find("- runs: 0\n- succeeded (parked or exited): -\n"), std::string::npos) << md;
  for (const std::string& svg : {planTimePlotSvg({}), cuspsPlotSvg({}), successVsOccupancySvg({})}) {
    pugi::xml_document doc;
    EXPECT_TRUE(doc.load_string(svg.c_str())) << svg;
    EXPECT_TRUE(doc.select_nodes("//*[@class='series']").empty());
  }
}

pugi::xml_document parse(const std::string& svg) {
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_string(svg.c_str());
  EXPECT_TRUE(ok) << ok.description() << "\n" << svg;
  return doc;
}

std::vector<std::string> texts(const pugi::xml_document& doc, const char* xpath) {
  std::vector<std::string> out;
  for (const pugi::xpath_node& n : doc.select_nodes(xpath)) out.push_back(n.node().text().get());
  return out;
}

TEST(BatchReportTest, PlanTimePlotHasOneSeriesPerConfiguration) {
  const pugi::xml_document doc = parse(planTimePlotSvg(sampleRows()));
  EXPECT_EQ(texts(doc, "/svg/title"), std::vector<std::string>{"Plan time per configuration"});
  // 1 .. 100 ms spans two decades: a log axis.
  EXPECT_EQ(texts(doc, "//*[@class='axis-label']"),
            (std::vector<std::string>{"plan time [ms] (log scale)", "configuration (runs with an outcome)"}));
  std::vector<std::string> configs;
  for (const pugi::xpath_node& n : doc.select_nodes("//*[@class='series']"))
    configs.push_back(n.node().attribute("data-config").value());
  EXPECT_EQ(configs, (std::vector<std::string>{"fast", "slow"}));
  EXPECT_EQ(doc.select_nodes("//*[@data-config='fast']/circle").size(), 7u);  // the crashed run has no plan time
  EXPECT_EQ(doc.select_nodes("//*[@data-config='slow']/circle").size(), 4u);  // nor the timed-out one
  EXPECT_EQ(texts(doc, "//*[@data-config='fast']/title"),
            std::vector<std::string>{"fast: 7 runs, median 7.00 ms, p95 100.00 ms"});
  EXPECT_EQ(texts(doc, "//*[@class='legend-entry']/text"), (std::vector<std::string>{"fast", "slow"}));
  EXPECT_EQ(texts(doc, "//*[@class='y-axis']/text"),
            (std::vector<std::string>{"1", "2", "5", "10", "20", "50", "100"}));
}

TEST(BatchReportTest, PlanTimePlotUsesALinearAxisForANarrowRange) {
  std::vector<BatchRow> rows;
  for (const double ms : {4.0, 6.0, 9.0})
    rows.push_back(make({.scenario = "s", .config = "only", .status = "parked", .plan_ms = ms}));
  const pugi::xml_document doc = parse(planTimePlotSvg(rows));
  EXPECT_EQ(texts(doc, "//*[@class='axis-label']")[0], "plan time [ms]");
  EXPECT_EQ(texts(doc, "//*[@class='y-axis']/text"), (std::vector<std::string>{"0", "2", "4", "6", "8", "10"}));
}

TEST(BatchReportTest, CuspsPlotSummarisesSuccessfulRuns) {
  const pugi::xml_document doc = parse(cuspsPlotSvg(sampleRows()));
  EXPECT_EQ(texts(doc, "/svg/title"), std::vector<std::string>{"Cusps per configuration"});
  EXPECT_EQ(texts(doc, "//*[@class='axis-label']"),
            (std::vector<std::string>{"cusps (gear changes) per run", "configuration (successful runs)"}));
  EXPECT_EQ(doc.select_nodes("//*[@class='series']").size(), 2u);
  // fast: 1 3 0 4 2 2; slow: 2 0 (the collision run's 9 cusps do not count).
  EXPECT_EQ(texts(doc, "//*[@data-config='fast']/title"),
            std::vector<std::string>{"fast: 6 successful runs, mean 2.00, median 2.0, min 0, max 4"});
  EXPECT_EQ(texts(doc, "//*[@data-config='slow']/title"),
            std::vector<std::string>{"slow: 2 successful runs, mean 1.00, median 1.0, min 0, max 2"});
  EXPECT_EQ(doc.select_nodes("//*[@data-config='fast']/rect").size(), 1u);
}

TEST(BatchReportTest, SuccessPlotHasOneLinePerFamilyAndConfiguration) {
  const pugi::xml_document doc = parse(successVsOccupancySvg(sampleRows()));
  EXPECT_EQ(texts(doc, "/svg/title"), std::vector<std::string>{"Success rate against occupancy"});
  EXPECT_EQ(texts(doc, "//*[@class='axis-label']"),
            (std::vector<std::string>{"success rate [%]", "occupancy (fraction of the other spaces taken)"}));
  std::vector<std::string> series;
  for (const pugi::xpath_node& n : doc.select_nodes("//*[@class='series']"))
    series.push_back(std::string(n.node().attribute("data-family").value()) + "/" +
                     n.node().attribute("data-config").value());
  // Listed scenarios have no occupancy: no "scenarios" line.
  EXPECT_EQ(series, (std::vector<std::string>{"lotA/fast", "lotA/slow", "lotB/fast"}));
  EXPECT_EQ(texts(doc, "//*[@data-family='lotA'][@data-config='fast']/circle/title"),
            (std::vector<std::string>{"occupancy 0.3: 2/2 succeeded", "occupancy 0.7: 0/2 succeeded"}));
  EXPECT_EQ(texts(doc, "//*[@data-family='lotA'][@data-config='slow']/circle/title"),
            (std::vector<std::string>{"occupancy 0.3: 1/2 succeeded", "occupancy 0.7: 1/2 succeeded"}));
  EXPECT_EQ(texts(doc, "//*[@class='legend-entry']/text"),
            (std::vector<std::string>{"lotA / fast", "lotA / slow", "lotB / fast"}));
}

TEST(BatchReportTest, SuccessPlotSaysWhenThereAreNoGeneratedScenarios) {
  std::vector<BatchRow> rows;
  for (const BatchRow& r : sampleRows())
    if (r.family.empty()) rows.push_back(r);
  const pugi::xml_document doc = parse(successVsOccupancySvg(rows));
  EXPECT_EQ(texts(doc, "//*[@class='empty']"), std::vector<std::string>{"no generated scenarios in this batch"});
  EXPECT_EQ(texts(doc, "/svg/title"), std::vector<std::string>{"Success rate against occupancy"});
}

TEST(BatchReportTest, NamesAreEscapedInSvgAndMarkdown) {
  std::vector<BatchRow> rows{make({.family = "a<b>&'c\"", .config = "x|y<z>", .status = "parked", .plan_ms = 1})};
  for (const std::string& svg : {planTimePlotSvg(rows), cuspsPlotSvg(rows), successVsOccupancySvg(rows)}) {
    const pugi::xml_document doc = parse(svg);
    EXPECT_EQ(std::string(doc.select_node("//*[@class='series']").node().attribute("data-config").value()), "x|y<z>");
  }
  EXPECT_NE(summaryMarkdown(rows, "t").find("| x\\|y\\<z> | 1 |"), std::string::npos);
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(BatchReportTest, WritesTheReportFiles) {
  const std::string dir = test::tempPath("batch_report_out") + "/nested";
  const std::vector<BatchRow> rows = sampleRows();
  writeBatchReport(rows, dir, "Batch");
  EXPECT_EQ(readFile(dir + "/summary.md"), summaryMarkdown(rows, "Batch"));
  EXPECT_EQ(readFile(dir + "/plot_plan_time.svg"), planTimePlotSvg(rows));
  EXPECT_EQ(readFile(dir + "/plot_cusps.svg"), cuspsPlotSvg(rows));
  EXPECT_EQ(readFile(dir + "/plot_success_vs_occupancy.svg"), successVsOccupancySvg(rows));
  EXPECT_EQ(readFile(dir + "/plot_aisle_blocked_vs_arrivals.svg"), aisleBlockedVsArrivalsSvg(rows));
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"plot_aisle_blocked_vs_arrivals.svg", "plot_cusps.svg",
                                             "plot_plan_time.svg", "plot_success_vs_occupancy.svg",
                                             "summary.md"}));  // no temporary files left behind
  std::filesystem::remove_all(test::tempPath("batch_report_out"));
}

}  // namespace
}  // namespace hypark

namespace hypark {
namespace {

TEST(BatchReportTest, TrafficTableOnlyForRunsThatDrove) {
  std::vector<BatchRow> rows;
  // Three runs that drove (delays 1, 9, 4 s; queues 0, 3, 1), one blocked
  // among them, and one refused before driving, whose zeros must not count.
  const double delay[] = {1.0, 9.0, 4.0};
  const int queue[] = {0, 3, 1}, delayed[] = {1, 4, 2};
  for (int i = 0; i < 3; ++i) {
    BatchRow r = make({.family = "street", .config = "k6", .status = i == 1 ? "blocked" : "parked", .seed = 1u + i});
    r.outcome.steps = 100;
    r.outcome.traffic_delay_s = delay[i];
    r.outcome.vehicles_delayed = delayed[i];
    r.outcome.max_queue = queue[i];
    r.outcome.live_lane_intrusion_m = 0.1 * i;
    r.outcome.longest_live_lane_s = 2.0 * i;
    rows.push_back(r);
  }
  rows.push_back(make({.family = "street", .config = "k6", .status = "no_plan", .seed = 9}));
  const std::string md = summaryMarkdown(rows, "t");
  EXPECT_NE(md.find("| k6 | 4.00 | 9.00 | 2.0 | 3 | 0.20 | 4.0 |\n"), std::string::npos) << md;
  EXPECT_EQ(summaryMarkdown(sampleRows(), "t").find("cost the traffic"), std::string::npos);
}

/// A whole-lot run of family "lots": its layout, arrival rate and seed, and
/// the lot figures that vary; the others fixed.
struct LotSpec {
  std::string layout;
  double arrivals_per_hour{60};
  std::uint64_t seed{1};
  int done{10}, failed{0};
  double aisle_blocked_s{0}, through_delay_s{0}, longest_hold_s{0};
  int max_queue{0}, collisions{0};
  double simulated_s{1200}, wall_s{12};
};

BatchRow lotRow(const LotSpec& s) {
  BatchRow r;
  r.family = "lots";
  r.config = "default";
  r.seed = s.seed;
  r.params = LotFamilyParams{
      .layout = s.layout, .maneuver = "whole_lot", .seed = s.seed, .arrivals_per_hour = s.arrivals_per_hour};
  r.scenario = s.layout + "_arr" + std::to_string(s.arrivals_per_hour) + "_seed" + std::to_string(s.seed);
  LotOutcome lot;
  lot.status = RunStatus::Parked;
  lot.maneuvers_done = s.done;
  lot.maneuvers_failed = s.failed;
  lot.aisle_blocked_s = s.aisle_blocked_s;
  lot.through_delay_s = s.through_delay_s;
  lot.longest_hold_s = s.longest_hold_s;
  lot.max_queue = s.max_queue;
  lot.collisions_hypark = s.collisions;
  lot.simulated_s = s.simulated_s;
  lot.plan_ms = 100;
  r.setLotOutcome(lot);
  r.wall_s = s.wall_s;
  return r;
}

/// Two layouts at two rates, three seeds each; at angled / 120 one run
/// crashed (no figures) and one failed a maneuver and touched a car.
std::vector<BatchRow> lotRows() {
  std::vector<BatchRow> rows;
  for (const char* layout : {"perpendicular", "angled"})
    for (const double rate : {60.0, 120.0})
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const double k = (rate / 60.0) * (std::string(layout) == "angled" ? 2.0 : 1.0);
        LotSpec s{.layout = layout,
                  .arrivals_per_hour = rate,
                  .seed = seed,
                  .done = static_cast<int>(10 * k) + static_cast<int>(seed),
                  .aisle_blocked_s = 100.0 * k + 10.0 * static_cast<double>(seed),
                  .through_delay_s = 5.0 * static_cast<double>(seed),
                  .longest_hold_s = 2.0 * static_cast<double>(seed),
                  .max_queue = static_cast<int>(seed),
                  .wall_s = 10.0 * static_cast<double>(seed)};
        if (k == 4.0 && seed == 2) s.failed = 2, s.collisions = 1;
        rows.push_back(lotRow(s));
        if (k == 4.0 && seed == 3) {
          rows.back().abort = RunAbort::Crashed;
          rows.back().lot.reset();
          rows.back().outcome = RunOutcome{.reason = "killed by SIGSEGV"};
        }
      }
  return rows;
}

TEST(BatchReportTest, WholeLotTableHasTheMediansOverTheSeedsPerLayoutAndRate) {
  const std::string md = summaryMarkdown(lotRows(), "t");
  EXPECT_NE(md.find("| config | layout | arrivals/h | runs | no figures | maneuvers done | maneuvers failed | "
                    "completed % | aisle blocked s | longest queue | through delay s | longest hold s | "
                    "collisions hypark | collisions SUMO | sim s / wall s |\n"),
            std::string::npos)
      << md;
  // perpendicular / 60: done 11, 12, 13; blocked 110, 120, 130 s; delay 5, 10, 15 s; hold 2, 4, 6 s; queue 1-3;
  // 1200 s simulated in 10, 20, 30 s.
  EXPECT_NE(md.find("| default | perpendicular | 60 | 3 | 0 | 12.0 | 0.0 | 100.0 | 120.0 | 2.0 | 10.0 | 4.0 | 0 | 0 | "
                    "60.0 |\n"),
            std::string::npos)
      << md;
  // angled / 120: seed 3 crashed (no figures); seed 1 done 41, seed 2 done 42 and failed 2 (95.5 %).
  EXPECT_NE(
      md.find("| default | angled | 120 | 3 | 1 | 41.5 | 1.0 | 97.7 | 415.0 | 1.5 | 7.5 | 3.0 | 1 | 0 | 90.0 |\n"),
      std::string::npos)
      << md;
  // Rows by layout (angled first), then rate by value.
  EXPECT_LT(md.find("| default | angled | 60 |"), md.find("| default | angled | 120 |"));
  EXPECT_LT(md.find("| default | angled | 120 |"), md.find("| default | perpendicular | 60 |"));
  EXPECT_NE(md.find("- varying: layout angled, perpendicular; arrivals_per_hour 60, 120; family_seed 1, 2, 3\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("![Aisle blocked time against arrival rate](plot_aisle_blocked_vs_arrivals.svg)"),
            std::string::npos);
  // A lot run has no length or cusps of its own: none in the medians.
  EXPECT_NE(md.find("| default | 12 | 10/12 (83.3%) | 10/12 (83.3%) | 100.00 | 100.00 | - | - | - | - |"),
            std::string::npos)
      << md;
}

TEST(BatchReportTest, OneEgoSummaryHasNoWholeLotPart) {
  const std::string md = summaryMarkdown(sampleRows(), "t");
  for (const char* lot : {"Whole lot", "whole lot", "arrivals_per_hour", "plot_aisle_blocked"})
    EXPECT_EQ(md.find(lot), std::string::npos) << lot;
}

TEST(BatchReportTest, AisleBlockedPlotHasOneLinePerLayoutAndAPointPerRate) {
  const pugi::xml_document doc = parse(aisleBlockedVsArrivalsSvg(lotRows()));
  EXPECT_EQ(texts(doc, "/svg/title"), std::vector<std::string>{"Aisle blocked time against arrival rate"});
  EXPECT_EQ(texts(doc, "//*[@class='axis-label']"),
            (std::vector<std::string>{"aisle blocked [s]", "arrivals per hour"}));
  std::vector<std::string> layouts;
  for (const pugi::xpath_node& n : doc.select_nodes("//*[@class='series']"))
    layouts.push_back(n.node().attribute("data-layout").value());
  EXPECT_EQ(layouts, (std::vector<std::string>{"angled", "perpendicular"}));
  EXPECT_EQ(texts(doc, "//*[@data-layout='perpendicular']/circle/title"),
            (std::vector<std::string>{"60 arrivals/h: 120.0 s over 3 runs", "120 arrivals/h: 220.0 s over 3 runs"}));
  // The crashed run has no point of its own.
  EXPECT_EQ(texts(doc, "//*[@data-layout='angled']/circle/title"),
            (std::vector<std::string>{"60 arrivals/h: 220.0 s over 3 runs", "120 arrivals/h: 415.0 s over 2 runs"}));
  EXPECT_EQ(texts(doc, "//*[@class='legend-entry']/text"), (std::vector<std::string>{"angled", "perpendicular"}));
}

TEST(BatchReportTest, AisleBlockedPlotSaysWhenThereAreNoLotRuns) {
  const pugi::xml_document doc = parse(aisleBlockedVsArrivalsSvg(sampleRows()));
  EXPECT_EQ(texts(doc, "//*[@class='empty']"),
            std::vector<std::string>{"no whole-lot runs with lot figures in this batch"});
}

}  // namespace
}  // namespace hypark
