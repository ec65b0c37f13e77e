#pragma once

#include <optional>
#include <vector>

#include "core/path.h"

namespace hypark {

/// What searches of a MotionGraph did, in work rather than time: a query's
/// budget counts it, so where a plan stops does not depend on the machine.
struct SearchWork {
  long expansions{0};  ///< search vertices taken from the open list (A* and the cost-to-go Dijkstra)
};

/// A directed graph of car motions searched in gear-expanded form: a search
/// vertex is (pose vertex, gear of the last motion), so a gear change between
/// two edges is charged the cusp weight, while cusps inside an edge (a
/// Reeds–Shepp curve) are already in its cost. An undirected graph could not
/// do this: it would let the search drive a forward motion backwards in the
/// same gear, which no car can, and it has no "last gear" to charge a cusp to.
///
/// Edges carry a lower bound of their cost until they are evaluated; the lazy
/// query (Bohlin & Kavraki 2000) marks the edges of each shortest path valid
/// (with their exact cost) or invalid and searches again.
class MotionGraph {
 public:
  enum class EdgeStatus { Unknown, Valid, Invalid };

  struct Edge {
    int from{0};
    int to{0};
    Gear entry{Gear::Forward};  ///< gear of the first segment
    Gear exit{Gear::Forward};   ///< gear of the last segment
    double cost{0.0};
    EdgeStatus status{EdgeStatus::Unknown};
    int tag{-1};  ///< the owner's handle to the motion (e.g. a roadmap edge or a stored path)
  };

  int addVertex(const Pose2& pose);
  int addEdge(const Edge& e);

  const Pose2& vertex(int v) const { return vertices_[static_cast<std::size_t>(v)]; }
  int vertexCount() const { return static_cast<int>(vertices_.size()); }
  const Edge& edge(int e) const { return edges_[static_cast<std::size_t>(e)]; }
  int edgeCount() const { return static_cast<int>(edges_.size()); }
  void markInvalid(int e) { edges_[static_cast<std::size_t>(e)].status = EdgeStatus::Invalid; }
  void markValid(int e, double exact_cost);

  /// What the search charges besides the edges' own costs: a gear change
  /// between two edges, starting in the first edge's gear and stopping in the
  /// last one's; `heuristic_per_m` times the straight-line distance to the
  /// goal must not exceed the true remaining cost.
  struct GearCosts {
    double cusp{0.0};
    double start_forward{0.0}, start_reverse{0.0};
    double end_forward{0.0}, end_reverse{0.0};
    double heuristic_per_m{1.0};
  };

  /// The cheapest cost from every (vertex, gear of the motion that reached
  /// it) to `goal` over the non-invalid edges at their current costs:
  /// element 2·v for forward, 2·v + 1 for reverse; +inf where the goal
  /// cannot be reached. One Dijkstra over the reversed edges.
  ///
  /// As the lazy query's heuristic it is exact for the first search and
  /// stays a consistent lower bound while edges only become invalid or
  /// dearer (an edge's cost before its check is a lower bound of its exact
  /// cost), so every later search runs almost straight along its route
  /// instead of expanding half the graph. Adding edges can make it too high:
  /// compute it again then.
  std::vector<double> costToGo(int goal, const GearCosts& costs, SearchWork* work = nullptr) const;

  /// A* from `start` (no previous gear) to `goal` (any gear) over non-invalid
  /// edges. Returns edge indices in driving order and the total cost, or
  /// nullopt when the goal is unreachable. `cost_to_go`, when given, is
  /// costToGo() of this goal on this graph or on one with fewer or cheaper
  /// edges (its vertices first); vertices beyond it use the straight line.
  struct Route {
    std::vector<int> edges;
    double cost{0.0};
  };
  std::optional<Route> shortestRoute(int start, int goal, const GearCosts& costs,
                                     const std::vector<double>* cost_to_go = nullptr, SearchWork* work = nullptr) const;

  /// Marks (1) the vertices reachable from `v` over non-invalid edges, or,
  /// with `Direction::Backward`, those from which `v` is reachable. Gears
  /// do not matter: a cusp is charged, never forbidden.
  enum class Direction { Forward, Backward };
  std::vector<char> reachable(int v, Direction direction) const;

 private:
  std::vector<Pose2> vertices_;
  std::vector<Edge> edges_;
  std::vector<std::vector<int>> out_;
  std::vector<std::vector<int>> in_;
};

}  // namespace hypark
