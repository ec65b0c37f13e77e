// `hypark batch` and `hypark merge` end to end: the real binary, real SUMO
// runs, child processes that crash or overrun on purpose, an interrupted
// batch that resumes, and shards that merge into the unsharded result.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "batch/batch_csv.h"
#include "io/batch_spec_reader.h"
#include "support/batch_rows.h"
#include "support/hypark_command.h"
#include "support/scratch_dir.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;
using test::runHypark;
using test::shippedScenario;
using test::tempPath;

/// A batch's scratch folder: its spec and its output folder.
struct BatchDir : test::ScratchDir {
  explicit BatchDir(const std::string& name) : ScratchDir("hypark_batch_" + name) {}
  std::string spec(const std::string& text, const std::string& name = "spec.pbtxt") const { return write(name, text); }
  std::string out(const std::string& name = "out") const { return path(name); }
};

std::map<std::string, BatchRow> byRunId(const std::vector<BatchRow>& rows) {
  std::map<std::string, BatchRow> m;
  for (const BatchRow& r : rows) m[r.run_id] = r;
  return m;
}

// The CSV without the wall-clock columns (plan_ms, wall_s) and the memory
// figure (max_rss_kb), for comparing runs.
std::string withoutWallClock(std::vector<BatchRow> rows) {
  std::string s;
  for (BatchRow& r : rows) {
    r.outcome.plan_ms = 0;
    r.wall_s = 0;
    r.max_rss_kb = 0;
    s += csvRow(r);
  }
  return s;
}

const char* kSmallBatch = R"(
scenarios: "%SCEN%/angled_lot"
families { name: "perp" layout: "perpendicular" spaces_per_row: 6 occupancy: 0.5 }
families { name: "angled" layout: "angled" spaces_per_row: 6 occupancy: 0.5 }
seeds: 1 seeds: 2
configs { name: "cprm" planner { k: 1 } }
configs { name: "hybrid3" planner { k: 3 } }
jobs: 2
time_limit_s: 120
)";

std::string withScenarios(std::string text) {
  const std::string dir = std::string(HYPARK_SOURCE_DIR) + "/sumo_scenarios";
  for (auto at = text.find("%SCEN%"); at != std::string::npos; at = text.find("%SCEN%")) text.replace(at, 6, dir);
  return text;
}

TEST(Batch, ASmallBatchWritesEveryRowTheReportAndThePlots) {
  BatchDir d("small");
  const auto r = runHypark("batch " + d.spec(withScenarios(kSmallBatch)) + " --output " + d.out());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const std::vector<BatchRow> rows = readCsvFile(d.out() + "/results.csv");
  // 1 scenario × 2 configs × 2 seeds + 2 families × 1 combination × 2 seeds × 2 configs.
  ASSERT_EQ(rows.size(), 12u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].index, static_cast<int>(i));  // in run order
    EXPECT_TRUE(rows[i].status() == "parked" || rows[i].status() == "exited")
        << rows[i].run_id << ": " << rows[i].outcome.reason;
    EXPECT_TRUE(fs::exists(d.out() + "/" + rows[i].log_file)) << rows[i].log_file;
  }
  EXPECT_EQ(rows[0].family, "");
  EXPECT_FALSE(rows[0].params.has_value());
  EXPECT_EQ(rows[4].family, "perp");
  ASSERT_TRUE(rows[4].params.has_value());
  EXPECT_EQ(rows[4].params->layout, "perpendicular");
  EXPECT_EQ(withoutWallClock(readBatchResultsPb(d.out() + "/results.pb")), withoutWallClock(rows));
  std::ifstream md(d.out() + "/summary.md");
  std::stringstream summary;
  summary << md.rdbuf();
  for (const char* want : {"perp", "angled", "cprm", "hybrid3"})
    EXPECT_NE(summary.str().find(want), std::string::npos) << want;
  for (const char* plot : {"plot_plan_time.svg", "plot_cusps.svg", "plot_success_vs_occupancy.svg"})
    EXPECT_GT(fs::file_size(d.out() + "/" + plot), 100u) << plot;
}

