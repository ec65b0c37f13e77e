#include "io/proto_convert.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include "io/input_error.h"
#include "plan/cost_model.h"

namespace hypark {

namespace {

/// Length of the valid UTF-8 sequence starting at s[i], or 0 if there is none
/// (overlong forms, surrogates and code points above U+10FFFF are invalid).
std::size_t utf8SequenceLength(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}

/// Name of the cost preset whose weights equal `w`, or "custom".
std::string objectiveName(const CostWeights& w) {
  for (const std::string& name : costPresetNames())
    if (costPreset(name) == w) return name;
  return "custom";
}

}  // namespace

std::string validUtf8(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8SequenceLength(s, i);
    if (n == 0) {
      out += "\xEF\xBF\xBD";  // U+FFFD REPLACEMENT CHARACTER
      ++i;
    } else {
      out.append(s, i, n);
      i += n;
    }
  }
  return out;
}

pb::Pose2 toProto(const Pose2& p) {
  pb::Pose2 m;
  m.set_x(p.x);
  m.set_y(p.y);
  m.set_theta(p.theta);
  return m;
}

Pose2 fromProto(const pb::Pose2& m) { return {m.x(), m.y(), m.theta()}; }

pb::Point2 toProto(const Point2& p) {
  pb::Point2 m;
  m.set_x(p.x);
  m.set_y(p.y);
  return m;
}

Point2 fromProto(const pb::Point2& m) { return {m.x(), m.y()}; }

pb::Gear toProto(Gear g) { return g == Gear::Forward ? pb::FORWARD : pb::REVERSE; }

Gear fromProto(pb::Gear g) {
  switch (g) {
    case pb::FORWARD:
      return Gear::Forward;
    case pb::REVERSE:
      return Gear::Reverse;
    default:
      throw InputError("segment gear must be FORWARD or REVERSE, got " + std::to_string(static_cast<int>(g)));
  }
}

pb::Segment toProto(const Segment& s) {
  pb::Segment m;
  *m.mutable_start() = toProto(s.start);
  m.set_length_m(s.length_m);
  m.set_curvature(s.curvature);
  m.set_gear(toProto(s.gear));
  return m;
}

Segment fromProto(const pb::Segment& m) {
  if (!std::isfinite(m.length_m()) || m.length_m() < 0.0)
    throw InputError("segment length_m must be a finite number >= 0, got " + std::to_string(m.length_m()));
  return Segment{
      .start = fromProto(m.start()), .length_m = m.length_m(), .curvature = m.curvature(), .gear = fromProto(m.gear())};
}

pb::Path toProto(const Path& p) {
  pb::Path m;
  for (const Segment& s : p.segments()) *m.add_segments() = toProto(s);
  return m;
}

Path fromProto(const pb::Path& m) {
  std::vector<Segment> segs;
  segs.reserve(static_cast<std::size_t>(m.segments_size()));
  for (int i = 0; i < m.segments_size(); ++i) {
    try {
      segs.push_back(fromProto(m.segments(i)));
    } catch (const InputError& e) {
      throw InputError("path segments[" + std::to_string(i) + "]: " + e.what());
    }
  }
  return Path(std::move(segs));
}

pb::Vehicle toProto(const CarModel& car) {
  pb::Vehicle m;
  m.set_wheelbase_m(car.wheelbase_m);
  m.set_front_overhang_m(car.front_overhang_m);
  m.set_rear_overhang_m(car.rear_overhang_m);
  m.set_width_m(car.width_m);
  m.set_max_steer_rad(car.max_steer_rad);
  return m;
}

CarModel fromProto(const pb::Vehicle& m) {
  return CarModel{.wheelbase_m = m.wheelbase_m(),
                  .front_overhang_m = m.front_overhang_m(),
                  .rear_overhang_m = m.rear_overhang_m(),
                  .width_m = m.width_m(),
                  .max_steer_rad = m.max_steer_rad()};
}

pb::Obstacle toProto(const Obstacle& o) {
  pb::Obstacle m;
  switch (o.kind) {
    case ObstacleKind::Polygon:
      m.set_kind(pb::Obstacle::POLYGON);
      break;
    case ObstacleKind::Wall:
      m.set_kind(pb::Obstacle::WALL);
      break;
    case ObstacleKind::Car:
      m.set_kind(pb::Obstacle::CAR);
      break;
  }
  m.set_id(validUtf8(o.id));
  for (const Point2& p : o.points) *m.add_points() = toProto(p);
  m.set_width_m(o.width_m);
  return m;
}

Obstacle fromProto(const pb::Obstacle& m) {
  Obstacle o;
  switch (m.kind()) {
    case pb::Obstacle::POLYGON:
      o.kind = ObstacleKind::Polygon;
      break;
    case pb::Obstacle::WALL:
      o.kind = ObstacleKind::Wall;
      break;
    case pb::Obstacle::CAR:
      o.kind = ObstacleKind::Car;
      break;
    default:
      throw InputError("obstacle kind must be POLYGON, WALL or CAR, got " + std::to_string(m.kind()));
  }
  o.id = m.id();
  o.points.reserve(static_cast<std::size_t>(m.points_size()));
  for (const pb::Point2& p : m.points()) o.points.push_back(fromProto(p));
  o.width_m = m.width_m();
  return o;
}

