#include "plan/motion_graph.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "plan/random.h"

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

// A small random gear graph: both gears, cusps, dead ends.
MotionGraph randomGraph(std::uint64_t seed, int vertices, int edges) {
  MotionGraph g;
  Rng rng(seed);
  for (int v = 0; v < vertices; ++v) g.addVertex({rng.uniform(0, 20), rng.uniform(0, 20), 0});
  for (int e = 0; e < edges; ++e) {
    const int from = static_cast<int>(rng.uniform(0, vertices)), to = static_cast<int>(rng.uniform(0, vertices));
    if (from == to) continue;
    const Gear entry = rng.uniform(0, 1) < 0.5 ? Gear::Forward : Gear::Reverse;
    const Gear exit = rng.uniform(0, 1) < 0.8 ? entry : (entry == Gear::Forward ? Gear::Reverse : Gear::Forward);
    g.addEdge({.from = from, .to = to, .entry = entry, .exit = exit, .cost = rng.uniform(0.5, 5.0)});
  }
  return g;
}

// Start, stop and cusp terms all distinct, so a search that charges one
// where another belongs shows in the cost; no straight-line heuristic.
constexpr MotionGraph::GearCosts kGearCosts{.cusp = 3.0,
                                            .start_forward = 0.5,
                                            .start_reverse = 0.7,
                                            .end_forward = 0.4,
                                            .end_reverse = 0.6,
                                            .heuristic_per_m = 0.0};

TEST(MotionGraph, CostToGoIsTheCheapestRouteFromEveryVertex) {
  const MotionGraph::GearCosts costs = kGearCosts;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const MotionGraph g = randomGraph(seed, 40, 160);
    const int goal = 0;
    const std::vector<double> h = g.costToGo(goal, costs);
    for (int v = 1; v < g.vertexCount(); ++v) {
      // From v without a previous gear the search pays the start term: the
      // cheapest of the two cost-to-go values plus the first edge's start is
      // what it finds, never less than min(h_F, h_R).
      const auto r = g.shortestRoute(v, goal, costs);
      const double best = std::min(h[2 * v], h[2 * v + 1]);
      if (!r) {
        EXPECT_EQ(best, std::numeric_limits<double>::infinity()) << seed << " " << v;
        continue;
      }
      EXPECT_LE(best, r->cost + 1e-9) << seed << " " << v;
      EXPECT_GE(best + std::max(costs.start_forward, costs.start_reverse), r->cost - 1e-9) << seed << " " << v;
    }
  }
}

TEST(MotionGraph, TheCostToGoHeuristicFindsTheSameCostAfterEdgesFailOrRise) {
  const MotionGraph::GearCosts costs = kGearCosts;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    MotionGraph g = randomGraph(seed, 60, 300);
    const std::vector<double> h = g.costToGo(0, costs);  // computed once, as the lazy query does
    Rng rng(seed + 50);
    // As the lazy checks do: some edges fail, others turn out dearer.
    for (int round = 0; round < 20; ++round) {
      const int start = 1 + static_cast<int>(rng.uniform(0, g.vertexCount() - 1));
      const auto plain = g.shortestRoute(start, 0, costs);
      const auto guided = g.shortestRoute(start, 0, costs, &h);
      ASSERT_EQ(plain.has_value(), guided.has_value()) << seed << " " << round;
      if (plain) EXPECT_NEAR(plain->cost, guided->cost, 1e-9) << seed << " " << round;
      const int e = static_cast<int>(rng.uniform(0, g.edgeCount()));
      if (rng.uniform(0, 1) < 0.5)
        g.markInvalid(e);
      else
        g.markValid(e, g.edge(e).cost * rng.uniform(1.0, 3.0));
    }
  }
}

}  // namespace
}  // namespace hypark
