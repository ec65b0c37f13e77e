#include "plan/cprm_planner.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "plan/component_bridges.h"
#include "plan/cost_model.h"
#include "plan/line_arc_line.h"
#include "plan/motion_graph.h"
#include "plan/reeds_shepp.h"

namespace hypark {

namespace {

/// The graph of one query plus the motions its non-roadmap edges stand for.
/// The scale of each edge's cost in one query's search (CprmConfig::query_cost_noise).
class SearchNoise {
 public:
  SearchNoise(double noise, std::uint64_t seed) : noise_(noise), seed_(seed) {}
  /// `key` names the edge (a roadmap edge's index, or a query motion's).
  double factor(std::uint64_t key) const {
    if (noise_ <= 0.0) return 1.0;
    return 1.0 + noise_ * Rng(seed_ ^ (0xD1B54A32D192ED03ull * (key + 1))).uniform(0.0, 1.0);
  }

 private:
  double noise_;
  std::uint64_t seed_;
};

class QueryGraph {
 public:
  QueryGraph(const ApproximateRoadmap& rm, const CollisionWorld& world, const CostWeights& w, const CostWorld& cost,
             SearchNoise noise)
      : rm_(rm), world_(world), w_(w), cost_(cost), lanes_(withoutClearance(cost)), noise_(noise) {
    for (const Pose2& s : rm.states()) graph_.addVertex(s);
    for (int e = 0; e < static_cast<int>(rm.edges().size()); ++e) {
      const auto& ed = rm.edges()[static_cast<std::size_t>(e)];
      // Time, length, reverse and live-lane terms are a lower bound of the
      // exact cost: the curvature jumps and clearance are added when the edge
      // is checked. The live-lane term needs no check and is cheap next to
      // one; charged up front it keeps the search from trying one route
      // through the traffic's lane after another (hundreds of searches where
      // lanes cross a roadmap, each costing more than pricing every edge).
      double lb = segmentCost(Segment{.start = {}, .length_m = ed.length_m, .gear = ed.gear}, w);
      if (lanes_.live_lanes) {
        const Path path = rm.edgePath(e);
        for (const Segment& sg : path.segments()) lb += worldPenalty(sg, w, lanes_);
      }
      lb *= noise_.factor(static_cast<std::uint64_t>(e));
      graph_.addEdge({.from = ed.from, .to = ed.to, .entry = ed.gear, .exit = ed.gear, .cost = lb, .tag = e});
    }
  }

  MotionGraph& graph() { return graph_; }
  /// Where a motion starts the maneuver or ends it (its first and last
  /// strokes are then whole strokes of the plan).
  void setEnds(int start, int goal, double min_stroke_m) {
    start_ = start;
    goal_ = goal;
    min_stroke_m_ = min_stroke_m;
  }
  int addVertex(const Pose2& p) { return graph_.addVertex(p); }

  enum class Check {
    Known,  ///< collision-free already (escape moves): exact cost now
    Lazy,   ///< checked when a route uses it; until then its cost is a lower bound
  };

  /// Adds a start, goal or escape motion. A lazy one is first probed at a
  /// few poses: most connections that collide do so near their tight end and
  /// are dropped here for a few pose checks, instead of costing a search each.
  void addMotion(int from, int to, Path path, Check check) {
    const auto& segs = path.segments();
    if (segs.empty() || !strokesFit(path, from, to)) return;
    const bool known = check == Check::Known;
    if (!known && world_.probeCollides(path, kProbeSpacing_m)) return;
    MotionGraph::Edge e{.from = from,
                        .to = to,
                        .entry = segs.front().gear,
                        .exit = segs.back().gear,
                        .cost = motionCost(path, w_, known ? cost_ : lanes_) * noise_.factor(motionKey(extra_.size())),
                        .status = known ? MotionGraph::EdgeStatus::Valid : MotionGraph::EdgeStatus::Unknown,
                        .tag = -1 - static_cast<int>(extra_.size())};
    extra_.push_back(std::move(path));
    graph_.addEdge(e);
  }

