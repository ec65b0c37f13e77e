// A roadmap is a value built once and shared: by the rounds of a run, by the
// k runs of a hybrid plan (shared_roadmap), and by later queries.
#include "plan/cprm_roadmap.h"

#include <gtest/gtest.h>

#include <numbers>

#include "support/planner_runs.h"

namespace hypark {
namespace {

using test::aroundTwoBlocks;

TEST(RoadmapRounds, EachRoundIsBuiltOnceAndSharedByEveryCaller) {
  const PlanProblem p = aroundTwoBlocks();
  const CollisionWorld world(p.world, p.car);
  const CprmConfig base;
  const RoadmapRounds rounds(world, base);
  bool built = false;
  const auto first = rounds.round(0, &built);
  EXPECT_TRUE(built);
  const auto again = rounds.round(0, &built);
  EXPECT_FALSE(built);
  EXPECT_EQ(first.get(), again.get());
  // A second round is a denser roadmap of its own, from its own seed stream.
  const auto second = rounds.round(1, &built);
  EXPECT_TRUE(built);
  EXPECT_GT(second->control.nodes().size(), first->control.nodes().size());
  EXPECT_NE(roadmapRoundConfig(base, 1).seed, base.seed);
  EXPECT_DOUBLE_EQ(roadmapRoundConfig(base, 2).control_nodes_per_100m2, 4.0 * base.control_nodes_per_100m2);
  // The same settings build the same roadmap: a value, not a draw.
  const CprmRoadmap rebuilt = CprmRoadmap::build(world, base);
  ASSERT_EQ(rebuilt.approx.states().size(), first->approx.states().size());
  for (std::size_t i = 0; i < rebuilt.approx.states().size(); ++i)
    ASSERT_EQ(rebuilt.approx.states()[i], first->approx.states()[i]);
}

TEST(SharedRoadmap, TheKRunsFindDifferentCheckedPathsTheSameWithAnyThreads) {
  const PlanProblem p = aroundTwoBlocks();
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    HybridConfig one = test::hybridRuns(seed, 4, 1);
    one.shared_roadmap = true;
    HybridConfig two = one;
    two.threads = 2;
    const PlanResult a = planManeuver(p, one);
    const PlanResult b = planManeuver(p, two);
    test::expectValid(p, a, "shared roadmap, one thread");
    ASSERT_TRUE(b.solved());
    EXPECT_EQ(a.path.segments(), b.path.segments()) << seed;
    EXPECT_EQ(a.cost, b.cost) << seed;
    // The edge-cost noise makes the runs on one roadmap differ.
    ASSERT_GE(a.input_paths.size(), 2u);
    int distinct = 1;
    for (std::size_t i = 1; i < a.input_paths.size(); ++i)
      if (a.input_paths[i].segments() != a.input_paths[0].segments()) ++distinct;
    EXPECT_GE(distinct, 2) << seed;
    // Run 0 is plain C-PRM on the roadmap of its seed, shared or not.
    HybridConfig own = one;
    own.shared_roadmap = false;
    EXPECT_EQ(planManeuver(p, own).input_paths.front().segments(), a.input_paths.front().segments()) << seed;
  }
}

}  // namespace
}  // namespace hypark
