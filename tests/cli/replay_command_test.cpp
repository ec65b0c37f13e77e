// `hypark replay` on real run logs: every shipped scenario reproduces bit for
// bit and replans identically; a tampered log diverges at the tampered step;
// two runs with the same inputs and seed write the same log apart from the
// wall-clock fields.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "generate/tpcap_scenario.h"
#include "io/log_reader.h"
#include "io/log_writer.h"
#include "io/tpcap_reader.h"
#include "support/hypark_command.h"
#include "support/scratch_dir.h"
#include "support/tpcap_dir.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;
using test::runHypark;
using test::shippedScenario;
using test::tempPath;

/// Writes edited records as a log with valid checksums (as a user's edit through the writer would).
void writeLog(const std::string& path, const std::vector<pb::LogRecord>& records) {
  LogWriter w(path);
  for (const pb::LogRecord& r : records) w.write(r);
  w.finish();
}

class ShippedScenarioReplay : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenarioReplay, ReproducesBitForBitAndReplansIdentically) {
  const std::string log = tempPath("replay.log");
  const auto run = runHypark("run " + shippedScenario(GetParam()) + " --log " + log);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = runHypark("replay " + log + " --replan");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("replay: reproduced"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("identical"), std::string::npos) << r.out;
  fs::remove(log);
}

INSTANTIATE_TEST_SUITE_P(SumoScenarios, ShippedScenarioReplay,
                         ::testing::Values("perpendicular_lot", "perpendicular_lot/forward_in.pbtxt", "street_parallel",
                                           "angled_lot", "garage"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(Replay, AConvertedTpcapCaseReproduces) {
  const std::string dir = tempPath("replay_tpcap"), log = tempPath("replay_tpcap.log");
  writeTpcapScenario(readTpcapFile(test::tpcapCase(4)), dir);
  const auto run = runHypark("run " + dir + " --log " + log + " --json");
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  const auto r = runHypark("replay " + log + " --replan");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  fs::remove_all(dir);
  fs::remove(log);
}

TEST(Replay, ATamperedStepIsTheFirstDivergence) {
  const std::string log = tempPath("tamper.log"), bad = tempPath("tampered.log");
  ASSERT_EQ(runHypark("run " + shippedScenario("angled_lot") + " --log " + log).status, 0);
  std::vector<pb::LogRecord> records = readLog(log).records;
  int steps = 0;
  double t = 0;
  for (pb::LogRecord& r : records)
    if (r.has_step() && ++steps == 40) {
      r.mutable_step()->mutable_commanded_sumo()->set_x(r.step().commanded_sumo().x() + 0.5);
      t = r.step().t_s();
    }
  ASSERT_GT(steps, 40);
  writeLog(bad, records);
  const auto r = runHypark("replay " + bad);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("diverged after 40 steps"), std::string::npos) << r.out;
  std::ostringstream at;
  at << "t = " << t << " s";
  EXPECT_NE(r.out.find(at.str()), std::string::npos) << r.out;
  fs::remove(log);
  fs::remove(bad);
}

TEST(Replay, EveryLoggedPoseAndTheOutcomeAreCompared) {
  const std::string log = tempPath("tamper_fields.log"), bad = tempPath("tampered_fields.log");
  ASSERT_EQ(runHypark("run " + shippedScenario("angled_lot") + " --log " + log).status, 0);
  const std::vector<pb::LogRecord> records = readLog(log).records;
  // Each edit leaves SUMO's commands as they were: only the comparison of
  // that field can find it. The edit applies to step 40, the outcome or the
  // take-over (by `kind`), and replay must name `named`.
  struct Edit {
    pb::LogRecord::RecordCase kind;
    std::function<void(pb::LogRecord&)> apply;
    std::string named;
  };
  const auto step = pb::LogRecord::kStep, outcome = pb::LogRecord::kOutcome, take_over = pb::LogRecord::kTakeOver;
  const std::vector<Edit> edits = {
      {step, [](pb::LogRecord& r) { r.mutable_step()->mutable_reported()->set_x(r.step().reported().x() * 2); },
       "step 40 (t = "},
      {step,
       [](pb::LogRecord& r) { r.mutable_step()->mutable_reported()->set_theta(r.step().reported().theta() + 0.01); },
       "reported.theta: the log has "},
      {step, [](pb::LogRecord& r) { r.mutable_step()->mutable_commanded()->set_y(r.step().commanded().y() + 0.5); },
       "commanded.y: the log has "},
      {step,
       [](pb::LogRecord& r) {
         r.mutable_step()->mutable_reported_sumo()->set_angle_deg(r.step().reported_sumo().angle_deg() + 1);
       },
       "reported_sumo.angle_deg: the log has "},
      {outcome, [](pb::LogRecord& r) { r.mutable_outcome()->set_steps(r.outcome().steps() + 1); },
       "outcome: steps: the log has "},
      {outcome,
       [](pb::LogRecord& r) {
         r.mutable_outcome()->set_final_heading_err_deg(r.outcome().final_heading_err_deg() + 0.5);
       },
       "outcome: final_heading_err_deg: the log has "},
      {outcome,
       [](pb::LogRecord& r) { r.mutable_outcome()->set_max_command_err_m(r.outcome().max_command_err_m() + 0.1); },
       "outcome: max_command_err_m: the log has "},
      {take_over,
       [](pb::LogRecord& r) { r.mutable_take_over()->mutable_start()->set_x(r.take_over().start().x() + 0.1); },
       "take-over (t = "},
  };
  for (const Edit& e : edits) {
    std::vector<pb::LogRecord> changed = records;
    int steps = 0;
    for (pb::LogRecord& r : changed) {
      if (r.record_case() != e.kind) continue;
      if (e.kind != step || ++steps == 40) e.apply(r);
    }
    writeLog(bad, changed);
    const auto r = runHypark("replay " + bad);
    EXPECT_EQ(r.status, 2) << e.named << ": " << r.out << r.err;
    EXPECT_NE(r.out.find(e.named), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("reproduced"), std::string::npos) << r.out;
  }
  fs::remove(log);
  fs::remove(bad);
}

TEST(Replay, ATamperedPlanIsFoundByReplan) {
  const std::string log = tempPath("tamper_plan.log"), bad = tempPath("tampered_plan.log");
  ASSERT_EQ(runHypark("run " + shippedScenario("garage") + " --log " + log).status, 0);
  std::vector<pb::LogRecord> records = readLog(log).records;
  for (pb::LogRecord& r : records)
    if (r.has_plan()) {
      pb::Segment* s = r.mutable_plan()->mutable_result()->mutable_path()->mutable_segments(0);
      s->set_length_m(s->length_m() + 1e-9);
    }
  writeLog(bad, records);
  const auto r = runHypark("replay " + bad + " --replan");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("replan: differs: plan 1"), std::string::npos) << r.out;
  fs::remove(log);
  fs::remove(bad);
}

