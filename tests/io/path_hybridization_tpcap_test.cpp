// Hybridization on the public TPCAP cases, read by the io layer.
#include <gtest/gtest.h>

#include <algorithm>

#include "io/tpcap_reader.h"
#include "plan/maneuver_planner.h"
#include "plan/path_hybridization.h"
#include "support/path_checker.h"
#include "support/planner_runs.h"
#include "support/tpcap_dir.h"

namespace hypark {
namespace {

HybridConfig hybrid(std::uint64_t seed, int k, int threads = 2) { return test::hybridRuns(seed, k, threads); }

// Over public cases and seeds: never worse than the best input under the same
// weights, and the shortcut pass never worse than the hybrid; always a valid
// car path.
TEST(PathHybridization, NeverWorseThanTheBestInputOnPublicCases) {
  int compared = 0, strictly_better = 0;
  for (const int c : {1, 2, 4, 5, 6, 8, 9, 10}) {
    const PlanProblem p = readTpcapFile(test::tpcapCase(c));
    for (const std::uint64_t seed : {1, 2, 3}) {
      const PlanResult r = planManeuver(p, hybrid(seed, 4));
      ASSERT_TRUE(r.solved()) << p.name << " seed " << seed << ": " << r.reason;
      ASSERT_FALSE(r.input_costs.empty());
      const double best = *std::min_element(r.input_costs.begin(), r.input_costs.end());
      EXPECT_LE(r.shortcut.cost_before, best + 1e-9) << p.name << " seed " << seed;
      EXPECT_LE(r.cost, r.shortcut.cost_before + 1e-9) << p.name << " seed " << seed;
      const test::PathCheck check = test::checkPath(r.path, p);
      EXPECT_TRUE(check.ok) << p.name << " seed " << seed << ": " << check.failure;
      ++compared;
      strictly_better += r.cost < best - 1e-6 ? 1 : 0;
    }
  }
  // Hybridization must also do something: most runs improve on every input.
  EXPECT_GE(strictly_better, compared / 2) << strictly_better << " of " << compared;
}

TEST(PathHybridization, SameSeedAndKGiveTheSamePathWithOneOrTwoThreads) {
  const PlanProblem p = readTpcapFile(test::tpcapCase(4));
  const PlanResult one = planManeuver(p, hybrid(11, 4, 1));
  const PlanResult two = planManeuver(p, hybrid(11, 4, 2));
  ASSERT_TRUE(one.solved());
  EXPECT_EQ(one.path.segments(), two.path.segments());
  EXPECT_EQ(one.cost, two.cost);
  ASSERT_EQ(one.input_paths.size(), two.input_paths.size());
  for (std::size_t i = 0; i < one.input_paths.size(); ++i)
    EXPECT_EQ(one.input_paths[i].segments(), two.input_paths[i].segments());
}

}  // namespace
}  // namespace hypark
