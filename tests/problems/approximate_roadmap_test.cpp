#include "plan/approximate_roadmap.h"

#include <gtest/gtest.h>

#include "plan/line_arc_line.h"
#include "problems/example_problems.h"

namespace hypark {
namespace {

TEST(ApproximateRoadmap, EdgesAreTheLineArcLineCurvesBetweenTheirStates) {
  const PlanProblem p = exampleProblem("reverse-in");
  const CollisionWorld world(p.world, p.car);
  Rng rng(5);
  const ControlRoadmap control = ControlRoadmap::build(world, CprmConfig{}, rng);
  const ApproximateRoadmap rm = ApproximateRoadmap::build(control, world);
  ASSERT_GT(rm.edges().size(), 100u);
  int forward = 0;
  for (int e = 0; e < static_cast<int>(rm.edges().size()); ++e) {
    const auto& ed = rm.edges()[static_cast<std::size_t>(e)];
    const Path path = rm.edgePath(e);
    const Pose2& to = rm.states()[static_cast<std::size_t>(ed.to)];
    EXPECT_NEAR(path.length(), ed.length_m, 1e-9);
    EXPECT_NEAR(path.end().x, to.x, 1e-9);
    EXPECT_NEAR(path.end().y, to.y, 1e-9);
    for (const Segment& s : path.segments()) {
      EXPECT_EQ(s.gear, ed.gear);
      EXPECT_LE(std::abs(s.curvature), p.car.maxCurvature());
    }
    forward += ed.gear == Gear::Forward ? 1 : 0;
  }
  // Every curve is there in both gears.
  EXPECT_EQ(2 * forward, static_cast<int>(rm.edges().size()));
}

TEST(ApproximateRoadmap, HoldsEveryFeasiblePairThroughAControlNode) {
  const PlanProblem p = exampleProblem("parallel");
  const CollisionWorld world(p.world, p.car);
  Rng rng(9);
  const ControlRoadmap control = ControlRoadmap::build(world, CprmConfig{}, rng);
  const ApproximateRoadmap rm = ApproximateRoadmap::build(control, world);
  // Brute force over all ordered pairs of states through the local planner:
  // every forward curve it finds between a state heading into a control node
  // and one heading out of it must be a roadmap edge.
  int brute = 0;
  const auto& nodes = control.nodes();
  for (std::size_t v = 0; v < nodes.size(); ++v) {
    const auto& inc = control.incident(static_cast<int>(v));
    for (int j : inc)
      for (int k : inc) {
        if (j == k) continue;
        const auto& ej = control.edges()[static_cast<std::size_t>(j)];
        const auto& ek = control.edges()[static_cast<std::size_t>(k)];
        const Point2 a = nodes[static_cast<std::size_t>(ej.u == static_cast<int>(v) ? ej.v : ej.u)];
        const Point2 b = nodes[static_cast<std::size_t>(ek.u == static_cast<int>(v) ? ek.v : ek.u)];
        const Point2 V = nodes[v];
        const Pose2 c1{0.5 * (a.x + V.x), 0.5 * (a.y + V.y), std::atan2(V.y - a.y, V.x - a.x)};
        const Pose2 c2{0.5 * (b.x + V.x), 0.5 * (b.y + V.y), std::atan2(b.y - V.y, b.x - V.x)};
        if (world.collides(c1) || world.collides(c2)) continue;
        if (lineArcLineLength(c1, c2, Gear::Forward, p.car.minTurningRadius_m() * (1 + 1e-9))) ++brute;
      }
  }
  int forward = 0;
  for (const auto& ed : rm.edges()) forward += ed.gear == Gear::Forward ? 1 : 0;
  EXPECT_EQ(forward, brute);
}

}  // namespace
}  // namespace hypark
