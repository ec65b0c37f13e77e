#include "sumo/maneuver_executor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sumo/sumo_bridge.h"
#include "sumo/sumo_pose.h"
#include "sumo/world_extraction.h"
#include "support/lot_scenario.h"

namespace hypark {
namespace {

struct StepRecorder : RunObserver {
  std::vector<RunStep> steps;
  void onStep(const RunStep& step) override { steps.push_back(step); }
};

/// The executor on the test lot with the ego just inserted: its world is
/// what stands there (the parked cars as static), its goal the path's end.
struct ExecutorBench {
  test::LotScenario sc = test::makeLotScenario(
      "", "<vehicle id='ego' type='car' depart='6' departPos='150' departSpeed='1'><route edges='ab'/></vehicle>\n");
  SumoBridge sumo{sc.sumoArgs()};
  RunStop stop;
  RunStepper stepper{sumo, stop};
  ScenarioSpec spec;
  TakenOverEgo ego;
  RunWorld world;
  StepRecorder observer;
  RunOutcome outcome;

  ExecutorBench() {
    for (int i = 0; i < 100 && !sumo.hasVehicle("ego"); ++i) sumo.step();
    spec.ego = "ego";
    ego.start_sumo = sumo.pose("ego");
    ego.start = rearAxleFromSumo(ego.start_sumo, ego.car);
    ego.speed_mps = sumo.speed("ego");
    ego.route = sumo.route("ego");
    WorldExtractionOptions o;
    o.ego_id = "ego";
    world.planned = extractWorld(sumo, o);
    for (const Obstacle& ob : world.planned.obstacles)
      if (ob.kind == ObstacleKind::Car) world.static_ids.insert(ob.id);
    world.checker = std::make_unique<CollisionWorld>(world.planned, ego.car, CollisionConfig{.margin_m = 0.001});
    outcome.take_over_s = sumo.time_s();
  }

  ManeuverExecutor executor() {
    return ManeuverExecutor(stepper, spec, ego, world, observer, outcome, [](const Pose2&) { return std::nullopt; });
  }
};

// The ego drives off its lane, forward with a left arc, stops, and backs up:
// every pose SUMO reports after a step is the one hypark commanded, and the
// ego ends where the path does.
TEST(ManeuverExecutor, SumoReportsTheCommandedPosesExactly) {
  ExecutorBench b;
  ASSERT_TRUE(b.sumo.hasVehicle("ego"));
  Path path;
  path.append(Segment{.start = b.ego.start, .length_m = 5.0, .curvature = 0.2, .gear = Gear::Forward});
  path.append(Segment{.start = path.end(), .length_m = 3.0, .curvature = 0.0, .gear = Gear::Reverse});
  const Trajectory tr = timeParameterize(path, {}, b.sumo.stepLength_s(), b.ego.speed_mps);
  b.ego.goal.rear_axle = path.end();
  b.ego.goal.front = sumoFromRearAxle(path.end(), b.ego.car);
  ManeuverExecutor executor = b.executor();
  const RunEnd end = executor.run({path, tr});
  EXPECT_EQ(end.status, RunStatus::Parked) << end.reason;
  EXPECT_EQ(b.outcome.yield_s, 0.0);
  const std::size_t driven = tr.points.size() - 1;
  ASSERT_GE(b.observer.steps.size(), driven);
  int reverse_steps = 0;
  for (std::size_t i = 0; i < b.observer.steps.size(); ++i) {
    const RunStep& s = b.observer.steps[i];
    EXPECT_NEAR(s.reported_sumo.x, s.commanded_sumo.x, 1e-6) << "t = " << s.t_s;
    EXPECT_NEAR(s.reported_sumo.y, s.commanded_sumo.y, 1e-6) << "t = " << s.t_s;
    EXPECT_NEAR(std::remainder(s.reported_sumo.angle_deg - s.commanded_sumo.angle_deg, 360.0), 0.0, 1e-6)
        << "t = " << s.t_s;
    if (i < driven) {
      // The maneuver's steps are the trajectory's points, one per step.
      EXPECT_NEAR(s.commanded.x, tr.points[i + 1].pose.x, 1e-12);
      EXPECT_NEAR(s.commanded.y, tr.points[i + 1].pose.y, 1e-12);
      reverse_steps += s.gear == Gear::Reverse ? 1 : 0;
    }
  }
  EXPECT_GT(reverse_steps, 10);
  EXPECT_NEAR(b.outcome.maneuver_s, static_cast<double>(driven) * b.sumo.stepLength_s(), 1e-9);
  // The end of the path, where SUMO says the ego is.
  const Pose2 at_end = rearAxleFromSumo(b.observer.steps[driven - 1].reported_sumo, b.ego.car);
  EXPECT_NEAR(at_end.x, path.end().x, 1e-6);
  EXPECT_NEAR(at_end.y, path.end().y, 1e-6);
  EXPECT_NEAR(b.outcome.final_pos_err_m, 0.0, 1e-6);
  EXPECT_NEAR(b.outcome.length_m, path.length(), 1e-2);
  EXPECT_EQ(b.outcome.cusps, 1);
  EXPECT_EQ(b.outcome.collisions_sumo, 0);
}

TEST(ManeuverExecutor, AStepLengthMismatchIsRefused) {
  ExecutorBench b;
  Path path;
  path.append(Segment{.start = {150, -1.6, 0}, .length_m = 3.0, .curvature = 0.0, .gear = Gear::Forward});
  const Trajectory tr = timeParameterize(path, {}, 0.25);
  ManeuverExecutor executor = b.executor();
  EXPECT_THROW(executor.run({path, tr}), SumoError);
}

}  // namespace
}  // namespace hypark
