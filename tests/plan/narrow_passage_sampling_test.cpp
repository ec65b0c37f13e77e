#include <gtest/gtest.h>

#include <cmath>

#include "collision/collision_world.h"
#include "plan/control_roadmap.h"
#include "plan/maneuver_planner.h"
#include "plan/random.h"
#include "support/path_checker.h"

namespace hypark {
namespace {

// A 0.3 m wall across a 40 × 40 m area with one gap `gap_m` wide at y = 0.
WorldSpec wallWithGap(double gap_m) {
  WorldSpec w;
  w.bounds = {-20, -20, 20, 20};
  const double h = 0.5 * gap_m;
  w.obstacles.push_back(
      Obstacle{.kind = ObstacleKind::Wall, .id = "low", .points = {{0, -20}, {0, -h}}, .width_m = 0.3});
  w.obstacles.push_back(
      Obstacle{.kind = ObstacleKind::Wall, .id = "high", .points = {{0, h}, {0, 20}}, .width_m = 0.3});
  return w;
}

struct Counts {
  int nodes{0};
  int in_gap{0};
};

Counts sampleCounts(const CollisionWorld& world, double share, std::uint64_t seed, double gap_m) {
  CprmConfig cfg;
  cfg.narrow_passage_share = share;
  Rng rng(seed);
  const ControlRoadmap rm = ControlRoadmap::build(world, cfg, rng);
  Counts c;
  c.nodes = static_cast<int>(rm.nodes().size());
  for (const Point2& p : rm.nodes()) {
    EXPECT_FALSE(world.discCollides(p, 0.5 * world.car().width_m - world.reducedBodySlack_m()))
        << "(" << p.x << ", " << p.y << ")";
    if (std::abs(p.x) < 1.5 && std::abs(p.y) < 0.5 * gap_m) ++c.in_gap;
  }
  return c;
}

TEST(NarrowPassageSampling, SamplesAimedAtNarrowPassagesFillAGapUniformSamplesMiss) {
  const double gap = 2.1;  // the car is 1.94 m wide
  const CollisionWorld world(wallWithGap(gap), CarModel{});
  Counts uniform, bridge;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Counts u = sampleCounts(world, 0.0, seed, gap), b = sampleCounts(world, 1.0, seed, gap);
    uniform.nodes += u.nodes, uniform.in_gap += u.in_gap;
    bridge.nodes += b.nodes, bridge.in_gap += b.in_gap;
  }
  // Uniform sampling puts a share of its nodes in the gap about the gap's
  // share of the free area; samples aimed at narrow passages cluster there.
  const double uniform_share = static_cast<double>(uniform.in_gap) / uniform.nodes;
  const double bridge_share = static_cast<double>(bridge.in_gap) / std::max(1, bridge.nodes);
  EXPECT_GT(bridge.in_gap, 0);
  EXPECT_GT(bridge_share, 4.0 * uniform_share)
      << bridge.in_gap << "/" << bridge.nodes << " against " << uniform.in_gap << "/" << uniform.nodes;
}

TEST(NarrowPassageSampling, TheSameSeedGivesTheSameRoadmap) {
  const CollisionWorld world(wallWithGap(2.3), CarModel{});
  CprmConfig cfg;
  cfg.narrow_passage_share = 0.5;
  Rng a(7), b(7);
  const ControlRoadmap ra = ControlRoadmap::build(world, cfg, a), rb = ControlRoadmap::build(world, cfg, b);
  ASSERT_EQ(ra.nodes().size(), rb.nodes().size());
  for (std::size_t i = 0; i < ra.nodes().size(); ++i) {
    EXPECT_EQ(ra.nodes()[i].x, rb.nodes()[i].x);
    EXPECT_EQ(ra.nodes()[i].y, rb.nodes()[i].y);
  }
  EXPECT_EQ(ra.edges().size(), rb.edges().size());
}

TEST(NarrowPassageSampling, NormalDrawsHaveUnitVariance) {
  Rng rng(3);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double v = rng.normal();
    ASSERT_TRUE(std::isfinite(v));
    sum += v, sum2 += v * v;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(sum2 / n, 1.0, 0.05);
}

TEST(NarrowPassageSampling, AGrownRoadmapFindsTheGap) {
  // A first roadmap far too sparse for a 2.6 m gap (the car is 1.94 m wide)
  // between start and goal: the roadmap grows while the work budget lasts
  // until one holds the way through, instead of giving up.
  PlanProblem p;
  p.name = "gap";
  p.world = wallWithGap(2.6);
  p.start = {-15, 12, 0};
  p.goal = {15, -12, 0};
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    HybridConfig cfg;
    cfg.k = 1;
    cfg.cprm.seed = seed;
    cfg.cprm.time_budget_ms = 60000.0;  // work budgets decide; this is only the safety stop
    cfg.cprm.max_control_nodes = 25;
    cfg.cprm.roadmap_rounds = 8;
    const PlanResult r = planManeuver(p, cfg);
    ASSERT_TRUE(r.solved()) << "seed " << seed << ": " << r.reason;
    EXPECT_GT(r.roadmap.roadmaps, 1) << "seed " << seed << ": the first roadmap was meant to be too sparse";
    const test::PathCheck check = test::checkPath(r.path, p);
    EXPECT_TRUE(check.ok) << "seed " << seed << ": " << check.failure;
  }
}

}  // namespace
}  // namespace hypark
