// The distance field behind C-PRM's reduced-body queries, judged against the
// brute-force distance (support/world_distance) on a few polygons and a wall.
#include "collision/clearance_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "support/world_distance.h"

namespace hypark {
namespace {

using test::distanceToWorld;

constexpr double kCell_m = 0.1;

/// A triangle, a concave L, a square turned by 30° and a wall 0.3 m wide.
WorldSpec somePolygons() {
  WorldSpec w;
  w.bounds = {-10, -8, 12, 9};
  w.obstacles.push_back({.kind = ObstacleKind::Polygon, .id = "triangle", .points = {{-6, -5}, {-2, -5}, {-4, 1}}});
  w.obstacles.push_back(
      {.kind = ObstacleKind::Polygon, .id = "L", .points = {{2, 2}, {7, 2}, {7, 3.5}, {3.5, 3.5}, {3.5, 7}, {2, 7}}});
  std::vector<Point2> square;
  for (int i = 0; i < 4; ++i) {
    const double a = std::numbers::pi / 6 + i * std::numbers::pi / 2;
    square.push_back({6 + 1.5 * std::cos(a), -4 + 1.5 * std::sin(a)});
  }
  w.obstacles.push_back({.kind = ObstacleKind::Polygon, .id = "square", .points = square});
  w.obstacles.push_back({.kind = ObstacleKind::Wall, .id = "wall", .points = {{-8, 5}, {-1, 5}}, .width_m = 0.3});
  return w;
}

TEST(ClearanceGrid, TheLowerBoundIsBelowTheTrueDistanceAndWithinTwoDiagonalsOfIt) {
  const WorldSpec world = somePolygons();
  const ClearanceGrid grid(world, kCell_m);
  EXPECT_NEAR(grid.slack_m(), std::sqrt(2.0) * kCell_m, 1e-12);
  // Points off the cell lattice (steps of 0.137 m), over the whole bounds.
  int points = 0, far_points = 0;
  for (double x = world.bounds.min_x + 0.01; x < world.bounds.max_x; x += 0.137)
    for (double y = world.bounds.min_y + 0.01; y < world.bounds.max_y; y += 0.137) {
      const Point2 p{x, y};
      const double exact = distanceToWorld(p, world);
      const double bound = grid.lowerBoundDistance(p);
      ASSERT_LE(bound, exact + 1e-9) << "(" << x << ", " << y << ")";
      // The field is off by at most a diagonal each way, plus float storage.
      ASSERT_GE(bound, exact - 2.0 * grid.slack_m() - 1e-4) << "(" << x << ", " << y << ")";
      ++points;
      far_points += exact > 1.0 ? 1 : 0;
    }
  EXPECT_GT(points, 15000);
  EXPECT_GT(far_points, points / 4);  // not only points near obstacles
}

TEST(ClearanceGrid, InsideAnObstacleOrOutsideTheBoundsADiscCollides) {
  const WorldSpec world = somePolygons();
  const ClearanceGrid grid(world, kCell_m);
  for (const Point2& p : {Point2{-4, -3}, Point2{2.7, 5}, Point2{6, -4}, Point2{-5, 5}}) {
    EXPECT_LE(grid.lowerBoundDistance(p), 0.0) << p.x << ", " << p.y;
    EXPECT_TRUE(grid.discCollides(p, 0.05)) << p.x << ", " << p.y;
  }
  for (const Point2& p : {Point2{-10.5, 0}, Point2{0, 9.5}, Point2{40, 40}}) {
    EXPECT_LE(grid.lowerBoundDistance(p), 0.0) << p.x << ", " << p.y;
    EXPECT_TRUE(grid.discCollides(p, 0.05)) << p.x << ", " << p.y;
  }
  // 2.8 m from the L's corner (2, 2), farther from everything else.
  EXPECT_FALSE(grid.discCollides({0, 0}, 0.9));
}

TEST(ClearanceGrid, ASweepCalledFreeKeepsTheDiscOffEveryObstacle) {
  const WorldSpec world = somePolygons();
  const ClearanceGrid grid(world, kCell_m);
  const double r = 0.9;
  int free = 0, colliding = 0;
  // Segments between the points of a coarse lattice: some free, many not.
  std::vector<Point2> ends;
  for (double x = -9; x <= 11; x += 2.5)
    for (double y = -7; y <= 8; y += 2.5) ends.push_back({x, y});
  for (std::size_t i = 0; i < ends.size(); ++i)
    for (std::size_t j = i + 1; j < ends.size(); j += 3) {
      const Point2 a = ends[i], b = ends[j];
      double closest = 1e9;
      const int n = static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / 0.01));
      for (int k = 0; k <= n; ++k) {
        const double t = static_cast<double>(k) / n;
        closest = std::min(closest, distanceToWorld({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}, world));
      }
      if (grid.discSweepCollides(a, b, r)) {
        ++colliding;
      } else {
        ++free;
        EXPECT_GE(closest, r - 1e-9) << "(" << a.x << ", " << a.y << ") → (" << b.x << ", " << b.y << ")";
      }
    }
  EXPECT_GT(free, 20);
  EXPECT_GT(colliding, 20);
}

TEST(ClearanceGrid, ADiscMayTravelThroughAGapButNotThroughAWall) {
  WorldSpec world;
  world.bounds = {-10, -10, 10, 10};
  // A wall across the whole box at x = 0.
  world.obstacles.push_back(
      {.kind = ObstacleKind::Wall, .id = "across", .points = {{0, -11}, {0, 11}}, .width_m = 0.2});
  const ClearanceGrid closed(world, kCell_m);
  EXPECT_FALSE(closed.discMayTravel({-5, 0}, {5, 0}, 0.5));
  EXPECT_TRUE(closed.discMayTravel({-5, 0}, {-5, 8}, 0.5));  // same side
  // Open it 2 m wide in the middle: a disc of radius 0.5 fits.
  world.obstacles = {{.kind = ObstacleKind::Wall, .id = "low", .points = {{0, -11}, {0, -1}}, .width_m = 0.2},
                     {.kind = ObstacleKind::Wall, .id = "high", .points = {{0, 1}, {0, 11}}, .width_m = 0.2}};
  const ClearanceGrid open(world, kCell_m);
  EXPECT_TRUE(open.discMayTravel({-5, 0}, {5, 0}, 0.5));
  EXPECT_FALSE(open.discMayTravel({-5, 0}, {5, 0}, 1.5));  // a 3 m disc does not fit a 2 m gap
}

}  // namespace
}  // namespace hypark
