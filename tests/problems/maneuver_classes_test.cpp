// The default preset against `shortest` on generated problems of the classes
// where a cusp priced too high once drove 30–60 m reverse loops (issue 13):
// on every instance and seed, the default's path is at most 1.25 × as long,
// has no more cusps, and drives at most max(8 m, 1.5 × shortest's) in reverse.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plan/maneuver_planner.h"
#include "problems/problem_classes.h"
#include "support/path_checker.h"

namespace hypark {
namespace {

HybridConfig preset(const std::string& objective, std::uint64_t seed) {
  HybridConfig cfg;
  cfg.cprm.seed = seed;
  cfg.cprm.weights = costPreset(objective);
  // Correctness, not speed, is under test here (benchmarks measure speed).
  cfg.cprm.time_budget_ms = 60000.0;
  return cfg;
}

TEST(ManeuverClasses, TheDefaultNeverBuysOffACuspWithADetour) {
  for (const std::string cls : {"park-out-wall", "open-behind"})
    for (const std::uint64_t instance : {1, 2, 3})
      for (const std::uint64_t seed : {1, 2}) {
        const PlanProblem p = generatedProblem(cls, instance);
        const std::string label = p.name + " seed " + std::to_string(seed);
        const PlanResult def = planManeuver(p, preset(std::string(kDefaultCostPreset), seed));
        const PlanResult shortest = planManeuver(p, preset("shortest", seed));
        ASSERT_TRUE(def.solved()) << label << ": " << def.reason;
        ASSERT_TRUE(shortest.solved()) << label << ": " << shortest.reason;
        for (const PlanResult* r : {&def, &shortest}) {
          const test::PathCheck check = test::checkPath(r->path, p);
          EXPECT_TRUE(check.ok) << label << ": " << check.failure;
        }
        const PathMetrics& d = def.metrics;
        const PathMetrics& s = shortest.metrics;
        EXPECT_LE(d.length_m, 1.25 * s.length_m) << label;
        EXPECT_LE(d.cusps, s.cusps) << label;
        EXPECT_LE(d.reverse_length_m, std::max(8.0, 1.5 * s.reverse_length_m)) << label;
        EXPECT_GT(d.duration_s, 0.0) << label;
      }
}

}  // namespace
}  // namespace hypark

namespace hypark {
namespace {

// The classes a planner once gave up on early (issue 14): a long lot with a
// goal between thin dividers at the far end, a large lot with start and goal
// far apart around several rows. Solved with k = 1 and k = 6, every path
// through the independent checker.
TEST(ManeuverClasses, LongAndLargeLotsAreSolved) {
  for (const std::string cls : {"angled-dividers", "large-lot"})
    for (const int k : {1, 6}) {
      const PlanProblem p = generatedProblem(cls, 1);
      HybridConfig cfg = preset(std::string(kDefaultCostPreset), 1);
      cfg.k = k;
      const PlanResult r = planManeuver(p, cfg);
      const std::string label = p.name + " k " + std::to_string(k);
      ASSERT_TRUE(r.solved()) << label << ": " << r.reason;
      const test::PathCheck check = test::checkPath(r.path, p);
      EXPECT_TRUE(check.ok) << label << ": " << check.failure;
      EXPECT_GE(std::hypot(p.goal.x - p.start.x, p.goal.y - p.start.y), 35.0) << label;
    }
}

}  // namespace
}  // namespace hypark
