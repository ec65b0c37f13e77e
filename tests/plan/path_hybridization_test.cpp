#include "plan/path_hybridization.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "plan/maneuver_planner.h"
#include "support/path_checker.h"

namespace hypark {
namespace {

// Two inputs with one good half each: A drives straight for its first half
// and then detours, B detours first and then drives straight. The hybrid
// takes A's first half and B's second: the straight line, better than both.
TEST(PathHybridization, TakesTheGoodHalfOfEachInput) {
  const CarModel car;
  const WorldSpec world{.obstacles = {}, .bounds = {-10, -10, 40, 10}};
  const CollisionWorld cw(world, car);
  auto detour = [&](const Pose2& from) {
    Path d;
    d.append(Segment{.start = from, .length_m = 2.5, .curvature = 0.33, .gear = Gear::Forward});
    d.append(Segment{.start = d.end(), .length_m = 5.0, .curvature = -0.33, .gear = Gear::Forward});
    d.append(Segment{.start = d.end(), .length_m = 2.5, .curvature = 0.33, .gear = Gear::Forward});
    return d;
  };
  const Pose2 start{0, 0, 0};
  const double goal_x = 25.0;
  Path a;
  a.append(Segment{.start = start, .length_m = 10.0, .curvature = 0.0, .gear = Gear::Forward});
  a.append(detour(a.end()));
  ASSERT_NEAR(a.end().y, 0.0, 1e-9);
  ASSERT_NEAR(a.end().theta, 0.0, 1e-9);
  a.append(Segment{.start = a.end(), .length_m = goal_x - a.end().x, .curvature = 0.0, .gear = Gear::Forward});
  Path b = detour(start);
  const double detour_x = b.end().x;
  ASSERT_LT(detour_x, 10.0);
  b.append(Segment{.start = b.end(), .length_m = goal_x - detour_x, .curvature = 0.0, .gear = Gear::Forward});
  // Exactly the same goal pose for both inputs.
  ASSERT_NEAR(a.end().x, b.end().x, 1e-9);

  CostWeights w;
  const HybridizationOutcome h =
      hybridize({a, b}, cw, w, costWorld(cw, w), HybridConfig{}, Clock::now() + std::chrono::seconds(10));
  const double cost_a = pathCost(a, w, costWorld(cw, w));
  const double cost_b = pathCost(b, w, costWorld(cw, w));
  EXPECT_LT(h.cost, std::min(cost_a, cost_b) - 1.0);  // each detour costs 1.1 m and its curvature jumps
  EXPECT_NEAR(h.path.length(), goal_x, 1e-6);         // the straight line
  EXPECT_LT(h.path.length(), std::min(a.length(), b.length()) - 0.5);
  EXPECT_EQ(countCusps(h.path), 0);
  EXPECT_EQ(curvatureJumps(h.path), 0.0);
  PlanProblem problem{.name = "halves", .car = car, .start = start, .goal = a.end(), .world = world};
  const test::PathCheck check = test::checkPath(h.path, problem);
  EXPECT_TRUE(check.ok) << check.failure;
}

// Directedness: B's piece, driven backwards in its own (reverse) gear, would
// join A's states to the goal with no cusp; a car cannot do that, so the
// hybrid must pay for the gear change or drive around.
TEST(PathHybridization, NeverDrivesAnInputPieceBackwardsInItsGear) {
  const CarModel car;
  // A corridor only a little wider than the car: crossovers must be straight.
  const WorldSpec world{.obstacles = {}, .bounds = {-30, -1.1, 30, 1.1}};
  const CollisionWorld cw(world, car);
  const Pose2 start{0, 0, 0}, goal{10, 0, 0};
  // A: forward 20 m past the goal, then back 10 m in reverse into it.
  Path a;
  a.append(Segment{.start = start, .length_m = 20.0, .curvature = 0, .gear = Gear::Forward});
  a.append(Segment{.start = a.end(), .length_m = 10.0, .curvature = 0, .gear = Gear::Reverse});
  // B: reverse 5 m, then forward 15 m into the goal.
  Path b;
  b.append(Segment{.start = start, .length_m = 5.0, .curvature = 0, .gear = Gear::Reverse});
  b.append(Segment{.start = b.end(), .length_m = 15.0, .curvature = 0, .gear = Gear::Forward});
  CostWeights w{
      .length_per_m = 1.0, .cusp = 25.0, .reverse_per_m = 0.0, .smooth_per_inv_m = 0.0, .clearance_per_m = 0.0};
  const HybridizationOutcome h =
      hybridize({a, b}, cw, w, costWorld(cw, w), HybridConfig{}, Clock::now() + std::chrono::seconds(10));
  // The valid optimum is straight ahead, 10 m forward.
  EXPECT_NEAR(h.path.length(), 10.0, 1e-6);
  EXPECT_NEAR(h.path.end().x, goal.x, 1e-9);
  EXPECT_EQ(countCusps(h.path), 0);
  for (const Segment& s : h.path.segments()) {
    // Every piece moves the way its gear says: along +x when forward.
    const Pose2 e = s.end();
    EXPECT_EQ(s.gear, Gear::Forward);
    EXPECT_GT(e.x, s.start.x);
    // No input piece appears reversed in time with its own gear.
    for (const Path* in : {&a, &b})
      for (const Segment& t : in->segments())
        EXPECT_FALSE(t.gear == s.gear && std::abs(s.start.x - t.end().x) < 1e-9 && std::abs(e.x - t.start.x) < 1e-9);
  }
}

}  // namespace
}  // namespace hypark
