#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <numbers>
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

/// Two paths equal bit for bit: every segment's pose, length, curvature and
/// gear (doubles compared by their bits, so -0.0 and 0.0 differ).
inline void expectSamePathBits(const Path& p, const Path& q, const std::string& label) {
  auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  ASSERT_EQ(p.size(), q.size()) << label;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Segment& s = p.segments()[i];
    const Segment& t = q.segments()[i];
    for (const auto& [x, y] : {std::pair{s.start.x, t.start.x},
                               {s.start.y, t.start.y},
                               {s.start.theta, t.start.theta},
                               {s.length_m, t.length_m},
                               {s.curvature, t.curvature}})
      ASSERT_EQ(bits(x), bits(y)) << label << " segment " << i;
    ASSERT_EQ(s.gear, t.gear) << label << " segment " << i;
  }
}

/// Two plans equal bit for bit: status, the path (expectSamePathBits), the
/// cost, the metrics and the inputs' paths and costs.
inline void expectSamePlanBits(const PlanResult& a, const PlanResult& b, const std::string& label) {
  auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  auto samePath = [&](const Path& p, const Path& q, const std::string& what) {
    expectSamePathBits(p, q, label + ": " + what);
  };
  EXPECT_EQ(a.status, b.status) << label;
  EXPECT_EQ(a.reason, b.reason) << label;
  samePath(a.path, b.path, "path");
  EXPECT_EQ(bits(a.cost), bits(b.cost)) << label;
  const PathMetrics& m = a.metrics;
  const PathMetrics& n = b.metrics;
  for (const auto& [x, y] : {std::pair{m.length_m, n.length_m},
                             {m.reverse_length_m, n.reverse_length_m},
                             {m.max_abs_curvature, n.max_abs_curvature},
                             {m.smoothness, n.smoothness},
                             {m.min_clearance_m, n.min_clearance_m},
                             {m.min_stroke_m, n.min_stroke_m},
                             {m.duration_s, n.duration_s},
                             {m.live_lane_intrusion_m, n.live_lane_intrusion_m}})
    EXPECT_EQ(bits(x), bits(y)) << label << ": metrics";
  EXPECT_EQ(m.cusps, n.cusps) << label;
  ASSERT_EQ(a.input_paths.size(), b.input_paths.size()) << label;
  for (std::size_t i = 0; i < a.input_paths.size(); ++i) {
    samePath(a.input_paths[i], b.input_paths[i], "input " + std::to_string(i));
    EXPECT_EQ(bits(a.input_costs[i]), bits(b.input_costs[i])) << label << ": input cost " << i;
  }
}

/// Whether a plan built any roadmap (its timings name the building phases).
inline bool builtARoadmap(const PlanResult& r) {
  for (const PhaseTiming& t : r.timings)
    if (t.phase == "control_roadmap") return true;
  return false;
}

/// Two blocks leave one S-shaped way from the left to the right: below block
/// a, up the 4 m column between them, above block b.
inline PlanProblem aroundTwoBlocks() {
  PlanProblem p;
  p.name = "around two blocks";
  p.world.bounds = {-20, -12, 20, 12};
  p.world.obstacles.push_back(
      {.kind = ObstacleKind::Polygon, .id = "a", .points = {{-6, -4}, {-2, -4}, {-2, 12}, {-6, 12}}});
  p.world.obstacles.push_back(
      {.kind = ObstacleKind::Polygon, .id = "b", .points = {{2, -12}, {6, -12}, {6, 4}, {2, 4}}});
  p.start = {-14, 0, std::numbers::pi / 2};
  p.goal = {14, 0, -std::numbers::pi / 2};
  return p;
}

}  // namespace hypark::test
