#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "plan/maneuver_planner.h"
#include "support/path_checker.h"

namespace hypark::test {

/// The planner settings of the tests that plan whole maneuvers, shared by the
/// plan, problems and io tests that split one planner's tests by the inputs
/// they read. Correctness, not speed, is under test there (benchmarks measure
/// speed): a generous budget keeps slow or loaded machines from failing them.
inline HybridConfig hybridRuns(std::uint64_t seed, int k, int threads = 2) {
  HybridConfig cfg;
  cfg.k = k;
  cfg.threads = threads;
  cfg.cprm.seed = seed;
  cfg.cprm.time_budget_ms = 60000.0;
  return cfg;
}

/// One C-PRM run, no hybridization.
inline HybridConfig cprmOnly(std::uint64_t seed) { return hybridRuns(seed, 1); }

/// A solved plan whose path the independent checker accepts and whose
/// metrics agree with the path.
inline void expectValid(const PlanProblem& problem, const PlanResult& r, const std::string& label) {
  ASSERT_TRUE(r.solved()) << label << ": " << toString(r.status) << ": " << r.reason;
  const PathCheck check = checkPath(r.path, problem);
  EXPECT_TRUE(check.ok) << label << ": " << check.failure;
  EXPECT_NEAR(r.metrics.length_m, r.path.length(), 1e-9) << label;
  EXPECT_LE(r.metrics.max_abs_curvature, problem.car.maxCurvature() * (1 + 1e-12)) << label;
  EXPECT_GT(r.metrics.min_clearance_m, 0.0) << label;
}

}  // namespace hypark::test