  /// The search's scale of edge e's cost (its exact cost, once checked, is scaled alike).
  double noiseFactor(int e) const {
    const int tag = graph_.edge(e).tag;
    return noise_.factor(tag >= 0 ? static_cast<std::uint64_t>(tag) : motionKey(static_cast<std::size_t>(-1 - tag)));
  }

  Path motion(int e) const {
    const int tag = graph_.edge(e).tag;
    return tag >= 0 ? rm_.edgePath(tag) : extra_[static_cast<std::size_t>(-1 - tag)];
  }

 private:
  // The strokes of a motion that are whole strokes of any route through it
  // (those between two of its cusps, and its first or last at the start or
  // goal) must not be shorter than the minimum stroke.
  bool strokesFit(const Path& path, int from, int to) const {
    if (min_stroke_m_ <= 0.0) return true;
    const std::vector<double> strokes = strokeLengths(path);
    for (std::size_t i = 0; i < strokes.size(); ++i) {
      const bool whole = (i > 0 || from == start_) && (i + 1 < strokes.size() || to == goal_);
      if (whole && strokes[i] < min_stroke_m_ - 1e-9) return false;
    }
    return true;
  }

  // Query motions are keyed apart from the roadmap's edges.
  static std::uint64_t motionKey(std::size_t i) { return (1ull << 40) + i; }

