// End-to-end tests of `hypark inspect` on run logs: the real binary runs
// sumo_scenarios/garage with --log, then inspect summarizes it and --json
// prints it record by record.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/number_format.h"
#include "io/log_reader.h"
#include "support/hypark_command.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;
using test::CommandRun;
using test::fileText;
using test::runHypark;
using test::tempPath;
using test::writeFileText;

std::string pose(const pb::Pose2& p) {
  std::string out = "(";  // not `"(" + std::string`: GCC 12's -Wrestrict false positive
  out +=
      fixedNumber(p.x(), 2) + ", " + fixedNumber(p.y(), 2) + ", " + fixedNumber(p.theta() * 180.0 / M_PI, 1) + " deg)";
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

/// The one line that starts with `prefix` (failing the test if there is not exactly one).
std::string lineStarting(const std::string& text, const std::string& prefix) {
  std::string found;
  int n = 0;
  for (const std::string& l : lines(text))
    if (l.rfind(prefix, 0) == 0) {
      found = l;
      ++n;
    }
  EXPECT_EQ(n, 1) << "lines starting with \"" << prefix << "\" in:\n" << text;
  return found;
}

/// One `hypark run` of the garage scenario (the ego backs out of its space
/// and is handed back to SUMO), shared by the tests of this file.
class InspectRunLog : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    log_ = new std::string(tempPath("inspect_garage.log"));
    const CommandRun r = runHypark("run " + test::shippedScenario("garage") + " --log " + *log_);
    ASSERT_EQ(r.status, 0) << r.out << r.err;
  }
  static void TearDownTestSuite() {
    fs::remove(*log_);
    delete log_;
    log_ = nullptr;
  }
  static std::string* log_;
};
std::string* InspectRunLog::log_ = nullptr;