pb::Bounds toProto(const Bounds& b) {
  pb::Bounds m;
  m.set_min_x(b.min_x);
  m.set_min_y(b.min_y);
  m.set_max_x(b.max_x);
  m.set_max_y(b.max_y);
  return m;
}

Bounds fromProto(const pb::Bounds& m) { return {m.min_x(), m.min_y(), m.max_x(), m.max_y()}; }

pb::World toProto(const WorldSpec& w) {
  pb::World m;
  for (const Obstacle& o : w.obstacles) *m.add_obstacles() = toProto(o);
  *m.mutable_bounds() = toProto(w.bounds);
  return m;
}

WorldSpec fromProto(const pb::World& m) {
  WorldSpec w;
  w.obstacles.reserve(static_cast<std::size_t>(m.obstacles_size()));
  for (int i = 0; i < m.obstacles_size(); ++i) {
    try {
      w.obstacles.push_back(fromProto(m.obstacles(i)));
    } catch (const InputError& e) {
      throw InputError("world.obstacles[" + std::to_string(i) + "]: " + e.what());
    }
  }
  w.bounds = fromProto(m.bounds());
  return w;
}

pb::PlanRequest toProto(const PlanProblem& p) {
  pb::PlanRequest m;
  m.set_name(validUtf8(p.name));
  *m.mutable_vehicle() = toProto(p.car);
  *m.mutable_start() = toProto(p.start);
  *m.mutable_goal() = toProto(p.goal);
  *m.mutable_world() = toProto(p.world);
  return m;
}

PlanProblem fromProto(const pb::PlanRequest& m) {
  PlanProblem p;
  p.name = m.name();
  if (m.has_vehicle()) p.car = fromProto(m.vehicle());
  p.start = fromProto(m.start());
  p.goal = fromProto(m.goal());
  p.world = fromProto(m.world());
  return p;
}

pb::PathMetrics toProto(const PathMetrics& pm, double cost) {
  pb::PathMetrics m;
  m.set_length_m(pm.length_m);
  m.set_cusps(pm.cusps);
  m.set_reverse_length_m(pm.reverse_length_m);
  m.set_max_abs_curvature(pm.max_abs_curvature);
  m.set_smoothness(pm.smoothness);
  m.set_min_clearance_m(pm.min_clearance_m);
  m.set_cost(cost);
  return m;
}

PathMetrics fromProto(const pb::PathMetrics& m) {
  return PathMetrics{.length_m = m.length_m(),
                     .cusps = m.cusps(),
                     .reverse_length_m = m.reverse_length_m(),
                     .max_abs_curvature = m.max_abs_curvature(),
                     .smoothness = m.smoothness(),
                     .min_clearance_m = m.min_clearance_m()};
}

PlanStatus statusFromString(const std::string& s) {
  for (PlanStatus st : {PlanStatus::Solved, PlanStatus::StartInCollision, PlanStatus::GoalInCollision,
                        PlanStatus::NoPath, PlanStatus::BudgetExhausted})
    if (toString(st) == s) return st;
  throw InputError("unknown plan status '" + s +
                   "' (expected solved, start_in_collision, goal_in_collision, no_path or budget_exhausted)");
}

pb::PlanResult toProto(const PlanResult& r) {
  pb::PlanResult m;
  m.set_solved(r.solved());
  m.set_status(toString(r.status));
  m.set_reason(validUtf8(r.reason));
  *m.mutable_path() = toProto(r.path);
  *m.mutable_metrics() = toProto(r.metrics, r.cost);
  m.set_plan_ms(r.plan_ms);
  m.set_collision_margin_m(r.collision_margin_m);
  for (const PhaseTiming& t : r.timings) {
    pb::PhaseTiming* pt = m.add_timings();
    pt->set_phase(validUtf8(t.phase));
    pt->set_ms(t.ms);
  }
  m.set_roadmap_control_nodes(r.roadmap.control_nodes);
  m.set_roadmap_control_edges(r.roadmap.control_edges);
  m.set_roadmap_nodes(r.roadmap.nodes);
  m.set_roadmap_edges(r.roadmap.edges);
  m.set_lazy_iterations(r.roadmap.lazy_iterations);
  m.set_edges_checked(r.roadmap.edges_checked);
  m.set_edges_rejected(r.roadmap.edges_rejected);
  for (const Path& p : r.input_paths) *m.add_input_paths() = toProto(p);
  for (std::size_t i = 0; i < r.input_metrics.size(); ++i)
    *m.add_input_metrics() = toProto(r.input_metrics[i], i < r.input_costs.size() ? r.input_costs[i] : 0.0);
  return m;
}

