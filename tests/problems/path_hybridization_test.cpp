// Hybridization on the built-in example problems.
#include "plan/path_hybridization.h"

#include <gtest/gtest.h>

#include "collision/collision_world.h"
#include "plan/cost_model.h"
#include "plan/maneuver_planner.h"
#include "problems/example_problems.h"
#include "support/planner_runs.h"

namespace hypark {
namespace {

HybridConfig hybrid(std::uint64_t seed, int k, int threads = 2) { return test::hybridRuns(seed, k, threads); }

TEST(PathHybridization, TheCostIsPathCostOfTheResult) {
  const PlanProblem p = exampleProblem("reverse-in");
  const PlanResult r = planManeuver(p, hybrid(4, 5));
  ASSERT_TRUE(r.solved());
  const CollisionWorld world(p.world, p.car);
  const double recomputed =
      pathCost(r.path, HybridConfig{}.cprm.weights, {.clearance = [&](const Pose2& q) { return world.clearance(q); }});
  EXPECT_NEAR(r.cost, recomputed, 1e-6 * r.cost);
}

TEST(PathHybridization, KOneIsPlainCprm) {
  const PlanProblem p = exampleProblem("parallel");
  const PlanResult k1 = planManeuver(p, hybrid(3, 1));
  HybridConfig six = hybrid(3, 6);
  const PlanResult k6 = planManeuver(p, six);
  ASSERT_TRUE(k1.solved());
  ASSERT_TRUE(k6.solved());
  EXPECT_TRUE(k1.input_paths.empty());
  // Run 0 of the k runs uses the configured seed: it is the k = 1 path.
  ASSERT_FALSE(k6.input_paths.empty());
  EXPECT_EQ(k6.input_paths.front().segments(), k1.path.segments());
  EXPECT_LE(k6.cost, k1.cost + 1e-9);
}

}  // namespace
}  // namespace hypark