  static constexpr double kProbeSpacing_m = 0.5;
  int start_{-1};
  int goal_{-1};
  double min_stroke_m_{0.0};
  const ApproximateRoadmap& rm_;
  const CollisionWorld& world_;
  const CostWeights& w_;
  const CostWorld& cost_;
  CostWorld lanes_;  // the terms charged before a check: the live lanes (withoutClearance)
  SearchNoise noise_;
  MotionGraph graph_;
  std::vector<Path> extra_;
};

// The local planner for start and goal connections: line–arc–line in each
// gear where feasible, else the shortest Reeds–Shepp curve.
std::vector<Path> localMotions(const Pose2& a, const Pose2& b, double rmin) {
  std::vector<Path> out;
  for (const Gear g : {Gear::Forward, Gear::Reverse})
    if (auto p = lineArcLine(a, b, g, rmin)) out.push_back(std::move(*p));
  if (out.empty()) {
    Path rs = reedsSheppShortest(a, b, rmin);
    if (!rs.empty()) out.push_back(std::move(rs));
  }
  return out;
}

}  // namespace

CprmPlanner::CprmPlanner(const CollisionWorld& world, const CprmConfig& config)
    : CprmPlanner(world, config, std::make_shared<const CprmRoadmap>(CprmRoadmap::build(world, config))) {}

CprmPlanner::CprmPlanner(const CollisionWorld& world, const CprmConfig& config,
                         std::shared_ptr<const CprmRoadmap> roadmap)
    : world_(world), config_(config), roadmap_(std::move(roadmap)) {}

CprmOutcome CprmPlanner::query(const Pose2& start, const Pose2& goal, const QueryEscapes& escapes,
                               const CostWorld& cost, Deadline deadline) const {
  CprmOutcome out;
  const ControlRoadmap& control = roadmap_->control;
  const ApproximateRoadmap& approx = roadmap_->approx;
  out.stats.control_nodes = static_cast<int>(control.nodes().size());
  out.stats.control_edges = static_cast<int>(control.edges().size());
  out.stats.nodes = static_cast<int>(approx.states().size());
  out.stats.edges = static_cast<int>(approx.edges().size());
  const CostWeights& w = config_.weights;
  const double rmin = world_.car().minTurningRadius_m();

  auto t_connect = Clock::now();
  QueryGraph qg(approx, world_, w, cost, SearchNoise{config_.query_cost_noise, config_.query_seed});
  using Check = QueryGraph::Check;
  const int s = qg.addVertex(start);
  const int g = qg.addVertex(goal);
  qg.setEnds(s, g, config_.min_stroke_m);

  // Roadmap states near a pose: the `limit` nearest, then as many again of
  // the nearest among those at least 1.5 turning radii away. In a dense
  // roadmap the nearest states all lie within a metre or two, where the only
  // curves that fit go back and forth (a cusp right at the start, which no
  // later crossover removes); a curve to a farther state can sweep round in
  // one gear.
  auto nearStates = [&](const Pose2& p, int limit) {
    std::vector<std::pair<double, int>> near, far;
    const double r2 = config_.start_goal_radius_m * config_.start_goal_radius_m;
    const double far2 = 2.25 * rmin * rmin;
    const auto& st = approx.states();
    for (int i = 0; i < static_cast<int>(st.size()); ++i) {
      const double dx = st[static_cast<std::size_t>(i)].x - p.x, dy = st[static_cast<std::size_t>(i)].y - p.y;
      const double d2 = dx * dx + dy * dy;
      if (d2 > r2) continue;
      near.emplace_back(d2, i);
      if (d2 >= far2) far.emplace_back(d2, i);
    }
    std::sort(near.begin(), near.end());
    std::sort(far.begin(), far.end());
    if (static_cast<int>(near.size()) > limit) near.resize(static_cast<std::size_t>(limit));
    const std::size_t nearest = near.size();
    for (const auto& f : far) {
      if (near.size() >= 2 * nearest) break;
      if (f.first > near[nearest - 1].first) near.push_back(f);  // not already among the nearest
    }
    return near;
  };
  auto connectFrom = [&](int v, int limit) {
    for (const auto& [d2, i] : nearStates(qg.graph().vertex(v), limit))
      for (Path& m : localMotions(qg.graph().vertex(v), approx.states()[static_cast<std::size_t>(i)], rmin))
        qg.addMotion(v, i, std::move(m), Check::Lazy);
  };
  auto connectTo = [&](int v, int limit) {
    for (const auto& [d2, i] : nearStates(qg.graph().vertex(v), limit))
      for (Path& m : localMotions(approx.states()[static_cast<std::size_t>(i)], qg.graph().vertex(v), rmin))
        qg.addMotion(i, v, std::move(m), Check::Lazy);
  };
  connectFrom(s, config_.start_goal_candidates);
  connectTo(g, config_.start_goal_candidates);
  for (Path& m : localMotions(start, goal, rmin)) qg.addMotion(s, g, std::move(m), Check::Lazy);
  double connect_ms = 0.0;

  // Escape maneuvers (DESIGN.md, "Tight slots"): from a tight start they are
  // driven as found, into a tight goal backwards; every pose along them is
  // connected to the roadmap and to the other end, the open pose at the end
  // to as many states as the start and goal, the poses inside the tight spot
  // (whose connections rarely fit) to a few.
  auto limitAt = [&](std::size_t i, std::size_t n) {
    return i + 1 == n ? config_.start_goal_candidates : std::max(1, config_.start_goal_candidates / 5);
  };
  bool start_escapes = false, goal_escapes = false;
  auto addStartEscapes = [&]() {
    start_escapes = true;
    for (const Path& esc : escapes.fromStart()) {
      int prev = s;
      for (std::size_t i = 0; i < esc.size(); ++i) {
        const Segment& seg = esc.segments()[i];
        const int v = qg.addVertex(seg.end());
        qg.addMotion(prev, v, Path({seg}), Check::Known);
        connectFrom(v, limitAt(i, esc.size()));
        for (Path& m : localMotions(seg.end(), goal, rmin)) qg.addMotion(v, g, std::move(m), Check::Lazy);
        prev = v;
      }
    }
  };
  auto addGoalEscapes = [&]() {
    goal_escapes = true;
    for (const Path& esc : escapes.fromGoal()) {
      int next = g;
      for (std::size_t i = 0; i < esc.size(); ++i) {
        const Segment& seg = esc.segments()[i];
        const int v = qg.addVertex(seg.end());
        qg.addMotion(v, next, Path({reversed(seg)}), Check::Known);
        connectTo(v, limitAt(i, esc.size()));
        for (Path& m : localMotions(start, seg.end(), rmin)) qg.addMotion(s, v, std::move(m), Check::Lazy);
        next = v;
      }
    }
  };
  // The last resort before giving up: a fan of straight and full-lock moves
  // of a few lengths out of the start and into the goal, each end pose
  // connected to the roadmap. It helps where the nearest roadmap states all
  // face the wrong way for a curve that fits (a start between two obstacles).
  bool fans_added = false;
  auto addFans = [&]() {
    fans_added = true;
    const double kappa = world_.car().maxCurvature();
    const int limit = std::max(1, config_.start_goal_candidates / 4);
    for (const Gear gear : {Gear::Forward, Gear::Reverse})
      for (const double steer : {-1.0, 0.0, 1.0})
        for (const double length : {1.0, 2.5, 5.0}) {
          const Segment out_move{.start = start, .length_m = length, .curvature = steer * kappa, .gear = gear};
          if (!world_.collides(out_move)) {
            const int v = qg.addVertex(out_move.end());
            qg.addMotion(s, v, Path({out_move}), Check::Known);
            connectFrom(v, limit);
          }
          // Into the goal: the move that leaves the goal, driven backwards.
          const Segment leave{.start = goal, .length_m = length, .curvature = steer * kappa, .gear = gear};
          if (!world_.collides(leave)) {
            const int v = qg.addVertex(leave.end());
            qg.addMotion(v, g, Path({reversed(leave)}), Check::Known);
            connectTo(v, limit);
          }
        }
  };
  // Bridges between the two sides (componentBridgePoses): every bridge pose,
  // and the ends of straight strokes through it in both gears, connected
  // to the roadmap both ways and to the start and goal. A stroke is how a
  // car passes a gap barely wider than itself, which curves between
  // roadmap states only hit by luck.
  Rng bridge_rng(config_.seed ^ 0x6C8E9CF570932BD5ull);
  int bridge_rounds = 0;
  auto addBridges = [&]() {
    ++bridge_rounds;
    using Direction = MotionGraph::Direction;
    const std::vector<char> from = qg.graph().reachable(s, Direction::Forward);
    const std::vector<char> to = qg.graph().reachable(g, Direction::Backward);
    std::vector<Pose2> from_side, to_side;
    for (int v = 0; v < qg.graph().vertexCount(); ++v) {
      const auto vs = static_cast<std::size_t>(v);
      if (from[vs] && !to[vs]) from_side.push_back(qg.graph().vertex(v));
      if (to[vs] && !from[vs]) to_side.push_back(qg.graph().vertex(v));
    }
    const ComponentBridgeConfig bridge_config{.max_poses = config_.component_bridge_poses};
    const int limit = std::max(1, config_.start_goal_candidates / 4);
    for (const Pose2& q : componentBridgePoses(from_side, to_side, world_, bridge_config, bridge_rng)) {
      std::vector<int> ends{qg.addVertex(q)};
      for (const double length : {2.5, 5.0})
        for (const Gear gear : {Gear::Forward, Gear::Reverse}) {
          const Segment stroke{.start = q, .length_m = length, .curvature = 0.0, .gear = gear};
          if (world_.collides(stroke)) continue;
          const int e = qg.addVertex(stroke.end());
          qg.addMotion(ends.front(), e, Path({stroke}), Check::Known);
          qg.addMotion(e, ends.front(), Path({reversed(stroke)}), Check::Known);
          ends.push_back(e);
        }
      for (const int v : ends) {
        connectFrom(v, limit);
        connectTo(v, limit);
        const Pose2 at = qg.graph().vertex(v);
        for (Path& m : localMotions(start, at, rmin)) qg.addMotion(s, v, std::move(m), Check::Lazy);
        for (Path& m : localMotions(at, goal, rmin)) qg.addMotion(v, g, std::move(m), Check::Lazy);
      }
    }
  };
  // A tight end gets its escapes at once: searching the roadmap first would
  // only spend lazy iterations on connections that cannot fit.
  if (world_.clearance(start) < config_.tight_clearance_m) addStartEscapes();
  if (world_.clearance(goal) < config_.tight_clearance_m) addGoalEscapes();
  connect_ms = msSince(t_connect);

  auto t_search = Clock::now();
  double check_ms = 0.0;
  const MotionGraph::GearCosts gear_costs{.cusp = cuspCost(Gear::Forward, Gear::Reverse, w),
                                          .start_forward = endCost(Gear::Forward, w),
                                          .start_reverse = endCost(Gear::Reverse, w),
                                          .end_forward = endCost(Gear::Forward, w),
                                          .end_reverse = endCost(Gear::Reverse, w),
                                          .heuristic_per_m = costPerMetreLowerBound(w)};
  std::vector<double> cost_to_go;  // MotionGraph::costToGo of the graph with cost_to_go_edges edges
  int cost_to_go_edges = -1;
  SearchWork work;
  while (true) {
    if (deadline.passed()) {
      out.status = PlanStatus::BudgetExhausted;
      out.reason = (deadline.cancelled()
                        ? std::string("cancelled")
                        : "wall-clock safety stop of " + std::to_string(config_.time_budget_ms) + " ms reached") +
                   " after " + std::to_string(out.stats.lazy_iterations) + " lazy iterations";
      break;
    }
    if (out.stats.lazy_iterations >= config_.max_lazy_iterations) {
      out.status = PlanStatus::BudgetExhausted;
      out.reason = "work budget spent: " + std::to_string(config_.max_lazy_iterations) + " lazy iterations";
      break;
    }
    if (work.expansions >= config_.max_search_expansions) {
      out.status = PlanStatus::BudgetExhausted;
      out.reason = "work budget spent: " + std::to_string(work.expansions) + " search expansions in " +
                   std::to_string(out.stats.lazy_iterations) + " lazy iterations";
      break;
    }
    ++out.stats.lazy_iterations;
    // The heuristic again only when escapes or fans added edges (which can
    // make the old one too high); checks only raise costs or drop edges.
    if (qg.graph().edgeCount() != cost_to_go_edges) {
      cost_to_go = qg.graph().costToGo(g, gear_costs, &work);
      cost_to_go_edges = qg.graph().edgeCount();
    }
    auto route = qg.graph().shortestRoute(s, g, gear_costs, &cost_to_go, &work);
    if (!route) {
      if (!start_escapes || !goal_escapes) {
        const auto t_esc = Clock::now();
        if (!start_escapes) addStartEscapes();
        if (!goal_escapes) addGoalEscapes();
        connect_ms += msSince(t_esc);
        continue;
      }
      if (!fans_added) {
        const auto t_fan = Clock::now();
        addFans();
        connect_ms += msSince(t_fan);
        continue;
      }
      if (bridge_rounds < config_.component_bridge_rounds) {
        const auto t_bridge = Clock::now();
        addBridges();
        connect_ms += msSince(t_bridge);
        continue;
      }
      out.status = PlanStatus::NoPath;
      out.reason = "no collision-free route in the roadmap (" + std::to_string(out.stats.edges_rejected) +
                   " edges rejected by the full-footprint check)";
      break;
    }
    // Check the route's unchecked edges from both ends inwards (the
    // connections at start and goal are the likeliest to collide) up to the
    // first that collides: checking the rest too measured slower, since
    // long valid edges cost more to check than the next search.
    const auto t_check = Clock::now();
    bool changed = false;
    bool rejected = false;
    const auto& es = route->edges;
    for (std::size_t i = 0, lo = 0, hi = es.size(); i < es.size() && !rejected; ++i) {
      const int e = (i % 2 == 0) ? es[lo++] : es[--hi];
      if (qg.graph().edge(e).status != MotionGraph::EdgeStatus::Unknown) continue;
      ++out.stats.edges_checked;
      const Path m = qg.motion(e);
      if (world_.collides(m)) {
        qg.graph().markInvalid(e);
        ++out.stats.edges_rejected;
        rejected = changed = true;
      } else {
        const double exact = motionCost(m, w, cost) * qg.noiseFactor(e);
        changed = changed || exact > qg.graph().edge(e).cost + 1e-12;
        qg.graph().markValid(e, exact);
      }
    }
    check_ms += msSince(t_check);
    if (changed) continue;
    // Every edge is valid and costed exactly: this is the cheapest route.
    for (const int e : es) out.path.append(qg.motion(e));
    out.cost = pathCost(out.path, w, cost);
    out.status = PlanStatus::Solved;
    break;
  }
  out.stats.search_expansions = work.expansions;
  const double search_ms = msSince(t_search) - check_ms;
  out.timings.push_back({"connect", connect_ms});
  out.timings.push_back({"search", search_ms});
  out.timings.push_back({"check", check_ms});
  return out;
}

CprmOutcome planCprm(const CollisionWorld& world, const CprmConfig& config, const Pose2& start, const Pose2& goal,
                     const QueryEscapes& escapes, const CostWorld& cost, Deadline deadline,
                     const RoadmapRounds* rounds) {
  CprmOutcome total;
  long motions = 0;  // the work so far: directed motions of every roadmap built
  // A tight start or goal whose escape search found no way out: no denser
  // roadmap reaches it (a smaller collision margin may; the caller decides).
  auto tightDeadEnd = [&]() -> const char* {
    if (world.clearance(goal) < config.tight_clearance_m && escapes.fromGoal().empty()) return "goal";
    if (world.clearance(start) < config.tight_clearance_m && escapes.fromStart().empty()) return "start";
    return nullptr;
  };
  for (int round = 0;; ++round) {
    if (deadline.passed()) {  // a roadmap is the costly part: not one more once cancelled or past the safety stop
      total.status = PlanStatus::BudgetExhausted;
      total.reason = std::string(deadline.cancelled() ? "cancelled" : "wall-clock safety stop reached") +
                     " before roadmap " + std::to_string(round + 1);
      break;
    }
    const CprmConfig round_config = roadmapRoundConfig(config, round);
    bool built = true;
    std::shared_ptr<const CprmRoadmap> roadmap =
        rounds ? rounds->round(round, &built)
               : std::make_shared<const CprmRoadmap>(CprmRoadmap::build(world, round_config));
    if (built) {  // a shared roadmap's time is counted once, by the run that built it
      addTiming(total.timings, "control_roadmap", roadmap->control_ms);
      addTiming(total.timings, "approximate_roadmap", roadmap->build_ms - roadmap->control_ms);
    }
    const CprmPlanner planner(world, round_config, std::move(roadmap));
    CprmOutcome out = planner.query(start, goal, escapes, cost, deadline);
    for (const PhaseTiming& t : out.timings) addTiming(total.timings, t.phase, t.ms);
    const RoadmapStats before = total.stats;
    total.stats = out.stats;  // sizes are the last roadmap's, work counts add up
    total.stats.lazy_iterations += before.lazy_iterations;
    total.stats.search_expansions += before.search_expansions;
    total.stats.edges_checked += before.edges_checked;
    total.stats.edges_rejected += before.edges_rejected;
    total.stats.roadmaps = round + 1;
    total.status = out.status;
    total.reason = out.reason;
    total.path = std::move(out.path);
    total.cost = out.cost;
    motions += out.stats.edges;
    if (out.status != PlanStatus::NoPath) break;
    if (const char* end = tightDeadEnd()) {
      total.reason += std::string("; no way out of the tight ") + end + " found";
      if (config.min_stroke_m > 0.0) {
        std::ostringstream o;
        o << " with strokes of at least " << config.min_stroke_m << " m (--min-stroke-m)";
        total.reason += o.str();
      }
      break;
    }
    if (round + 1 >= std::max(1, config.roadmap_rounds) || motions >= config.roadmap_motion_budget) {
      // Not shown impossible: the work budget ran out first.
      total.status = PlanStatus::BudgetExhausted;
      total.reason = "work budget spent: " + std::to_string(round + 1) + " roadmaps (" + std::to_string(motions) +
                     " motions) hold no collision-free route (" + std::to_string(total.stats.edges_rejected) +
                     " edges rejected by the full-footprint check)";
      break;
    }
  }
  return total;
}

}  // namespace hypark
