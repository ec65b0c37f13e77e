#include "plan/path_hybridization.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <tuple>

#include "plan/line_arc_line.h"
#include "plan/reeds_shepp.h"

namespace hypark {

namespace {

/// The hybrid graph's searches look for a cancel this often (queue pops).
constexpr long kCancelCheckPops = 4096;
/// Pose spacing of the probes of a rejected crossover's siblings.
constexpr double kProbeSpacing_m = 0.5;

struct HState {
  Pose2 pose;
  int path{-1};     // input path it lies on (-1 for the shared start and goal)
  double s_m{0.0};  // arc length along that path
};

enum class EdgeStatus { Unknown, Valid, Invalid };

struct HEdge {
  int from{0};
  int to{0};
  Path motion;
  double cost{0.0};  // segments and internal joints (+ clearance once checked)
  EdgeStatus status{EdgeStatus::Unknown};
};

class HGraph {
 public:
  int addState(const HState& s) {
    states_.push_back(s);
    out_.emplace_back();
    in_.emplace_back();
    return static_cast<int>(states_.size()) - 1;
  }
  void addEdge(HEdge e) {
    out_[static_cast<std::size_t>(e.from)].push_back(static_cast<int>(edges_.size()));
    in_[static_cast<std::size_t>(e.to)].push_back(static_cast<int>(edges_.size()));
    edges_.push_back(std::move(e));
  }
  const HState& state(int i) const { return states_[static_cast<std::size_t>(i)]; }
  HEdge& edge(int e) { return edges_[static_cast<std::size_t>(e)]; }
  const HEdge& edge(int e) const { return edges_[static_cast<std::size_t>(e)]; }
  int stateCount() const { return static_cast<int>(states_.size()); }
  int edgeCount() const { return static_cast<int>(edges_.size()); }
  const std::vector<int>& out(int v) const { return out_[static_cast<std::size_t>(v)]; }
  const std::vector<int>& in(int v) const { return in_[static_cast<std::size_t>(v)]; }

  /// Cheapest route from `start` to `goal` over non-invalid edges, searched on
  /// edges (the search state is the last edge driven) with A* on the
  /// straight-line distance; nullopt when unreachable.
  /// The cheapest cost from having driven each edge to the goal, over the
  /// non-invalid edges at their current costs (+inf where the goal cannot be
  /// reached): one Dijkstra over the reversed graph. As the search's
  /// heuristic it is exact at first and stays a consistent lower bound while
  /// edges only become invalid or dearer, as the lazy checks make them, so
  /// each search runs almost straight along its route.
  /// A cancel (Ctrl-C) cuts it short: a big graph takes seconds.
  std::vector<double> costToGo(int goal, const CostWeights& w, const Deadline& deadline) const {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    std::vector<double> h(edges_.size(), kInf);
    auto ends = [&](const HEdge& ed) { return ed.to == goal ? endCost(ed.motion.segments().back().gear, w) : 0.0; };
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    for (const int f : in(goal)) {
      if (edge(f).status == EdgeStatus::Invalid) continue;
      h[static_cast<std::size_t>(f)] = 0.0;
      open.emplace(0.0, f);
    }
    for (long pops = 0; !open.empty(); ++pops) {
      if (pops % kCancelCheckPops == 0 && deadline.cancelled()) break;
      const auto [d, f] = open.top();
      open.pop();
      if (d > h[static_cast<std::size_t>(f)]) continue;
      const HEdge& fd = edge(f);
      const double via = d + fd.cost + ends(fd);
      const Segment& first = fd.motion.segments().front();
      for (const int e : in(fd.from)) {
        const HEdge& ed = edge(e);
        if (ed.status == EdgeStatus::Invalid || ed.to == goal) continue;
        const double c = via + jointCost(ed.motion.segments().back(), first, w);
        if (c < h[static_cast<std::size_t>(e)]) {
          h[static_cast<std::size_t>(e)] = c;
          open.emplace(c, e);
        }
      }
    }
    return h;
  }

