#include <gtest/gtest.h>

#include <cmath>

#include "sumo/lane_frame.h"
#include "sumo/run_inputs.h"

namespace hypark {
namespace {

// Collision reports on, 0.1 s steps unless the files or the scenario say,
// the FCD output, then the scenario's own options.
TEST(RunInputs, SumoArgsTurnCollisionReportsOnAndDefaultTheStep) {
  ScenarioSpec spec;
  spec.sumocfg = "a.sumocfg";
  RunInputs in;
  EXPECT_EQ(sumoArgs(spec, in, ""),
            (std::vector<std::string>{"-c", "a.sumocfg", "--collision.action", "warn", "--collision.mingap-factor", "0",
                                      "--no-step-log", "true", "--step-length", "0.1"}));
  spec.sumo_args = {"--step-length", "0.2"};
  EXPECT_EQ(sumoArgs(spec, in, "fcd.xml"),
            (std::vector<std::string>{"-c", "a.sumocfg", "--collision.action", "warn", "--collision.mingap-factor", "0",
                                      "--no-step-log", "true", "--fcd-output", "fcd.xml", "--step-length", "0.2"}));
  spec.sumo_args.clear();
  in.files.step_length_s = 0.5;
  EXPECT_EQ(sumoArgs(spec, in, "").size(), 8u);
}

// A lane along +x, 3.2 m wide: only the part of a footprint on the strip counts.
TEST(LaneFrame, RearMostIsThePartOnTheLane) {
  const LaneFrame lane{{0.0, 0.0}, 0.0, 1.6};
  EXPECT_NEAR(lane.rearMost({{{2, -1}, {6, -1}, {6, 1}, {2, 1}}}), 2.0, 1e-12);
  // Turned across the lane's edge: its rear corner off the lane does not count.
  EXPECT_NEAR(lane.rearMost({{{2, 1}, {4, 1}, {4, 3}, {0, 3}}}), 1.4, 1e-12);
  EXPECT_TRUE(std::isinf(lane.rearMost({{{0, 2}, {4, 2}, {4, 4}, {0, 4}}})));
  EXPECT_NEAR(lane.along({3, 7}), 3.0, 1e-12);
  EXPECT_NEAR(lane.across({3, 7}), 7.0, 1e-12);
}

}  // namespace
}  // namespace hypark
