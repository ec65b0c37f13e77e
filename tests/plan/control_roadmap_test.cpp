// C-PRM's control roadmap: free positions of the reduced body (a disc)
// joined by straight free edges, the same for the same seed. Judged with the
// brute-force distance of support/world_distance, not the distance field the
// roadmap is built with.
#include "plan/control_roadmap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "support/world_distance.h"

namespace hypark {
namespace {

using test::distanceToWorld;

/// A 40 m × 30 m lot with two parked cars and an island between them.
WorldSpec lot() {
  WorldSpec w;
  w.bounds = {-20, -15, 20, 15};
  auto box = [](const char* id, double x0, double y0, double x1, double y1) {
    return Obstacle{.kind = ObstacleKind::Car, .id = id, .points = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
  };
  w.obstacles = {box("car_a", -8, -2, -6, 3),
                 box("car_b", 6, -2, 8, 3),
                 {.kind = ObstacleKind::Polygon, .id = "island", .points = {{-2, -6}, {3, -6}, {0, 4}}}};
  return w;
}

/// The disc radius the roadmap keeps free (see ControlRoadmap::build).
double discRadius(const CollisionWorld& world) {
  return std::max(0.1, 0.5 * world.car().width_m - world.reducedBodySlack_m());
}

ControlRoadmap buildWithSeed(const CollisionWorld& world, std::uint64_t seed) {
  CprmConfig config;
  config.seed = seed;
  Rng rng(seed);
  return ControlRoadmap::build(world, config, rng);
}

TEST(ControlRoadmap, EveryNodeIsInsideTheBoundsAndFreeAtTheDiscRadius) {
  const WorldSpec spec = lot();
  const CollisionWorld world(spec, CarModel{});
  const ControlRoadmap rm = buildWithSeed(world, 1);
  const double r = discRadius(world);
  // 50 samples per 100 m² of 1200 m², less those on or near the obstacles.
  EXPECT_GT(rm.nodes().size(), 300u);
  EXPECT_LE(rm.nodes().size(), 600u);
  for (const Point2& p : rm.nodes()) {
    ASSERT_TRUE(spec.bounds.contains(p)) << p.x << ", " << p.y;
    ASSERT_GE(distanceToWorld(p, spec), r - 1e-9) << p.x << ", " << p.y;
  }
}

TEST(ControlRoadmap, EveryEdgeIsAStraightFreeSegmentNoLongerThanTheConnectRadius) {
  const WorldSpec spec = lot();
  const CollisionWorld world(spec, CarModel{});
  const ControlRoadmap rm = buildWithSeed(world, 2);
  const double r = discRadius(world);
  const CprmConfig config;
  ASSERT_GT(rm.edges().size(), rm.nodes().size());
  std::set<std::pair<int, int>> seen;
  for (const ControlRoadmap::Edge& e : rm.edges()) {
    ASSERT_LT(e.u, e.v);
    ASSERT_GE(e.u, 0);
    ASSERT_LT(e.v, static_cast<int>(rm.nodes().size()));
    EXPECT_TRUE(seen.insert({e.u, e.v}).second) << "edge " << e.u << "–" << e.v << " twice";
    const Point2 a = rm.nodes()[static_cast<std::size_t>(e.u)], b = rm.nodes()[static_cast<std::size_t>(e.v)];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    EXPECT_LE(length, config.connect_radius_m + 1e-12);
    // The disc swept along the straight line stays off everything.
    const int n = static_cast<int>(std::ceil(length / 0.02));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      ASSERT_GE(distanceToWorld({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}, spec), r - 1e-9)
          << "edge " << e.u << "–" << e.v << " at " << t;
    }
  }
}

TEST(ControlRoadmap, IncidenceListsNameEachEdgeAtBothEnds) {
  const CollisionWorld world(lot(), CarModel{});
  const ControlRoadmap rm = buildWithSeed(world, 3);
  std::size_t listed = 0;
  for (int n = 0; n < static_cast<int>(rm.nodes().size()); ++n)
    for (const int e : rm.incident(n)) {
      const ControlRoadmap::Edge& edge = rm.edges()[static_cast<std::size_t>(e)];
      EXPECT_TRUE(edge.u == n || edge.v == n) << "node " << n << " lists edge " << e;
      ++listed;
    }
  EXPECT_EQ(listed, 2 * rm.edges().size());
}

TEST(ControlRoadmap, TheSameSeedGivesTheSameRoadmapAnotherSeedAnother) {
  const CollisionWorld world(lot(), CarModel{});
  const ControlRoadmap a = buildWithSeed(world, 5), b = buildWithSeed(world, 5), c = buildWithSeed(world, 6);
  ASSERT_EQ(a.nodes().size(), b.nodes().size());
  for (std::size_t i = 0; i < a.nodes().size(); ++i) {
    EXPECT_EQ(a.nodes()[i].x, b.nodes()[i].x);
    EXPECT_EQ(a.nodes()[i].y, b.nodes()[i].y);
  }
  ASSERT_EQ(a.edges().size(), b.edges().size());
  for (std::size_t i = 0; i < a.edges().size(); ++i) {
    EXPECT_EQ(a.edges()[i].u, b.edges()[i].u);
    EXPECT_EQ(a.edges()[i].v, b.edges()[i].v);
  }
  ASSERT_FALSE(c.nodes().empty());
  EXPECT_NE(a.nodes().front().x, c.nodes().front().x);
}

}  // namespace
}  // namespace hypark
