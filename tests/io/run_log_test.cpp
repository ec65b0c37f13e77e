// The records of a `hypark run` log: each one written by LogWriter reads back
// through readRunLog with every field, and a log cut anywhere inside its last
// record still gives every earlier one.
#include "io/run_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/input_error.h"
#include "io/log_reader.h"
#include "io/log_writer.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;

std::string tempLog(const std::string& name) {
  return (fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".log")).string();
}

ScenarioSpec spec() {
  ScenarioSpec s;
  s.name = "lot";
  s.sumocfg = "/data/lot.sumocfg";
  s.ego = "ego";
  s.goal = ParkInGoal{"north", 4};
  s.seed = 7;
  s.planner.k = 3;
  s.execution.yield_horizon_s = 4.5;
  return s;
}

RunStep step(double t) {
  RunStep s;
  s.t_s = t;
  s.commanded = {1.5 + t, -2.25, 0.125};
  s.reported = s.commanded;
  s.commanded_sumo = {4.25 + t, -2.0, 82.5};
  s.reported_sumo = s.commanded_sumo;
  s.speed_mps = 1.25;
  s.gear = Gear::Reverse;
  s.holding = true;
  s.nearby.push_back({"car 1", {Point2{0, 0}, {4, 0}, {4, 2}, {0, 2}}, 3.5});
  s.events = {"yield car 1"};
  s.sumo_length_m = 2.5;
  return s;
}

void writeRun(const std::string& path, int steps) {
  LogWriter w(path);
  w.writeRunHeader({"hypark", "run", "x"}, "0.1.0", "SUMO 1.15.0", spec(), {"-c", "/data/lot.sumocfg"});
  TakeOver t{3.1, CarModel{}, {1, 2, 0.5}, {4, 5, 60}, 2.5, true, {9, 8, 1.5}, {10, 11, 0}, "north:4"};
  w.writeTakeOver(t);
  WorldSpec world;
  world.bounds = {0, 0, 50, 20};
  world.obstacles.push_back({ObstacleKind::Car, "parked 3", {{1, 1}, {5, 1}, {5, 3}, {1, 3}}, 0.0});
  w.writeWorld(world, 3.1);
  Trajectory traj;
  traj.points.push_back({0.0, {1, 2, 0.5}, 0.0, Gear::Forward, 0.0});
  traj.points.push_back({0.1, {1.01, 2, 0.5}, 0.1, Gear::Forward, 0.01});
  w.writeTrajectory(traj, 3.1);
  for (int i = 0; i < steps; ++i) w.writeStep(step(3.2 + 0.1 * i));
  RunOutcome o;
  o.status = RunStatus::Parked;
  o.reason = "";
  o.goal_kind = "park_in";
  o.length_m = 12.5;
  o.cusps = 2;
  o.yield_s = 1.5;
  o.collisions_sumo = 1;
  w.writeOutcome(o);
  w.finish();
}