PlanResult fromProto(const pb::PlanResult& m) {
  PlanResult r;
  // Older or hand-written records may carry only the flag.
  r.status = m.status().empty() ? (m.solved() ? PlanStatus::Solved : PlanStatus::NoPath) : statusFromString(m.status());
  r.reason = m.reason();
  r.path = fromProto(m.path());
  r.metrics = fromProto(m.metrics());
  r.cost = m.metrics().cost();
  r.plan_ms = m.plan_ms();
  r.collision_margin_m = m.collision_margin_m();
  for (const pb::PhaseTiming& t : m.timings()) r.timings.push_back({t.phase(), t.ms()});
  r.roadmap = RoadmapStats{.control_nodes = m.roadmap_control_nodes(),
                           .control_edges = m.roadmap_control_edges(),
                           .nodes = m.roadmap_nodes(),
                           .edges = m.roadmap_edges(),
                           .lazy_iterations = m.lazy_iterations(),
                           .edges_checked = m.edges_checked(),
                           .edges_rejected = m.edges_rejected()};
  for (int i = 0; i < m.input_paths_size(); ++i) {
    try {
      r.input_paths.push_back(fromProto(m.input_paths(i)));
    } catch (const InputError& e) {
      throw InputError("input_paths[" + std::to_string(i) + "]: " + e.what());
    }
  }
  for (const pb::PathMetrics& pm : m.input_metrics()) {
    r.input_metrics.push_back(fromProto(pm));
    r.input_costs.push_back(pm.cost());
  }
  return r;
}

pb::PlannerConfig toProto(const HybridConfig& c) {
  pb::PlannerConfig m;
  const CprmConfig& p = c.cprm;
  m.set_seed(p.seed);
  m.set_time_budget_ms(p.time_budget_ms);
  m.set_control_nodes(p.max_control_nodes);
  m.set_connect_radius_m(p.connect_radius_m);
  m.set_k(c.k);
  m.set_objective(objectiveName(p.weights));
  m.set_w_length(p.weights.length_per_m);
  m.set_w_cusp(p.weights.cusp);
  m.set_w_reverse(p.weights.reverse_per_m);
  m.set_w_smooth(p.weights.smooth_per_inv_m);
  m.set_w_clearance(p.weights.clearance_per_m);
  m.set_safe_distance_m(p.weights.safe_distance_m);
  m.set_control_nodes_per_100m2(p.control_nodes_per_100m2);
  m.set_max_neighbours(p.max_neighbours);
  m.set_start_goal_radius_m(p.start_goal_radius_m);
  m.set_start_goal_candidates(p.start_goal_candidates);
  m.set_collision_margin_m(p.collision_margin_m);
  m.set_escape_depth(p.escape_depth);
  m.set_tight_clearance_m(p.tight_clearance_m);
  m.set_roadmap_rounds(p.roadmap_rounds);
  m.set_tight_margin_m(p.tight_margin_m);
  m.set_threads(c.threads);
  m.set_state_spacing_m(c.state_spacing_m);
  m.set_crossover_radius_m(c.crossover_radius_m);
  m.set_crossovers_per_path(c.crossovers_per_path);
  m.set_hybrid_rounds(c.hybrid_rounds);
  return m;
}

pb::PlannerConfig toProto(const CprmConfig& c) { return toProto(HybridConfig{.k = 1, .threads = 1, .cprm = c}); }

HybridConfig fromProto(const pb::PlannerConfig& m) {
  HybridConfig c;
  c.k = m.k();
  c.threads = m.threads();
  c.state_spacing_m = m.state_spacing_m();
  c.crossover_radius_m = m.crossover_radius_m();
  c.crossovers_per_path = m.crossovers_per_path();
  c.hybrid_rounds = m.hybrid_rounds();
  CprmConfig& p = c.cprm;
  p.seed = m.seed();
  p.time_budget_ms = m.time_budget_ms();
  p.control_nodes_per_100m2 = m.control_nodes_per_100m2();
  p.max_control_nodes = m.control_nodes();
  p.connect_radius_m = m.connect_radius_m();
  p.max_neighbours = m.max_neighbours();
  p.start_goal_radius_m = m.start_goal_radius_m();
  p.start_goal_candidates = m.start_goal_candidates();
  p.collision_margin_m = m.collision_margin_m();
  p.escape_depth = m.escape_depth();
  p.tight_clearance_m = m.tight_clearance_m();
  p.roadmap_rounds = m.roadmap_rounds();
  p.tight_margin_m = m.tight_margin_m();
  p.weights = CostWeights{.length_per_m = m.w_length(),
                          .cusp = m.w_cusp(),
                          .reverse_per_m = m.w_reverse(),
                          .smooth_per_inv_m = m.w_smooth(),
                          .clearance_per_m = m.w_clearance(),
                          .safe_distance_m = m.safe_distance_m()};
  return c;
}

}  // namespace hypark