  /// Cheapest route from `start` to `goal` over non-invalid edges, searched on
  /// edges (the search state is the last edge driven) with A* on
  /// `cost_to_go` (costToGo() of this graph or of one with fewer or cheaper
  /// edges); nullopt when unreachable.
  std::optional<std::vector<int>> cheapestRoute(int start, int goal, const CostWeights& w,
                                                const std::vector<double>& cost_to_go, const Deadline& deadline) const {
    const std::size_t n = edges_.size();
    constexpr double kInf = std::numeric_limits<double>::infinity();
    std::vector<double> dist(n, kInf);
    std::vector<int> prev(n, -1);
    std::vector<char> closed(n, 0);
    auto h = [&](int e) { return cost_to_go[static_cast<std::size_t>(e)]; };
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    // Starting and stopping are charged on the first and last edge.
    auto ends = [&](const HEdge& ed) { return ed.to == goal ? endCost(ed.motion.segments().back().gear, w) : 0.0; };
    for (const int e : out(start)) {
      if (edge(e).status == EdgeStatus::Invalid) continue;
      const double c = endCost(edge(e).motion.segments().front().gear, w) + edge(e).cost + ends(edge(e));
      if (h(e) == kInf) continue;  // shown not to reach the goal
      dist[static_cast<std::size_t>(e)] = c;
      open.emplace(c + h(e), e);
    }
    int reached = -1;
    for (long pops = 0; !open.empty(); ++pops) {
      if (pops % kCancelCheckPops == 0 && deadline.cancelled()) return std::nullopt;
      const int e = open.top().second;
      open.pop();
      if (closed[static_cast<std::size_t>(e)]) continue;
      closed[static_cast<std::size_t>(e)] = 1;
      const HEdge& ed = edge(e);
      if (ed.to == goal) {
        reached = e;
        break;
      }
      const Segment& last = ed.motion.segments().back();
      for (const int f : out(ed.to)) {
        const HEdge& fd = edge(f);
        if (fd.status == EdgeStatus::Invalid || closed[static_cast<std::size_t>(f)]) continue;
        const double c =
            dist[static_cast<std::size_t>(e)] + jointCost(last, fd.motion.segments().front(), w) + fd.cost + ends(fd);
        // Ties go to the lower edge index: the result depends on the graph only.
        if (h(f) == kInf) continue;
        if (c < dist[static_cast<std::size_t>(f)] ||
            (c == dist[static_cast<std::size_t>(f)] && prev[static_cast<std::size_t>(f)] > e)) {
          dist[static_cast<std::size_t>(f)] = c;
          prev[static_cast<std::size_t>(f)] = e;
          open.emplace(c + h(f), f);
        }
      }
    }
    if (reached < 0) return std::nullopt;
    std::vector<int> route;
    for (int e = reached; e >= 0; e = prev[static_cast<std::size_t>(e)]) route.push_back(e);
    std::reverse(route.begin(), route.end());
    return route;
  }

 private:
  std::vector<HState> states_;
  std::vector<HEdge> edges_;
  std::vector<std::vector<int>> out_;
  std::vector<std::vector<int>> in_;
};

double clearanceCost(const Path& p, const CostWeights& w, const CostWorld& cost) {
  double c = 0.0;
  for (const Segment& s : p.segments()) c += clearancePenalty(s, w, cost.clearance, 0.1, cost.body_radius_m);
  return c;
}

}  // namespace

HybridizationOutcome hybridize(const std::vector<Path>& inputs, const CollisionWorld& world, const CostWeights& w,
                               const CostWorld& cost, const HybridConfig& config, Deadline deadline) {
  HybridizationOutcome out;
  const CostWorld lanes = withoutClearance(cost);
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const double c = pathCost(inputs[i], w, cost);
    if (out.best_input < 0 || c < out.best_input_cost) {
      out.best_input = static_cast<int>(i);
      out.best_input_cost = c;
    }
  }
  if (out.best_input < 0) return out;
  out.path = inputs[static_cast<std::size_t>(out.best_input)];
  out.cost = out.best_input_cost;
  if (inputs.size() < 2 && config.crossovers_per_path <= 0) return out;

