#include "plan/motion_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace hypark {

int MotionGraph::addVertex(const Pose2& pose) {
  vertices_.push_back(pose);
  out_.emplace_back();
  in_.emplace_back();
  return static_cast<int>(vertices_.size()) - 1;
}

int MotionGraph::addEdge(const Edge& e) {
  edges_.push_back(e);
  const int id = static_cast<int>(edges_.size()) - 1;
  out_[static_cast<std::size_t>(e.from)].push_back(id);
  in_[static_cast<std::size_t>(e.to)].push_back(id);
  return id;
}

void MotionGraph::markValid(int e, double exact_cost) {
  Edge& ed = edges_[static_cast<std::size_t>(e)];
  ed.status = EdgeStatus::Valid;
  ed.cost = exact_cost;
}

std::vector<double> MotionGraph::costToGo(int goal, const GearCosts& costs, SearchWork* work) const {
  // Backward search state 2·v + g: at v, having arrived in gear g (0 forward,
  // 1 reverse). The forward search charges an edge e out of (u, gin) its cost,
  // a cusp when gin differs from e's first gear, and the stop in its last
  // gear when it ends at the goal; the same terms are charged here.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  auto slot = [](Gear g) { return g == Gear::Forward ? 0 : 1; };
  std::vector<double> h(2 * vertices_.size(), kInf);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (std::size_t g = 0; g < 2; ++g) {
    h[2 * static_cast<std::size_t>(goal) + g] = 0.0;
    open.emplace(0.0, 2 * static_cast<std::size_t>(goal) + g);
  }
  while (!open.empty()) {
    const auto [d, sv] = open.top();
    open.pop();
    if (work) ++work->expansions;
    if (d > h[sv]) continue;
    const int v = static_cast<int>(sv / 2);
    const int g = static_cast<int>(sv % 2);
    for (const int e : in_[static_cast<std::size_t>(v)]) {
      const Edge& ed = edges_[static_cast<std::size_t>(e)];
      if (ed.status == EdgeStatus::Invalid || slot(ed.exit) != g) continue;
      double c = d + ed.cost;
      if (v == goal) c += ed.exit == Gear::Forward ? costs.end_forward : costs.end_reverse;
      for (int gin = 0; gin < 2; ++gin) {
        const double cu = c + (gin == slot(ed.entry) ? 0.0 : costs.cusp);
        const std::size_t u = 2 * static_cast<std::size_t>(ed.from) + static_cast<std::size_t>(gin);
        if (cu < h[u]) {
          h[u] = cu;
          open.emplace(cu, u);
        }
      }
    }
  }
  // The goal itself is reached: nothing more to pay there.
  return h;
}

std::optional<MotionGraph::Route> MotionGraph::shortestRoute(int start, int goal, const GearCosts& costs,
                                                             const std::vector<double>* cost_to_go,
                                                             SearchWork* work) const {
  // Search vertex = 3·v + g with g = 0 (no motion yet), 1 forward, 2 reverse.
  auto slot = [](Gear g) { return g == Gear::Forward ? 1 : 2; };
  const std::size_t n = 3 * vertices_.size();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n, kInf);
  std::vector<int> via(n, -1);          // edge that reached the search vertex
  std::vector<std::size_t> prev(n, n);  // and the search vertex it came from
  std::vector<char> closed(n, 0);
  const Pose2& g = vertices_[static_cast<std::size_t>(goal)];
  // h of search vertex 3·v + slot: the cost to go in that gear where known
  // (no gear yet, at the start: the cheaper of the two), else the straight line.
  const std::size_t known = cost_to_go ? cost_to_go->size() / 2 : 0;
  auto h = [&](int v, int gear_slot) {
    if (static_cast<std::size_t>(v) < known) {
      const std::size_t i = 2 * static_cast<std::size_t>(v);
      return gear_slot == 0 ? std::min((*cost_to_go)[i], (*cost_to_go)[i + 1])
                            : (*cost_to_go)[i + static_cast<std::size_t>(gear_slot - 1)];
    }
    const Pose2& p = vertices_[static_cast<std::size_t>(v)];
    const double dx = p.x - g.x, dy = p.y - g.y;
    return costs.heuristic_per_m * std::sqrt(dx * dx + dy * dy);
  };
  using Item = std::pair<double, std::size_t>;  // (f, search vertex)
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const std::size_t s0 = 3 * static_cast<std::size_t>(start);
  dist[s0] = 0.0;
  open.emplace(h(start, 0), s0);
  std::size_t reached = n;
  while (!open.empty()) {
    const auto [f, sv] = open.top();
    open.pop();
    if (work) ++work->expansions;
    if (closed[sv]) continue;
    closed[sv] = 1;
    const int v = static_cast<int>(sv / 3);
    if (v == goal) {
      reached = sv;
      break;
    }
    const int gin = static_cast<int>(sv % 3);
    for (const int e : out_[static_cast<std::size_t>(v)]) {
      const Edge& ed = edges_[static_cast<std::size_t>(e)];
      if (ed.status == EdgeStatus::Invalid) continue;
      double c = dist[sv] + ed.cost;
      if (gin == 0)
        c += ed.entry == Gear::Forward ? costs.start_forward : costs.start_reverse;
      else if (gin != slot(ed.entry))
        c += costs.cusp;
      if (ed.to == goal) c += ed.exit == Gear::Forward ? costs.end_forward : costs.end_reverse;
      const std::size_t tv = 3 * static_cast<std::size_t>(ed.to) + static_cast<std::size_t>(slot(ed.exit));
      // Ties go to the lower edge index so the result never depends on
      // anything but the graph.
      if (c < dist[tv] || (c == dist[tv] && via[tv] > e)) {
        if (closed[tv]) continue;
        const double to_go = h(ed.to, slot(ed.exit));
        if (to_go == kInf) continue;  // shown not to reach the goal
        dist[tv] = c;
        via[tv] = e;
        prev[tv] = sv;
        open.emplace(c + to_go, tv);
      }
    }
  }
  if (reached == n) return std::nullopt;
  Route route;
  route.cost = dist[reached];
  for (std::size_t sv = reached; sv != s0; sv = prev[sv]) route.edges.push_back(via[sv]);
  std::reverse(route.edges.begin(), route.edges.end());
  return route;
}

std::vector<char> MotionGraph::reachable(int v, Direction direction) const {
  std::vector<char> seen(vertices_.size(), 0);
  const bool forward = direction == Direction::Forward;
  std::vector<int> todo{v};
  seen[static_cast<std::size_t>(v)] = 1;
  while (!todo.empty()) {
    const int u = todo.back();
    todo.pop_back();
    for (const int e : (forward ? out_ : in_)[static_cast<std::size_t>(u)]) {
      const Edge& ed = edges_[static_cast<std::size_t>(e)];
      if (ed.status == EdgeStatus::Invalid) continue;
      const int w = forward ? ed.to : ed.from;
      if (seen[static_cast<std::size_t>(w)]) continue;
      seen[static_cast<std::size_t>(w)] = 1;
      todo.push_back(w);
    }
  }
  return seen;
}

}  // namespace hypark
