#include "sumo/trajectory_executor.h"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>

#include "support/lot_scenario.h"

namespace hypark {
namespace {

// The ego drives off its lane, forward with a left arc, stops, and backs up:
// every pose SUMO reports after a step is the one hypark commanded.
TEST(TrajectoryExecutor, SumoReportsTheCommandedPosesExactly) {
  const test::LotScenario sc = test::makeLotScenario(
      "", "<vehicle id='ego' type='car' depart='6' departPos='150' departSpeed='1'><route edges='ab'/></vehicle>\n");
  SumoSession sumo(sc.sumoArgs());
  for (int i = 0; i < 100; ++i) {
    sumo.step();
    const auto ids = libsumo::Vehicle::getIDList();
    if (std::find(ids.begin(), ids.end(), "ego") != ids.end()) break;
  }
  const CarModel car;
  const auto front = libsumo::Vehicle::getPosition("ego");
  const Pose2 start = rearAxleFromSumo({front.x, front.y, libsumo::Vehicle::getAngle("ego")}, car);
  Path path;
  path.append(Segment{.start = start, .length_m = 5.0, .curvature = 0.2, .gear = Gear::Forward});
  path.append(Segment{.start = path.end(), .length_m = 3.0, .curvature = 0.0, .gear = Gear::Reverse});
  const Trajectory tr = timeParameterize(path, {}, sumo.stepLength_s(), libsumo::Vehicle::getSpeed("ego"));
  const std::vector<ExecutedStep> steps = driveTrajectory(sumo, "ego", tr, car);
  ASSERT_EQ(steps.size(), tr.points.size() - 1);
  int reverse_steps = 0;
  for (const ExecutedStep& s : steps) {
    EXPECT_NEAR(s.reported.x, s.commanded.x, 1e-6) << "t = " << s.t_s;
    EXPECT_NEAR(s.reported.y, s.commanded.y, 1e-6) << "t = " << s.t_s;
    EXPECT_NEAR(std::remainder(s.reported.angle_deg - s.commanded.angle_deg, 360.0), 0.0, 1e-6) << "t = " << s.t_s;
    reverse_steps += s.gear == Gear::Reverse ? 1 : 0;
  }
  EXPECT_GT(reverse_steps, 10);
  // The end of the path, where SUMO says the ego is.
  const Pose2 end = rearAxleFromSumo(steps.back().reported, car);
  EXPECT_NEAR(end.x, path.end().x, 1e-6);
  EXPECT_NEAR(end.y, path.end().y, 1e-6);
}

TEST(TrajectoryExecutor, AStepLengthMismatchIsRefused) {
  const test::LotScenario sc = test::makeLotScenario(
      "", "<vehicle id='ego' type='car' depart='6' departPos='150'><route edges='ab'/></vehicle>\n");
  SumoSession sumo(sc.sumoArgs());
  sumo.step();
  Path path;
  path.append(Segment{.start = {150, -1.6, 0}, .length_m = 3.0, .curvature = 0.0, .gear = Gear::Forward});
  const Trajectory tr = timeParameterize(path, {}, 0.25);
  EXPECT_THROW(driveTrajectory(sumo, "ego", tr, CarModel{}), SumoError);
}

}  // namespace
}  // namespace hypark
