// Bridge poses between the part of a roadmap the start reaches and the part
// that reaches the goal, and the planner driving through the passage they
// find: a gap in a wall barely wider than the car, which the roadmap's own
// curves between states do not pass.
#include "plan/component_bridges.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/planner_runs.h"

namespace hypark {
namespace {

using test::cprmOnly;
using test::expectValid;

// A 0.3 m wall across a 40 × 40 m area at x = 0, open by `gap_m` at y = 0
// (0: closed).
WorldSpec wallWithGap(double gap_m) {
  WorldSpec w;
  w.bounds = {-20, -20, 20, 20};
  const double h = 0.5 * gap_m;
  w.obstacles.push_back({.kind = ObstacleKind::Wall, .id = "low", .points = {{0, -20}, {0, -h}}, .width_m = 0.3});
  w.obstacles.push_back({.kind = ObstacleKind::Wall, .id = "high", .points = {{0, h}, {0, 20}}, .width_m = 0.3});
  return w;
}

// Free poses on a lattice over one side of the wall, every fourth heading.
std::vector<Pose2> side(const CollisionWorld& world, double sign) {
  std::vector<Pose2> out;
  for (double x = 3.0; x < 19.0; x += 1.5)
    for (double y = -18.0; y < 18.0; y += 1.5)
      for (int h = 0; h < 4; ++h) {
        const Pose2 p{sign * x, y, h * std::numbers::pi / 2};
        if (!world.collides(p)) out.push_back(p);
      }
  return out;
}

TEST(ComponentBridges, AGapBarelyWiderThanTheCarGetsAPoseInItAlongTheWay) {
  const CollisionWorld world(wallWithGap(2.1), CarModel{});  // the car is 1.94 m wide
  const std::vector<Pose2> left = side(world, -1.0), right = side(world, 1.0);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Rng rng(seed);
    const std::vector<Pose2> poses = componentBridgePoses(left, right, world, ComponentBridgeConfig{}, rng);
    ASSERT_FALSE(poses.empty()) << "seed " << seed;
    int in_gap = 0;
    for (const Pose2& q : poses) {
      EXPECT_FALSE(world.collides(q)) << q.x << ", " << q.y << ", " << q.theta;
      // Straddling the wall, the car can only be in the gap, lined up with it.
      if (std::abs(q.x) < 1.0) {
        ++in_gap;
        EXPECT_LT(std::abs(q.y), 0.1) << q.x << ", " << q.y;
        EXPECT_LT(std::abs(std::sin(q.theta)), 0.15) << q.theta;
      }
    }
    EXPECT_GT(in_gap, 0) << "seed " << seed;
  }
}

TEST(ComponentBridges, NoPoseWhereNothingJoinsTheSides) {
  const CollisionWorld world(wallWithGap(0.0), CarModel{});
  Rng rng(1);
  EXPECT_TRUE(componentBridgePoses(side(world, -1.0), side(world, 1.0), world, ComponentBridgeConfig{}, rng).empty());
}

TEST(ComponentBridges, TheSameRandomStateGivesTheSamePoses) {
  const CollisionWorld world(wallWithGap(2.4), CarModel{});
  const std::vector<Pose2> left = side(world, -1.0), right = side(world, 1.0);
  Rng a(9), b(9);
  const std::vector<Pose2> pa = componentBridgePoses(left, right, world, ComponentBridgeConfig{}, a);
  const std::vector<Pose2> pb = componentBridgePoses(left, right, world, ComponentBridgeConfig{}, b);
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].x, pb[i].x);
    EXPECT_EQ(pa[i].y, pb[i].y);
    EXPECT_EQ(pa[i].theta, pb[i].theta);
  }
}

PlanProblem acrossTheWall(double gap_m) {
  PlanProblem p;
  p.name = "gap";
  p.world = wallWithGap(gap_m);
  p.start = {-15, 12, 0};
  p.goal = {15, -12, 0};
  return p;
}

TEST(ComponentBridges, ThePlannerDrivesThroughGapsAFewCentimetresWiderThanTheCar) {
  // 2.05 m leaves the car (1.94 m, grown by the 2 cm collision margin on
  // each side) 3 cm on either side.
  for (const double gap : {2.05, 2.2, 2.3}) {
    const PlanProblem p = acrossTheWall(gap);
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const PlanResult r = planManeuver(p, cprmOnly(seed));
      expectValid(p, r, "gap " + std::to_string(gap) + " seed " + std::to_string(seed));
    }
  }
}

TEST(ComponentBridges, GapsOfOtherWidthsPlacesAndWallAnglesAreDrivenToo) {
  // The class, not one example: per seed a wall tilted from upright by
  // another angle, its gap elsewhere along it and of another width.
  const struct {
    double tilt_deg, gap_at_m, gap_m;
  } variants[] = {{15, 4, 2.3}, {-30, -6, 2.15}, {40, 2, 2.2}, {-10, 7, 2.1}};
  std::uint64_t seed = 0;
  for (const auto& v : variants) {
    ++seed;
    const double t = v.tilt_deg * std::numbers::pi / 180.0;
    const Point2 d{std::sin(t), std::cos(t)};  // along the wall
    const double reach = 20.0 / std::cos(t), h = 0.5 * v.gap_m;
    auto at = [&](double s) { return Point2{s * d.x, s * d.y}; };
    PlanProblem p = acrossTheWall(0.0);
    p.world.obstacles = {
        {.kind = ObstacleKind::Wall, .id = "low", .points = {at(-reach), at(v.gap_at_m - h)}, .width_m = 0.3},
        {.kind = ObstacleKind::Wall, .id = "high", .points = {at(v.gap_at_m + h), at(reach)}, .width_m = 0.3}};
    const PlanResult r = planManeuver(p, cprmOnly(seed));
    expectValid(p, r, "tilt " + std::to_string(v.tilt_deg) + ", gap " + std::to_string(v.gap_m));
  }
}

TEST(ComponentBridges, WithoutThemTheFirstRoadmapHasNoWayThrough) {
  // What the bridges add: the same roadmap without them holds no route.
  const PlanProblem p = acrossTheWall(2.2);
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    HybridConfig with = cprmOnly(seed);
    with.cprm.roadmap_rounds = 1;
    HybridConfig without = with;
    without.cprm.component_bridge_rounds = 0;
    const PlanResult r_with = planManeuver(p, with), r_without = planManeuver(p, without);
    expectValid(p, r_with, "with bridges, seed " + std::to_string(seed));
    EXPECT_FALSE(r_without.solved()) << "seed " << seed;
    EXPECT_EQ(r_without.status, PlanStatus::BudgetExhausted) << r_without.reason;
  }
}

TEST(ComponentBridges, AHybridThroughTheGapIsTheSameWithOneThreadAndTwo) {
  const PlanProblem p = acrossTheWall(2.2);
  const PlanResult one = planManeuver(p, test::hybridRuns(3, 3, 1));
  const PlanResult two = planManeuver(p, test::hybridRuns(3, 3, 2));
  expectValid(p, one, "one thread");
  test::expectSamePlanBits(one, two, "one thread against two");
}

}  // namespace
}  // namespace hypark
