// `hypark run --write-roadmap` and `--roadmap`: a run's roadmaps written to a
// file and planned on by the next run of the same scenario, which then builds
// none and drives the same maneuver, record for record; a file that does not
// fit the run is refused in one line.
#include <gtest/gtest.h>

#include <string>

#include "io/exit_codes.h"
#include "io/log_compare.h"
#include "io/run_log.h"
#include "support/hypark_command.h"
#include "support/managed_lot.h"
#include "support/planner_runs.h"

namespace hypark {
namespace {

using test::builtARoadmap;
using test::CommandRun;

TEST(RunRoadmap, TheNextRunPlansOnTheWrittenRoadmapsAndDrivesTheSame) {
  const test::ScratchDir dir("run_roadmap");
  const std::string scenario = test::shippedScenario("perpendicular_lot");
  const std::string file = dir.path("lot.roadmap"), first = dir.path("first.hlog"), again = dir.path("again.hlog");
  const CommandRun a = test::runHypark("run " + scenario + " --k 3 --write-roadmap " + file + " --log " + first);
  ASSERT_EQ(a.status, kExitOk) << a.err;
  const CommandRun b = test::runHypark("run " + scenario + " --k 3 --roadmap " + file + " --log " + again);
  ASSERT_EQ(b.status, kExitOk) << b.err;

  const RunRecord built = readRunLog(first), loaded = readRunLog(again);
  ASSERT_FALSE(built.plans.empty());
  ASSERT_EQ(built.plans.size(), loaded.plans.size());
  EXPECT_TRUE(builtARoadmap(built.plans.front().result));
  for (const LoggedPlan& p : loaded.plans) EXPECT_FALSE(builtARoadmap(p.result)) << "a plan built a roadmap again";
  // Everything but the wall-clock figures is the same, record for record.
  const LogComparison same = compareRunLogs(first, again);
  EXPECT_TRUE(same.first_difference.empty()) << same.first_difference;
  EXPECT_GT(same.records_compared, 100);
}

TEST(RunRoadmap, AFileOfAnotherSeedIsRefusedNamingTheFileAndTheKeyPart) {
  const test::ScratchDir dir("run_roadmap_seed");
  const std::string scenario = test::shippedScenario("perpendicular_lot");
  const std::string file = dir.path("lot.roadmap"), log = dir.path("run.hlog");
  ASSERT_EQ(test::runHypark("run " + scenario + " --k 1 --write-roadmap " + file).status, kExitOk);
  // An earlier log of that name survives the refused run.
  test::writeFileText(log, "earlier");
  const CommandRun r = test::runHypark("run " + scenario + " --k 1 --seed 9 --roadmap " + file + " --log " + log);
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_TRUE(test::isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("key part \"seed\" differs"), std::string::npos) << r.err;
  EXPECT_EQ(test::fileText(log), "earlier");
}

TEST(RunRoadmap, AMissingOrBrokenFileIsRefusedBeforeTheSimulationStarts) {
  const test::ScratchDir dir("run_roadmap_broken");
  const std::string scenario = test::shippedScenario("perpendicular_lot");
  const CommandRun missing = test::runHypark("run " + scenario + " --roadmap " + dir.path("none.roadmap"));
  EXPECT_EQ(missing.status, kExitBadInput);
  EXPECT_TRUE(test::isOneLine(missing.err)) << missing.err;
  EXPECT_NE(missing.err.find("none.roadmap"), std::string::npos) << missing.err;
  const std::string broken = dir.path("broken.roadmap");
  test::writeFileText(broken, "not a roadmap file");
  const CommandRun bad = test::runHypark("run " + scenario + " --json --roadmap " + broken);
  EXPECT_EQ(bad.status, kExitBadInput);
  EXPECT_TRUE(test::isOneLine(bad.err)) << bad.err;
  EXPECT_TRUE(bad.out.empty()) << "no run: " << bad.out;
}

TEST(RunRoadmap, AWholeLotPlansEveryCarOnTheWrittenRoadmaps) {
  const test::ManagedLot lot;
  const std::string file = lot.dir.path("lot.roadmap"), first = lot.dir.path("first.hlog"),
                    again = lot.dir.path("again.hlog");
  ASSERT_EQ(test::runHypark("run " + lot.scenario + " --write-roadmap " + file + " --log " + first).status, kExitOk);
  const CommandRun b = test::runHypark("run " + lot.scenario + " --roadmap " + file + " --log " + again);
  ASSERT_EQ(b.status, kExitOk) << b.err;
  const RunRecord built = readRunLog(first), loaded = readRunLog(again);
  int plans = 0, built_plans = 0;
  for (const auto& car : built.vehicles)
    for (const LoggedPlan& p : car.plans) built_plans += builtARoadmap(p.result) ? 1 : 0;
  for (const auto& car : loaded.vehicles)
    for (const LoggedPlan& p : car.plans) {
      ++plans;
      EXPECT_FALSE(builtARoadmap(p.result)) << car.vehicle << " built a roadmap again";
    }
  EXPECT_GT(plans, 3);
  EXPECT_GT(built_plans, 0);
  const LogComparison same = compareRunLogs(first, again);
  EXPECT_TRUE(same.first_difference.empty()) << same.first_difference;
}

}  // namespace
}  // namespace hypark