TEST(Batch, CrashesAndTimeoutsAreRowsAndTheOthersComplete) {
  BatchDir d("faults");
  const std::string spec = d.spec(withScenarios(R"(
scenarios: "%SCEN%/angled_lot"
configs { name: "fine" planner { k: 1 } }
configs { name: "crash" extra_args: "--test-crash" }
configs { name: "slow" extra_args: "--test-sleep-s" extra_args: "60" }
jobs: 2
time_limit_s: 15
)"));
  const auto r = runHypark("batch " + spec + " --output " + d.out());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto rows = byRunId(readCsvFile(d.out() + "/results.csv"));
  ASSERT_EQ(rows.size(), 3u);
  const std::string base = shippedScenario("angled_lot");
  EXPECT_EQ(rows.at(base + "|fine|seed=1").status(), "parked");
  EXPECT_EQ(rows.at(base + "|crash|seed=1").status(), "crashed");
  // SIGSEGV, or SIGABRT where a sanitizer catches the segfault and aborts.
  EXPECT_NE(rows.at(base + "|crash|seed=1").outcome.reason.find("killed by SIG"), std::string::npos)
      << rows.at(base + "|crash|seed=1").outcome.reason;
  // The limit leaves the fine run room under a sanitizer on a loaded machine
  // (3 s once timed it out there), and still cuts the 60 s sleeper short.
  EXPECT_EQ(rows.at(base + "|slow|seed=1").status(), "timeout");
  EXPECT_LT(rows.at(base + "|slow|seed=1").wall_s, 25.0);
}

TEST(Batch, AnInterruptedBatchResumesWithoutRedoingFinishedRuns) {
  BatchDir d("resume");
  const std::string spec = d.spec(withScenarios(R"(
scenarios: "%SCEN%/angled_lot"
seeds: 1 seeds: 2 seeds: 3 seeds: 4 seeds: 5 seeds: 6
configs { name: "cprm" planner { k: 1 } }
jobs: 1
)"));
  const std::string csv = d.out() + "/results.csv";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string out = d.out();
    ::execl(HYPARK_BINARY, HYPARK_BINARY, "batch", spec.c_str(), "--output", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait for two finished rows, then interrupt.
  test::waitForBatchRows(csv, 2, 30);
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::vector<BatchRow> before = readCsvFile(csv);
  ASSERT_GE(before.size(), 2u);
  ASSERT_LT(before.size(), 6u) << "the batch finished before it could be interrupted";
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 128 + SIGINT);

  const auto r = runHypark("batch " + spec + " --output " + d.out());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto after = byRunId(readCsvFile(csv));
  ASSERT_EQ(after.size(), 6u);
  for (const BatchRow& b : before) {  // kept as they were: not run again
    EXPECT_EQ(after.at(b.run_id).wall_s, b.wall_s) << b.run_id;
    EXPECT_EQ(after.at(b.run_id).outcome.plan_ms, b.outcome.plan_ms) << b.run_id;
  }
}

TEST(Batch, ShardsMergeIntoTheUnshardedResult) {
  BatchDir d("shards");
  const std::string spec = d.spec(withScenarios(R"(
scenarios: "%SCEN%/angled_lot"
families { name: "perp" layout: "perpendicular" spaces_per_row: 6 occupancy: 0.3 occupancy: 0.6 }
seeds: 1 seeds: 2
configs { name: "cprm" planner { k: 1 } }
jobs: 2
)"));
  ASSERT_EQ(runHypark("batch " + spec + " --output " + d.out("whole")).status, 0);
  ASSERT_EQ(runHypark("batch " + spec + " --shard 0/2 --output " + d.out("s0")).status, 0);
  ASSERT_EQ(runHypark("batch " + spec + " --shard 1/2 --output " + d.out("s1")).status, 0);
  EXPECT_LT(readCsvFile(d.out("s0") + "/results.csv").size(), readCsvFile(d.out("whole") + "/results.csv").size());
  const auto m = runHypark("merge " + d.out("s1") + " " + d.out("s0") + " --output " + d.out("merged"));
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(withoutWallClock(readCsvFile(d.out("merged") + "/results.csv")),
            withoutWallClock(readCsvFile(d.out("whole") + "/results.csv")));
  for (const BatchRow& r : readCsvFile(d.out("merged") + "/results.csv"))
    EXPECT_TRUE(fs::exists(d.out("merged") + "/" + r.log_file)) << r.log_file;
}

TEST(Batch, EachTrafficDirectionOfAFamilyIsARunOnItsOwnStreet) {
  // Three values of the list, one of them wrong: three runs, one a row that
  // names the wrong value; the other two run on their own generated street.
  BatchDir d("directions");
  const auto r = runHypark("batch " + d.spec(R"(
families {
  name: "street" layout: "parallel" rows: 1 spaces_per_row: 4 space_width_m: 6.5 space_length_m: 2.4
  aisle_width_m: 6.4 occupancy: 0.5 traffic_per_hour: 300
  traffic_direction: "same" traffic_direction: "opposite" traffic_direction: "up"
}
configs { name: "cprm" planner { k: 1 } }
time_limit_s: 120
)") + " --output " + d.out());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const std::vector<BatchRow> rows = readCsvFile(d.out() + "/results.csv");
  ASSERT_EQ(rows.size(), 3u);
  std::set<std::string> run_ids, scenarios;
  for (const BatchRow& row : rows) {
    ASSERT_TRUE(row.params.has_value()) << row.run_id;
    run_ids.insert(row.run_id);
    scenarios.insert(row.scenario);
  }
  EXPECT_EQ(run_ids.size(), 3u);
  EXPECT_EQ(rows[0].params->traffic_direction, "same");
  EXPECT_EQ(rows[1].params->traffic_direction, "opposite");
  EXPECT_EQ(rows[2].params->traffic_direction, "up");
  EXPECT_EQ(rows[0].scenario, "parallel_r1_s4_occ0.50_park_in_t300_same_w6.5_l2.4_a6.4_seed1");
  EXPECT_EQ(rows[1].scenario, "parallel_r1_s4_occ0.50_park_in_t300_w6.5_l2.4_a6.4_seed1");
  for (const BatchRow& row : {rows[0], rows[1]}) {
    EXPECT_TRUE(row.status() == "parked" || row.status() == "blocked") << row.run_id << ": " << row.outcome.reason;
    EXPECT_EQ(row.outcome.collisions_hypark, 0) << row.run_id;
  }
  EXPECT_EQ(rows[2].status(), "error");
  EXPECT_NE(rows[2].outcome.reason.find("traffic_direction: \"up\" is not opposite or same"), std::string::npos)
      << rows[2].outcome.reason;
  // Each run had its own folder: the same-direction street has the second eastbound lane.
  std::set<std::string> lane_counts;
  for (const auto& e : fs::directory_iterator(d.out() + "/scenarios/street")) {
    std::ifstream in(e.path() / "lot.edg.xml");
    std::stringstream edg;
    edg << in.rdbuf();
    lane_counts.insert(edg.str().find("<edge id=\"eastbound\" from=\"street_w\" to=\"street_e\" numLanes=\"2\"") !=
                               std::string::npos
                           ? "two"
                           : "one");
  }
  EXPECT_EQ(lane_counts, (std::set<std::string>{"one", "two"}));
  // The summary names the direction among the family's varying parameters.
  std::ifstream md(d.out() + "/summary.md");
  std::stringstream summary;
  summary << md.rdbuf();
  EXPECT_NE(summary.str().find("traffic_direction opposite, same, up"), std::string::npos) << summary.str();
}

TEST(Batch, BadSpecsAreOneLineErrors) {
  BatchDir d("bad");
  for (const std::string& text :
       {std::string("scenarios: \"/nonexistent/x\" output: \"o\""), std::string("jobs: 2 output: \"o\""),
        std::string("scenarios: \"/tmp/*nothing_matches*\" output: \"o\""),
        withScenarios("scenarios: \"%SCEN%/angled_lot\" configs { name: \"a\" } configs { name: \"a\" } output: \"o\""),
        std::string("scenarios: 3")}) {
    const auto r = runHypark("batch " + d.spec(text));
    EXPECT_EQ(r.status, 1) << text << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("spec.pbtxt"), std::string::npos) << r.err;
  }
  const auto r = runHypark("batch " + d.spec(withScenarios("scenarios: \"%SCEN%/angled_lot\"")) + " --output " +
                           d.out() + " --shard 3/2");
  EXPECT_EQ(r.status, 1) << r.err;
}

}  // namespace
}  // namespace hypark