  const auto t_graph = Clock::now();
  const double rmin = world.car().minTurningRadius_m();
  HGraph g;
  const int start = g.addState({inputs.front().start(), -1, 0.0});
  const int goal = g.addState({inputs.front().end(), -1, 0.0});
  // States along each input and its pieces as valid edges.
  std::vector<std::vector<int>> path_states(inputs.size());
  std::map<std::tuple<double, double, double>, int> state_at;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    int prev = start;
    double s0 = 0.0;
    path_states[i].push_back(start);
    const auto& segs = inputs[i].segments();
    for (std::size_t k = 0; k < segs.size(); ++k) {
      const Segment& seg = segs[k];
      const int pieces = std::max(1, static_cast<int>(std::ceil(seg.length_m / config.state_spacing_m)));
      for (int p = 0; p < pieces; ++p) {
        const double a = seg.length_m * p / pieces, b = seg.length_m * (p + 1) / pieces;
        const bool last = k + 1 == segs.size() && p + 1 == pieces;
        int to = goal;
        if (!last) {
          const Pose2 at = seg.poseAt(b);
          // Inputs that share a stretch (the escape out of a tight goal is
          // the same in every run) share its states: one vertex, and no
          // crossovers between copies of the same pose.
          const auto [it, fresh] = state_at.try_emplace(std::tuple{at.x, at.y, at.theta}, g.stateCount());
          if (fresh) g.addState({at, static_cast<int>(i), s0 + b});
          to = it->second;
        }
        Path piece({Segment{.start = seg.poseAt(a), .length_m = b - a, .curvature = seg.curvature, .gear = seg.gear}});
        const double c = motionCost(piece, w, cost);
        g.addEdge({prev, to, std::move(piece), c, EdgeStatus::Valid});
        if (!last && (path_states[i].empty() || path_states[i].back() != to)) path_states[i].push_back(to);
        prev = to;
      }
      s0 += seg.length_m;
    }
  }
  // Crossovers: from each state to the nearest few states of every path
  // (its own path too, where the path wanders: far along it, near in space).
  const double r2 = config.crossover_radius_m * config.crossover_radius_m;
  for (int a = 0; a < g.stateCount(); ++a) {
    if (deadline.cancelled()) return out;  // Ctrl-C: the graph of k inputs takes seconds; the best input stands
    const HState& sa = g.state(a);
    if (a == goal) continue;
    // The candidate targets: each path's states, and (as a path of its own)
    // the goal, so that any state may finish the maneuver directly.
    for (std::size_t j = 0; j <= inputs.size(); ++j) {
      std::vector<std::pair<double, int>> near;
      const std::vector<int> goal_only{goal};
      for (const int b : j < inputs.size() ? path_states[j] : goal_only) {
        if (b == a || b == start) continue;
        const HState& sb = g.state(b);
        const double dx = sb.pose.x - sa.pose.x, dy = sb.pose.y - sa.pose.y, d2 = dx * dx + dy * dy;
        if (d2 > r2) continue;
        if (sb.path == sa.path && sa.path >= 0) {
          const double along = sb.s_m - sa.s_m;
          if (along <= 1.5 * std::sqrt(d2) + 1.0) continue;  // no shortcut to be had
        }
        near.emplace_back(d2, b);
      }
      std::sort(near.begin(), near.end());
      if (static_cast<int>(near.size()) > config.crossovers_per_path)
        near.resize(static_cast<std::size_t>(config.crossovers_per_path));
      for (const auto& [d2, b] : near) {
        const Pose2& pa = sa.pose;
        const Pose2& pb = g.state(b).pose;
        // Not probed up front: over thousands of candidates the probes cost
        // more than the few searches that lazy rejections take.
        // A named copy: clang 14 (Debian's, used for fuzzing) cannot capture a structured binding.
        const int to = b;
        auto add = [&](Path m) {
          const double c = motionCost(m, w, lanes);  // clearance is added once the crossover is checked
          g.addEdge({a, to, std::move(m), c, EdgeStatus::Unknown});
        };
        bool any = false;
        for (const Gear gear : {Gear::Forward, Gear::Reverse})
          if (auto m = lineArcLine(pa, pb, gear, rmin)) {
            any = true;
            add(std::move(*m));
          }
        if (!any) {
          Path rs = reedsSheppShortest(pa, pb, rmin);
          // A curve much longer than the gap is a loop no hybrid would take.
          if (!rs.empty() && rs.length() <= 2.0 * std::sqrt(d2) + 2.0) add(std::move(rs));
        }
      }
    }
  }
  out.states = g.stateCount();
  out.edges = g.edgeCount();
  out.graph_ms = msSince(t_graph);

  // Lazy search: check the crossovers of the cheapest route, drop the ones
  // that collide, cost the rest exactly (clearance), search again.
  std::optional<std::vector<int>> route;
  // The heuristic, once: the graph gains no edges below, checks only drop
  // edges or raise their costs.
  const auto t_heuristic = Clock::now();
  const std::vector<double> cost_to_go = g.costToGo(goal, w, deadline);
  out.search_ms += msSince(t_heuristic);
  // Bounded in work (lazy iterations), the deadline only a safety stop; the
  // best input stands when either ends the search.
  while (!deadline.passed() && out.lazy_iterations < config.cprm.max_lazy_iterations) {
    const auto t_search = Clock::now();
    ++out.lazy_iterations;
    route = g.cheapestRoute(start, goal, w, cost_to_go, deadline);
    out.search_ms += msSince(t_search);
    if (!route) break;  // cannot happen while the inputs are in the graph
    const auto t_check = Clock::now();
    bool changed = false;
    for (const int e : *route) {
      HEdge& ed = g.edge(e);
      if (ed.status != EdgeStatus::Unknown) continue;
      ++out.crossovers_checked;
      if (world.collides(ed.motion)) {
        ed.status = EdgeStatus::Invalid;
        ++out.crossovers_rejected;
        changed = true;
        // Where one crossover out of a state collides, its siblings often
        // do too (an obstacle right beside the state): probe them at a few
        // poses now rather than find them one search at a time. A pose that
        // collides fails the full check too, so the route found is the same.
        for (const int f : g.out(ed.from)) {
          HEdge& fd = g.edge(f);
          if (fd.status != EdgeStatus::Unknown || !world.probeCollides(fd.motion, kProbeSpacing_m)) continue;
          fd.status = EdgeStatus::Invalid;
          ++out.crossovers_checked;
          ++out.crossovers_rejected;
        }
        continue;
      }
      ed.status = EdgeStatus::Valid;
      const double extra = clearanceCost(ed.motion, w, cost);
      ed.cost += extra;
      changed = changed || extra > 0.0;
    }
    out.check_ms += msSince(t_check);
    if (changed) continue;
    Path hybrid;
    for (const int e : *route) hybrid.append(g.edge(e).motion);
    hybrid = mergeContinuations(hybrid);  // a route along an input is that input again
    const double c = pathCost(hybrid, w, cost);
    // Merging pieces changes where the world terms are sampled; keep
    // the promise "never worse than the best input" exactly.
    if (c < out.cost) {
      out.path = std::move(hybrid);
      out.cost = c;
    }
    break;
  }
  return out;
}

}  // namespace hypark
