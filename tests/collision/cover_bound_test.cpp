// The distance field settles most collision and clearance queries without
// FCL (three discs covering the footprint). Those shortcuts must never change
// an answer: checked against FCL piece by piece (blockerOf) and against the
// exact clearance, on poses in a cluttered lot, most of them near something.
#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "collision/collision_world.h"
#include "plan/random.h"

namespace hypark {
namespace {

WorldSpec clutteredLot(std::uint64_t seed) {
  WorldSpec w{.obstacles = {}, .bounds = {-30, -20, 30, 20}};
  Rng rng(seed);
  for (int i = 0; i < 40; ++i) {
    const double x = rng.uniform(-28, 26), y = rng.uniform(-18, 16);
    const double dx = rng.uniform(0.3, 5.0), dy = rng.uniform(0.3, 3.0);
    w.obstacles.push_back(Obstacle{.kind = ObstacleKind::Polygon,
                                   .id = "box" + std::to_string(i),
                                   .points = {{x, y}, {x + dx, y}, {x + dx, y + dy}, {x, y + dy}}});
  }
  return w;
}

TEST(CoverBound, CollisionAnswersAreFclsPieceByPiece) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const CollisionWorld world(clutteredLot(seed), CarModel{});
    Rng rng(100 + seed);
    int colliding = 0, free = 0;
    for (int i = 0; i < 3000; ++i) {
      const Pose2 p{rng.uniform(-31, 31), rng.uniform(-21, 21), rng.uniform(-std::numbers::pi, std::numbers::pi)};
      const bool blocked = !world.blockerOf(p, true).empty();
      ASSERT_EQ(world.collides(p), blocked)
          << "seed " << seed << " at (" << p.x << ", " << p.y << ", " << p.theta << ")";
      (blocked ? colliding : free)++;
    }
    // Both answers occur often enough to mean something.
    EXPECT_GT(colliding, 300) << seed;
    EXPECT_GT(free, 300) << seed;
  }
}

TEST(CoverBound, ClearanceBelowACapIsExactBelowItAndABoundAbove) {
  const CollisionWorld world(clutteredLot(4), CarModel{});
  Rng rng(9);
  int settled_by_the_field = 0, exact = 0;
  for (const double cap : {0.05, 0.3, 1.0}) {
    for (int i = 0; i < 2000; ++i) {
      const Pose2 p{rng.uniform(-30, 30), rng.uniform(-20, 20), rng.uniform(-std::numbers::pi, std::numbers::pi)};
      const double truth = world.clearance(p);
      const double below = world.clearanceBelow(p, cap);
      if (truth < cap) {
        ASSERT_EQ(below, truth) << "cap " << cap;
        ++exact;
      } else {
        ASSERT_GE(below, cap) << "cap " << cap;
        ASSERT_LE(below, truth + 1e-12) << "cap " << cap;
        if (below != truth) ++settled_by_the_field;
      }
    }
  }
  EXPECT_GT(exact, 100);
  EXPECT_GT(settled_by_the_field, 100);  // the shortcut is taken, not only correct
}

}  // namespace
}  // namespace hypark