TEST(RunLog, EveryRunRecordReadsBack) {
  const std::string path = tempLog("run_records");
  writeRun(path, 3);
  const RunRecord log = readRunLog(path);
  ASSERT_TRUE(log.header.scenario.has_value());
  EXPECT_EQ(log.header.scenario->sumocfg, "/data/lot.sumocfg");
  EXPECT_EQ(std::get<ParkInGoal>(log.header.scenario->goal).space_index, 4);
  EXPECT_EQ(log.header.scenario->planner.k, 3);
  EXPECT_EQ(log.header.scenario->execution.yield_horizon_s, 4.5);
  EXPECT_EQ(log.header.seed, 7u);
  EXPECT_EQ(log.header.sumo_args, (std::vector<std::string>{"-c", "/data/lot.sumocfg"}));
  ASSERT_TRUE(log.take_over.has_value());
  EXPECT_EQ(log.take_over->t_s, 3.1);
  EXPECT_TRUE(log.take_over->was_parked);
  EXPECT_EQ(log.take_over->goal_sumo.y, 11.0);
  EXPECT_EQ(log.take_over->goal_description, "north:4");
  EXPECT_EQ(log.take_over->car.wheelbase_m, CarModel{}.wheelbase_m);
  ASSERT_EQ(log.worlds.size(), 1u);
  EXPECT_EQ(log.worlds[0].t_s, 3.1);
  EXPECT_EQ(log.worlds[0].world.obstacles[0].id, "parked 3");
  ASSERT_EQ(log.trajectories.size(), 1u);
  EXPECT_EQ(log.trajectories[0].trajectory.points[1].pose.x, 1.01);
  ASSERT_EQ(log.steps.size(), 3u);
  const RunStep& s = log.steps[1];
  const RunStep want = step(3.2 + 0.1);
  EXPECT_EQ(s.t_s, want.t_s);
  EXPECT_EQ(s.commanded_sumo.x, want.commanded_sumo.x);
  EXPECT_EQ(s.reported.theta, want.reported.theta);
  EXPECT_EQ(s.gear, Gear::Reverse);
  EXPECT_TRUE(s.holding);
  ASSERT_EQ(s.nearby.size(), 1u);
  EXPECT_EQ(s.nearby[0].footprint[2].y, 2.0);
  EXPECT_EQ(s.events, want.events);
  EXPECT_EQ(s.sumo_length_m, 2.5);
  ASSERT_TRUE(log.outcome.has_value());
  EXPECT_EQ(log.outcome->status, RunStatus::Parked);
  EXPECT_EQ(log.outcome->cusps, 2);
  EXPECT_EQ(log.outcome->collisions_sumo, 1);
  EXPECT_FALSE(log.truncated_tail);
  fs::remove(path);
}

// Offsets where each record (its size prefix) starts, and the end.
std::vector<std::size_t> recordStarts(const std::string& path, std::size_t file_size) {
  std::vector<std::size_t> starts = readLog(path).record_offsets;
  starts.push_back(file_size);
  return starts;
}

TEST(RunLog, ACutInsideTheLastStepKeepsEveryEarlierRecord) {
  const std::string full = tempLog("run_full"), cut = tempLog("run_cut");
  writeRun(full, 5);
  std::ifstream in(full, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const std::vector<std::size_t> starts = recordStarts(full, bytes.size());
  // header, take-over, world, trajectory, 5 steps, outcome: 10 records.
  ASSERT_EQ(starts.size(), 11u);
  const std::size_t step5_start = starts[8], step5_end = starts[9];
  for (std::size_t end = step5_start + 1; end < step5_end; ++end) {
    std::ofstream(cut, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(end));
    const RunRecord log = readRunLog(cut);
    ASSERT_TRUE(log.truncated_tail) << end;
    ASSERT_EQ(log.steps.size(), 4u) << end;
    ASSERT_TRUE(log.take_over.has_value());
    ASSERT_EQ(log.trajectories.size(), 1u);
    ASSERT_FALSE(log.outcome.has_value());
  }
  EXPECT_EQ(readRunLog(full).steps.size(), 5u);
  for (const auto& p : {full, cut}) fs::remove(p);
}

TEST(RunLog, AnUnknownOutcomeStatusNamesTheRecord) {
  const std::string path = tempLog("run_bad_status");
  pb::LogRecord header;
  {
    LogWriter w(path);
    w.writeRunHeader({"hypark"}, "0.1.0", "", spec(), {});
    w.finish();
    header = readLog(path).records[0];
  }
  // A status no hypark writes, in a record with valid checksums (as a user's
  // edit through the writer gives).
  pb::LogRecord outcome;
  outcome.mutable_outcome()->set_status("wrong");
  {
    LogWriter w(path);
    w.write(header);
    w.write(outcome);
    w.finish();
  }
  try {
    readRunLog(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("record 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("wrong"), std::string::npos) << e.what();
  }
  fs::remove(path);
}

}  // namespace
}  // namespace hypark