TEST_F(InspectRunLog, SummaryShowsHeaderCountsTakeOverPlansAndOutcome) {
  const LogReadResult log = readLog(*log_);
  int counts[8] = {};
  for (const pb::LogRecord& r : log.records) ++counts[r.record_case()];
  using R = pb::LogRecord;
  ASSERT_EQ(counts[R::kHeader], 1);
  ASSERT_EQ(counts[R::kTakeOver], 1);
  ASSERT_EQ(counts[R::kOutcome], 1);
  ASSERT_GE(counts[R::kPlan], 1);
  ASSERT_GT(counts[R::kStep], 0);

  const CommandRun r = runHypark("inspect " + *log_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::string& out = r.out;
  EXPECT_NE(lineStarting(out, "header: format 2, hypark ").find(", sumo SUMO "), std::string::npos);
  EXPECT_NE(lineStarting(out, "  command line: ").find("run "), std::string::npos);
  EXPECT_EQ(lineStarting(out, "  scenario: "), "  scenario: garage, seed 1");
  EXPECT_NE(lineStarting(out, "  sumo options: ").find("--collision.action warn"), std::string::npos);
  EXPECT_EQ(lineStarting(out, "records: "), "records: " + std::to_string(log.records.size()) + " (1 header, " +
                                                std::to_string(counts[R::kWorld]) + " world, " +
                                                std::to_string(counts[R::kPlan]) + " plan, 1 take_over, " +
                                                std::to_string(counts[R::kTrajectory]) + " trajectory, " +
                                                std::to_string(counts[R::kStep]) + " step, 1 outcome)");

  const pb::TakeOver& t = log.records[1].take_over();
  ASSERT_TRUE(log.records[1].has_take_over());
  EXPECT_EQ(lineStarting(out, "  take_over "), "  take_over at t " + fixedNumber(t.t_s(), 2) + " s: start " +
                                                   pose(t.start()) + ", " + fixedNumber(t.speed_mps(), 2) + " m/s" +
                                                   (t.was_parked() ? ", parked" : "") + "; goal " + pose(t.goal()) +
                                                   " " + t.goal_description());
  EXPECT_TRUE(t.was_parked());  // the garage's ego starts in its space
  EXPECT_NE(t.goal_description().find("garage_aisle_0"), std::string::npos) << t.goal_description();

  const std::string plan = lineStarting(out, "  plan garage at t " + fixedNumber(t.t_s(), 2) + " s: solved, length ");
  EXPECT_NE(plan.find(" ms"), std::string::npos) << plan;

  const std::string steps = lineStarting(out, "  steps: " + std::to_string(counts[R::kStep]) + ", t ");
  EXPECT_NE(steps.find("driven by SUMO after the hand-back"), std::string::npos) << steps;
  const std::string events = lineStarting(out, "  events: ");
  EXPECT_NE(events.find(" hand_back"), std::string::npos) << events;
  EXPECT_NE(events.find(" arrived"), std::string::npos) << events;

  const pb::Outcome& o = log.records.back().outcome();
  ASSERT_TRUE(log.records.back().has_outcome());
  EXPECT_EQ(o.status(), "exited");
  EXPECT_EQ(lineStarting(out, "  outcome: "),
            "  outcome: exited, length " + fixedNumber(o.length_m(), 2) + " m, cusps " + std::to_string(o.cusps()) +
                ", maneuver " + fixedNumber(o.maneuver_s(), 2) + " s, yield " + fixedNumber(o.yield_s(), 2) +
                " s, replans " + std::to_string(o.replans()) + ", collisions 0 hypark / 0 sumo, final error " +
                fixedNumber(o.final_pos_err_m(), 2) + " m / " + fixedNumber(o.final_heading_err_deg(), 1) + " deg");
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
  // The order: header, counts, then the records' lines in file order.
  EXPECT_LT(out.find("records: "), out.find("  take_over "));
  EXPECT_LT(out.find("  take_over "), out.find("  plan garage"));
  EXPECT_LT(out.find("  plan garage"), out.find("  outcome: "));
}

TEST_F(InspectRunLog, JsonPrintsOneLinePerRecord) {
  const LogReadResult log = readLog(*log_);
  const CommandRun r = runHypark("inspect --json " + *log_);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> json = lines(r.out);
  ASSERT_EQ(json.size(), log.records.size());
  const char* kinds[] = {"", "header", "world", "plan", "take_over", "trajectory", "step", "outcome"};
  for (std::size_t i = 0; i < json.size(); ++i) {
    const nlohmann::json j = nlohmann::json::parse(json[i]);
    ASSERT_EQ(j.size(), 1u) << json[i];
    EXPECT_TRUE(j.contains(kinds[log.records[i].record_case()])) << i << ": " << json[i].substr(0, 80);
  }
  const nlohmann::json outcome = nlohmann::json::parse(json.back())["outcome"];
  EXPECT_EQ(outcome["status"], "exited");
  EXPECT_DOUBLE_EQ(outcome["length_m"].get<double>(), log.records.back().outcome().length_m());
  // Every field is printed, defaults included (.proto names).
  for (const char* key : {"reason", "cusps", "maneuver_s", "yield_s", "replans", "collisions_hypark", "collisions_sumo",
                          "final_pos_err_m", "final_heading_err_deg"})
    EXPECT_TRUE(outcome.contains(key)) << key;
  const nlohmann::json step = nlohmann::json::parse(json[json.size() / 2])["step"];
  for (const char* key : {"t_s", "commanded", "reported", "speed_mps", "gear", "holding", "events", "nearby"})
    EXPECT_TRUE(step.contains(key)) << key;
}

TEST_F(InspectRunLog, CutLogWarnsAndShowsWhatIsThere) {
  const std::string bytes = fileText(*log_);
  const std::string cut = tempPath("inspect_cut.log");
  writeFileText(cut, bytes.substr(0, bytes.size() / 2));
  const LogReadResult log = readLog(cut);
  ASSERT_TRUE(log.truncated_tail);
  const CommandRun r = runHypark("inspect " + cut);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("hypark inspect: warning: " + cut + ": last record at byte "), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("\nwarning: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  outcome: - (the log ends before the run's outcome)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("records: " + std::to_string(log.records.size()) + " ("), std::string::npos) << r.out;
  const CommandRun j = runHypark("inspect --json " + cut);
  EXPECT_EQ(j.status, 0);
  EXPECT_EQ(lines(j.out).size(), log.records.size());
  EXPECT_NE(j.err.find("warning: "), std::string::npos);
  fs::remove(cut);
}

TEST_F(InspectRunLog, CorruptLogIsAOneLineErrorWithTheOffset) {
  const LogReadResult log = readLog(*log_);
  std::string bytes = fileText(*log_);
  // The record after the take-over: its first body byte becomes tag 0 (no
  // field). The CRC-32 of the record finds it before protobuf would.
  const std::size_t at = log.record_offsets[2];
  const std::size_t size = log.records[2].ByteSizeLong();
  bytes[at + (size < 128 ? 1 : size < 16384 ? 2 : 3) + 4] = '\0';
  const std::string bad = tempPath("inspect_bad.log");
  writeFileText(bad, bytes);
  for (const char* flags : {"", "--json "}) {
    const CommandRun r = runHypark(std::string("inspect ") + flags + bad);
    EXPECT_EQ(r.status, 1) << flags;
    EXPECT_EQ(r.out, "") << flags;
    const std::string want = "hypark inspect: " + bad + ": corrupt record at byte " + std::to_string(at) +
                             " (the CRC-32 of its " + std::to_string(size) + " bytes is 0x";
    EXPECT_EQ(r.err.rfind(want, 0), 0u) << flags << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << flags << r.err;
  }
  fs::remove(bad);
}

}  // namespace
}  // namespace hypark
