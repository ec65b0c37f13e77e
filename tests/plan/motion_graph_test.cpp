#include "plan/motion_graph.h"

#include <gtest/gtest.h>

namespace hypark {
namespace {

using Edge = MotionGraph::Edge;

TEST(MotionGraph, EdgesAreDirected) {
  MotionGraph g;
  const int a = g.addVertex({0, 0, 0}), b = g.addVertex({5, 0, 0});
  g.addEdge({.from = a, .to = b, .entry = Gear::Forward, .exit = Gear::Forward, .cost = 5.0});
  ASSERT_TRUE(g.shortestRoute(a, b, {.cusp = 10.0, .heuristic_per_m = 1.0}));
  EXPECT_FALSE(g.shortestRoute(b, a, {.cusp = 10.0, .heuristic_per_m = 1.0}));  // no way back along a forward motion
}

TEST(MotionGraph, AGearChangeBetweenEdgesCostsACusp) {
  // a → m forward, then m → b either in reverse (cheap edge, one cusp) or
  // forward (expensive edge, no cusp): the cusp weight decides.
  MotionGraph g;
  const int a = g.addVertex({0, 0, 0}), m = g.addVertex({1, 0, 0}), b = g.addVertex({2, 0, 0});
  g.addEdge({.from = a, .to = m, .entry = Gear::Forward, .exit = Gear::Forward, .cost = 1.0});
  const int rev = g.addEdge({.from = m, .to = b, .entry = Gear::Reverse, .exit = Gear::Reverse, .cost = 1.0});
  const int fwd = g.addEdge({.from = m, .to = b, .entry = Gear::Forward, .exit = Gear::Forward, .cost = 4.0});
  auto cheap_cusp = g.shortestRoute(a, b, {.cusp = 2.0, .heuristic_per_m = 0.0});
  ASSERT_TRUE(cheap_cusp);
  EXPECT_EQ(cheap_cusp->edges.back(), rev);
  EXPECT_DOUBLE_EQ(cheap_cusp->cost, 1.0 + 1.0 + 2.0);
  auto dear_cusp = g.shortestRoute(a, b, {.cusp = 5.0, .heuristic_per_m = 0.0});
  ASSERT_TRUE(dear_cusp);
  EXPECT_EQ(dear_cusp->edges.back(), fwd);
  EXPECT_DOUBLE_EQ(dear_cusp->cost, 5.0);
}

TEST(MotionGraph, TheFirstMotionFromTheStartIsNeverACusp) {
  MotionGraph g;
  const int a = g.addVertex({0, 0, 0}), b = g.addVertex({-3, 0, 0});
  g.addEdge({.from = a, .to = b, .entry = Gear::Reverse, .exit = Gear::Reverse, .cost = 3.0});
  auto r = g.shortestRoute(a, b, {.cusp = 100.0, .heuristic_per_m = 1.0});
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->cost, 3.0);
}

TEST(MotionGraph, InvalidEdgesAreSkipped) {
  MotionGraph g;
  const int a = g.addVertex({0, 0, 0}), b = g.addVertex({5, 0, 0});
  const int e = g.addEdge({.from = a, .to = b, .entry = Gear::Forward, .exit = Gear::Forward, .cost = 5.0});
  g.markInvalid(e);
  EXPECT_FALSE(g.shortestRoute(a, b, {.cusp = 1.0, .heuristic_per_m = 1.0}));
}

}  // namespace
}  // namespace hypark
