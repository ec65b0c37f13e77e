// The planner keeps out of a lane that traffic uses: on a roadside slot
// between two parked cars (the street_parallel layout: the ego stopped in its
// lane, the oncoming lane beside it), the maneuver planned with the
// live-lane term reaches less far into the oncoming lane than the one
// planned without it, and both pass the independent checker.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "collision/lane_strip.h"
#include "plan/maneuver_planner.h"
#include "support/path_checker.h"
#include "support/planner_runs.h"

namespace hypark {
namespace {

Obstacle parkedCar(const std::string& id, double front_x, double length_m, double width_m) {
  const double y = -4.4, hw = 0.5 * width_m;
  return Obstacle{
      .kind = ObstacleKind::Car,
      .id = id,
      .points = {{front_x - length_m, y - hw}, {front_x, y - hw}, {front_x, y + hw}, {front_x - length_m, y + hw}}};
}

// street_parallel as the planner gets it: the eastbound lane y = -3.2..0
// (the ego's), the westbound lane y = 0..3.2 (live), a 2.4 m parking strip
// with cars in lots 0 and 2 and the kerb at y = -5.67.
PlanProblem roadsideSlot() {
  PlanProblem p;
  p.name = "roadside slot";
  const double front_to_axle = p.car.wheelbase_m + p.car.front_overhang_m;
  p.start = {34.0 - front_to_axle, -1.6, 0.0};
  p.goal = {54.0 - front_to_axle, -4.4, 0.0};
  p.world.bounds = {25.0, -7.5, 75.0, 4.0};
  p.world.obstacles = {
      parkedCar("parked_0", 47.0, 4.5, 1.8), parkedCar("parked_2", 61.0, 4.8, 1.9),
      Obstacle{.kind = ObstacleKind::Wall, .id = "kerb", .points = {{20.0, -5.67}, {80.0, -5.67}}, .width_m = 0.15}};
  p.live_lanes = {LaneStrip{"westbound_0", {{100.0, 1.6}, {0.0, 1.6}}, 1.6}};
  return p;
}

// Six seeds of plain C-PRM (the plans differ most there: the roadmap offers
// few ways in) and one hybrid plan: with the term the maneuvers keep out of
// the oncoming lane far better (today about half as deep in all).
TEST(LiveLanePlan, TheTermKeepsTheManeuverOutOfTheOncomingLane) {
  const PlanProblem p = roadsideSlot();
  double with_sum = 0.0, without_sum = 0.0, with_max = 0.0, without_max = 0.0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const HybridConfig with = test::cprmOnly(seed);
    HybridConfig without = with;
    without.cprm.weights.live_lane_per_m = 0.0;
    const PlanResult a = planManeuver(p, with), b = planManeuver(p, without);
    const std::string label = "seed " + std::to_string(seed);
    test::expectValid(p, a, label + " with the term");
    test::expectValid(p, b, label + " without it");
    const double da = deepestIntrusionAlong_m(p.live_lanes, p.car, a.path);
    const double db = deepestIntrusionAlong_m(p.live_lanes, p.car, b.path);
    // The planner reports what the path does (in its own frame, the same sampling).
    EXPECT_NEAR(a.metrics.live_lane_intrusion_m, da, 1e-9) << label;
    EXPECT_NEAR(b.metrics.live_lane_intrusion_m, db, 1e-9) << label;
    with_sum += da;
    without_sum += db;
    with_max = std::max(with_max, da);
    without_max = std::max(without_max, db);
  }
  EXPECT_GT(without_sum, 3.0);  // without the term the maneuvers swing into the lane
  EXPECT_LT(with_sum, 0.6 * without_sum);
  EXPECT_LT(with_max, without_max - 0.5);
}

TEST(LiveLanePlan, TheHybridKeepsOutToo) {
  const PlanProblem p = roadsideSlot();
  const HybridConfig with = test::hybridRuns(6, 6);
  HybridConfig without = with;
  without.cprm.weights.live_lane_per_m = 0.0;
  const PlanResult a = planManeuver(p, with), b = planManeuver(p, without);
  test::expectValid(p, a, "with the term");
  test::expectValid(p, b, "without it");
  EXPECT_LT(a.metrics.live_lane_intrusion_m, b.metrics.live_lane_intrusion_m - 0.3);
  EXPECT_EQ(a.metrics.cusps, b.metrics.cusps);  // not bought with more reversing
}

TEST(LiveLanePlan, WithoutLiveLanesTheTermChangesNothing) {
  PlanProblem p = roadsideSlot();
  p.live_lanes.clear();
  HybridConfig off = test::cprmOnly(2);
  off.cprm.weights.live_lane_per_m = 0.0;
  const PlanResult a = planManeuver(p, test::cprmOnly(2)), b = planManeuver(p, off);
  ASSERT_TRUE(a.solved());
  EXPECT_EQ(a.path.segments(), b.path.segments());
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.metrics.live_lane_intrusion_m, 0.0);
}

TEST(LiveLanePlan, ABrokenLaneIsRefusedNamingIt) {
  PlanProblem p = roadsideSlot();
  p.live_lanes.push_back(LaneStrip{"stub", {{40.0, 2.0}}, 1.6});
  try {
    planManeuver(p, test::cprmOnly(1));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "lane \"stub\": the centreline needs at least 2 distinct points, got 1");
  }
}

}  // namespace
}  // namespace hypark