TEST(Replay, LogsThatCannotBeReplayedAreOneLineErrors) {
  const std::string plan_log = tempPath("plan_only.log");
  ASSERT_EQ(runHypark("plan --example reverse-in --k 1 --log " + plan_log).status, 0);
  auto r = runHypark("replay " + plan_log);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("not a hypark run log"), std::string::npos) << r.err;
  r = runHypark("replay /nonexistent.log");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("/nonexistent.log"), std::string::npos) << r.err;
  fs::remove(plan_log);
}

TEST(Replay, AMovedScenarioFolderIsNamed) {
  const test::ScratchDir dir("replay_moved");
  fs::copy(shippedScenario("garage"), dir.path("garage"), fs::copy_options::recursive);
  const std::string log = dir.path("garage.hlog");
  ASSERT_EQ(runHypark("run " + dir.path("garage") + " --log " + log).status, 0);
  fs::rename(dir.path("garage"), dir.path("moved"));
  const auto r = runHypark("replay " + log);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find(dir.path("garage") + "/garage.sumocfg: cannot read SUMO configuration"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("Process Error"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(Replay, GuiWithoutADisplaySaysSo) {
  const std::string log = tempPath("gui.log");
  ASSERT_EQ(runHypark("run " + shippedScenario("angled_lot") + " --log " + log).status, 0);
  const auto r = runHypark("replay " + log + " --gui");  // the test environment has no display
  if (std::getenv("DISPLAY") == nullptr && std::getenv("WAYLAND_DISPLAY") == nullptr) {
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("needs a display"), std::string::npos) << r.err;
  }
  fs::remove(log);
}

// Everything but the wall clock: creation time, plan times and phase timings.
std::string withoutWallClock(std::vector<pb::LogRecord> records) {
  std::string bytes;
  for (pb::LogRecord& r : records) {
    if (r.has_header()) r.mutable_header()->clear_created_utc();
    if (r.has_plan()) {
      r.mutable_plan()->mutable_result()->clear_plan_ms();
      r.mutable_plan()->mutable_result()->clear_timings();
    }
    if (r.has_outcome()) r.mutable_outcome()->clear_plan_ms();
    bytes += r.SerializeAsString();
  }
  return bytes;
}

TEST(Replay, SameInputsAndSeedGiveTheSameLog) {
  const std::string log = tempPath("same.log"), first = tempPath("same_first.log");
  ASSERT_EQ(runHypark("run " + shippedScenario("perpendicular_lot") + " --seed 4 --log " + log).status, 0);
  fs::rename(log, first);
  ASSERT_EQ(runHypark("run " + shippedScenario("perpendicular_lot") + " --seed 4 --log " + log).status, 0);
  const auto a = readLog(first).records, b = readLog(log).records;
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(withoutWallClock(a) == withoutWallClock(b));
  // And a different seed gives a different plan.
  ASSERT_EQ(runHypark("run " + shippedScenario("perpendicular_lot") + " --seed 5 --log " + log).status, 0);
  EXPECT_FALSE(withoutWallClock(a) == withoutWallClock(readLog(log).records));
  fs::remove(log);
  fs::remove(first);
}

}  // namespace
}  // namespace hypark
