#include "io/proto_convert.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "io/input_error.h"
#include "plan/cost_model.h"
#include "scenario/planner_setting_fields.h"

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

/// Name of the cost preset whose weights equal `w`, or "custom". The speed
/// model is the run's (a SUMO run caps the ego's bumper at its vType's
/// maxSpeed), not part of the preset.
std::string objectiveName(const CostWeights& w) {
  for (const std::string& name : costPresetNames()) {
    CostWeights preset = costPreset(name);
    preset.limits = w.limits;
    if (preset == w) return name;
  }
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

pb::LaneStrip toProto(const LaneStrip& l) {
  pb::LaneStrip m;
  m.set_id(validUtf8(l.id));
  for (const Point2& p : l.centreline) *m.add_centreline() = toProto(p);
  m.set_half_width_m(l.half_width_m);
  return m;
}

LaneStrip fromProto(const pb::LaneStrip& m) {
  LaneStrip l;
  l.id = m.id();
  for (const pb::Point2& p : m.centreline()) l.centreline.push_back(fromProto(p));
  l.half_width_m = m.half_width_m();
  return l;
}

pb::PlanRequest toProto(const PlanProblem& p) {
  pb::PlanRequest m;
  m.set_name(validUtf8(p.name));
  *m.mutable_vehicle() = toProto(p.car);
  *m.mutable_start() = toProto(p.start);
  *m.mutable_goal() = toProto(p.goal);
  *m.mutable_world() = toProto(p.world);
  for (const LaneStrip& l : p.live_lanes) *m.add_live_lanes() = toProto(l);
  for (const Obstacle& o : p.lazy_obstacles) *m.add_lazy_obstacles() = toProto(o);
  return m;
}

PlanProblem fromProto(const pb::PlanRequest& m) {
  PlanProblem p;
  p.name = m.name();
  if (m.has_vehicle()) p.car = fromProto(m.vehicle());
  p.start = fromProto(m.start());
  p.goal = fromProto(m.goal());
  p.world = fromProto(m.world());
  for (const pb::LaneStrip& l : m.live_lanes()) p.live_lanes.push_back(fromProto(l));
  for (const pb::Obstacle& o : m.lazy_obstacles()) p.lazy_obstacles.push_back(fromProto(o));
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
  m.set_min_stroke_m(pm.min_stroke_m);
  m.set_duration_s(pm.duration_s);
  m.set_live_lane_intrusion_m(pm.live_lane_intrusion_m);
  return m;
}

PathMetrics fromProto(const pb::PathMetrics& m) {
  return PathMetrics{.length_m = m.length_m(),
                     .cusps = m.cusps(),
                     .reverse_length_m = m.reverse_length_m(),
                     .max_abs_curvature = m.max_abs_curvature(),
                     .smoothness = m.smoothness(),
                     .min_clearance_m = m.min_clearance_m(),
                     .min_stroke_m = m.min_stroke_m(),
                     .duration_s = m.duration_s(),
                     .live_lane_intrusion_m = m.live_lane_intrusion_m()};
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
  m.set_w_time(p.weights.time_per_s);
  m.set_time_forward_speed_mps(p.weights.limits.forward_speed_mps);
  m.set_time_reverse_speed_mps(p.weights.limits.reverse_speed_mps);
  m.set_time_accel_mps2(p.weights.limits.accel_mps2);
  m.set_time_cusp_dwell_s(p.weights.limits.cusp_dwell_s);
  if (std::isfinite(p.weights.limits.tracked_speed_mps)) {
    m.set_time_tracked_point_m(p.weights.limits.tracked_point_m);
    m.set_time_tracked_speed_mps(p.weights.limits.tracked_speed_mps);
  }
  m.set_min_stroke_m(p.min_stroke_m);
  m.set_roadmap_motion_budget(p.roadmap_motion_budget);
  m.set_max_lazy_iterations(p.max_lazy_iterations);
  m.set_max_search_expansions(p.max_search_expansions);
  m.set_component_bridge_rounds(p.component_bridge_rounds);
  m.set_component_bridge_poses(p.component_bridge_poses);
  m.set_w_live_lane(p.weights.live_lane_per_m);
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
  p.weights = CostWeights{.time_per_s = m.w_time(),
                          .length_per_m = m.w_length(),
                          .cusp = m.w_cusp(),
                          .reverse_per_m = m.w_reverse(),
                          .smooth_per_inv_m = m.w_smooth(),
                          .clearance_per_m = m.w_clearance(),
                          .safe_distance_m = m.safe_distance_m(),
                          .live_lane_per_m = m.w_live_lane()};
  if (m.time_forward_speed_mps() != 0.0)  // a log from before the time term keeps the default model
    p.weights.limits = TrajectoryLimits{.forward_speed_mps = m.time_forward_speed_mps(),
                                        .reverse_speed_mps = m.time_reverse_speed_mps(),
                                        .accel_mps2 = m.time_accel_mps2(),
                                        .cusp_dwell_s = m.time_cusp_dwell_s()};
  if (m.time_tracked_speed_mps() > 0.0) {
    p.weights.limits.tracked_point_m = m.time_tracked_point_m();
    p.weights.limits.tracked_speed_mps = m.time_tracked_speed_mps();
  }
  p.min_stroke_m = m.min_stroke_m();
  if (m.roadmap_motion_budget() > 0) p.roadmap_motion_budget = m.roadmap_motion_budget();
  if (m.max_lazy_iterations() > 0) p.max_lazy_iterations = m.max_lazy_iterations();
  if (m.max_search_expansions() > 0) p.max_search_expansions = m.max_search_expansions();
  p.component_bridge_rounds = m.component_bridge_rounds();
  p.component_bridge_poses = m.component_bridge_poses();
  return c;
}

namespace {

/// The field of message PlannerSettings that `field` of the settings table
/// names; a missing field or one of another type is a bug in the table
/// (planner_setting_fields.h), caught by its test.
template <typename T>
const google::protobuf::FieldDescriptor* protoField(const PlannerSettingField<T>& field) {
  using Cpp = google::protobuf::FieldDescriptor::CppType;
  const google::protobuf::FieldDescriptor* d =
      pb::PlannerSettings::descriptor()->FindFieldByName(std::string(field.name));
  const Cpp want = std::is_same_v<T, int>      ? Cpp::CPPTYPE_INT32
                   : std::is_same_v<T, double> ? Cpp::CPPTYPE_DOUBLE
                                               : Cpp::CPPTYPE_STRING;
  if (!d || d->cpp_type() != want || !d->has_presence())
    throw std::logic_error("proto message PlannerSettings has no optional field \"" + std::string(field.name) +
                           "\" of the planner setting's type");
  return d;
}

}  // namespace

PlannerSettings fromProto(const pb::PlannerSettings& p) {
  PlannerSettings s;
  const google::protobuf::Reflection& r = *p.GetReflection();
  forEachPlannerSetting([&]<typename T>(const PlannerSettingField<T>& field) {
    const google::protobuf::FieldDescriptor* d = protoField(field);
    if (!r.HasField(p, d)) return;
    if constexpr (std::is_same_v<T, int>)
      s.*field.member = r.GetInt32(p, d);
    else if constexpr (std::is_same_v<T, double>)
      s.*field.member = r.GetDouble(p, d);
    else
      s.*field.member = r.GetString(p, d);
  });
  return s;
}

ScenarioSpec fromProto(const pb::Scenario& m) {
  ScenarioSpec s;
  s.name = m.name();
  s.sumocfg = m.sumocfg();
  s.ego = m.ego();
  switch (m.goal_case()) {
    case pb::Scenario::kParkIn:
      s.goal = ParkInGoal{m.park_in().parking_area(), m.park_in().space_index()};
      break;
    case pb::Scenario::kGoalPose:
      s.goal = GoalPose{m.goal_pose().x(), m.goal_pose().y(), m.goal_pose().angle_deg()};
      break;
    case pb::Scenario::kExitTo:
      s.goal = ExitToLane{m.exit_to().lane(), m.exit_to().pos_m()};
      break;
    case pb::Scenario::GOAL_NOT_SET:
      break;
  }
  if (m.has_take_over_at_s()) s.take_over_at_s = m.take_over_at_s();
  if (m.has_seed()) s.seed = m.seed();
  s.planner = fromProto(m.planner());
  const pb::ExecutionSettings& e = m.execution();
  ExecutionSettings& x = s.execution;
  if (e.has_forward_speed_mps()) x.limits.forward_speed_mps = e.forward_speed_mps();
  if (e.has_reverse_speed_mps()) x.limits.reverse_speed_mps = e.reverse_speed_mps();
  if (e.has_accel_mps2()) x.limits.accel_mps2 = e.accel_mps2();
  if (e.has_cusp_dwell_s()) x.limits.cusp_dwell_s = e.cusp_dwell_s();
  if (e.has_yield_horizon_s()) x.yield_horizon_s = e.yield_horizon_s();
  if (e.has_yield_margin_m()) x.yield_margin_m = e.yield_margin_m();
  if (e.has_replan_after_s()) x.replan_after_s = e.replan_after_s();
  if (e.has_max_replans()) x.max_replans = e.max_replans();
  if (e.has_max_maneuver_s()) x.max_maneuver_s = e.max_maneuver_s();
  if (e.has_settle_s()) x.settle_s = e.settle_s();
  if (e.has_parked_wait_s()) x.parked_wait_s = e.parked_wait_s();
  if (e.has_gap_time_margin_s()) x.gap_time_margin_s = e.gap_time_margin_s();
  if (e.has_prediction_speed_share()) x.prediction_speed_share = e.prediction_speed_share();
  if (e.has_prediction_accel_mps2()) x.prediction_accel_mps2 = e.prediction_accel_mps2();
  if (e.has_force_gap_after_s()) x.force_gap_after_s = e.force_gap_after_s();
  s.ignore_polygon_types.assign(m.ignore_polygon_types().begin(), m.ignore_polygon_types().end());
  for (const pb::Point2& q : m.boundary()) s.boundary.push_back({q.x(), q.y()});
  s.sumo_args.assign(m.sumo_args().begin(), m.sumo_args().end());
  s.managed_parking_areas.assign(m.managed_parking_areas().begin(), m.managed_parking_areas().end());
  if (m.has_take_over_distance_m()) s.take_over_distance_m = m.take_over_distance_m();
  return s;
}

pb::PlannerSettings toProto(const PlannerSettings& s) {
  pb::PlannerSettings p;
  const google::protobuf::Reflection& r = *p.GetReflection();
  forEachPlannerSetting([&]<typename T>(const PlannerSettingField<T>& field) {
    const google::protobuf::FieldDescriptor* d = protoField(field);
    const std::optional<T>& v = s.*field.member;
    if (!v) return;
    if constexpr (std::is_same_v<T, int>)
      r.SetInt32(&p, d, *v);
    else if constexpr (std::is_same_v<T, double>)
      r.SetDouble(&p, d, *v);
    else
      r.SetString(&p, d, *v);
  });
  return p;
}

pb::Scenario toProto(const ScenarioSpec& s) {
  pb::Scenario m;
  m.set_name(s.name);
  m.set_sumocfg(s.sumocfg);
  m.set_ego(s.ego);
  if (const auto* g = std::get_if<ParkInGoal>(&s.goal)) {
    m.mutable_park_in()->set_parking_area(g->parking_area);
    m.mutable_park_in()->set_space_index(g->space_index);
  } else if (const auto* g = std::get_if<GoalPose>(&s.goal)) {
    m.mutable_goal_pose()->set_x(g->x);
    m.mutable_goal_pose()->set_y(g->y);
    m.mutable_goal_pose()->set_angle_deg(g->angle_deg);
  } else if (const auto* g = std::get_if<ExitToLane>(&s.goal)) {
    m.mutable_exit_to()->set_lane(g->lane);
    m.mutable_exit_to()->set_pos_m(g->pos_m);
  }
  if (s.take_over_at_s) m.set_take_over_at_s(*s.take_over_at_s);
  m.set_seed(s.seed);
  *m.mutable_planner() = toProto(s.planner);
  // The execution settings are written in full so a log states what was used.
  const ExecutionSettings& x = s.execution;
  pb::ExecutionSettings* e = m.mutable_execution();
  e->set_forward_speed_mps(x.limits.forward_speed_mps);
  e->set_reverse_speed_mps(x.limits.reverse_speed_mps);
  e->set_accel_mps2(x.limits.accel_mps2);
  e->set_cusp_dwell_s(x.limits.cusp_dwell_s);
  e->set_yield_horizon_s(x.yield_horizon_s);
  e->set_yield_margin_m(x.yield_margin_m);
  e->set_replan_after_s(x.replan_after_s);
  e->set_max_replans(x.max_replans);
  e->set_max_maneuver_s(x.max_maneuver_s);
  e->set_settle_s(x.settle_s);
  e->set_parked_wait_s(x.parked_wait_s);
  e->set_gap_time_margin_s(x.gap_time_margin_s);
  e->set_prediction_speed_share(x.prediction_speed_share);
  e->set_prediction_accel_mps2(x.prediction_accel_mps2);
  e->set_force_gap_after_s(x.force_gap_after_s);
  for (const std::string& t : s.ignore_polygon_types) m.add_ignore_polygon_types(t);
  for (const Point2& q : s.boundary) {
    pb::Point2* o = m.add_boundary();
    o->set_x(q.x);
    o->set_y(q.y);
  }
  for (const std::string& a : s.sumo_args) m.add_sumo_args(a);
  for (const std::string& a : s.managed_parking_areas) m.add_managed_parking_areas(a);
  if (s.managesLot()) m.set_take_over_distance_m(s.take_over_distance_m);
  return m;
}

pb::SumoPose toProto(const SumoPose& p) {
  pb::SumoPose m;
  m.set_x(p.x);
  m.set_y(p.y);
  m.set_angle_deg(p.angle_deg);
  return m;
}

SumoPose fromProto(const pb::SumoPose& m) { return {m.x(), m.y(), m.angle_deg()}; }

pb::TakeOver toProto(const TakeOver& t) {
  pb::TakeOver m;
  m.set_t_s(t.t_s);
  *m.mutable_vehicle() = toProto(t.car);
  *m.mutable_start() = toProto(t.start);
  *m.mutable_start_sumo() = toProto(t.start_sumo);
  m.set_speed_mps(t.speed_mps);
  m.set_was_parked(t.was_parked);
  *m.mutable_goal() = toProto(t.goal);
  *m.mutable_goal_sumo() = toProto(t.goal_sumo);
  m.set_goal_description(validUtf8(t.goal_description));
  return m;
}

TakeOver fromProto(const pb::TakeOver& m) {
  return {m.t_s(),        fromProto(m.vehicle()), fromProto(m.start()),     fromProto(m.start_sumo()), m.speed_mps(),
          m.was_parked(), fromProto(m.goal()),    fromProto(m.goal_sumo()), m.goal_description()};
}

pb::Trajectory toProto(const Trajectory& t, double t_s) {
  pb::Trajectory m;
  m.set_t_s(t_s);
  for (const TrajectoryPoint& p : t.points) {
    pb::TrajectoryPoint* q = m.add_points();
    q->set_t_s(p.t_s);
    *q->mutable_pose() = toProto(p.pose);
    q->set_speed_mps(p.speed_mps);
    q->set_gear(toProto(p.gear));
    q->set_s_m(p.s_m);
  }
  return m;
}

Trajectory fromProto(const pb::Trajectory& m) {
  Trajectory t;
  for (const pb::TrajectoryPoint& q : m.points())
    t.points.push_back({q.t_s(), fromProto(q.pose()), q.speed_mps(), fromProto(q.gear()), q.s_m()});
  return t;
}

pb::Step toProto(const RunStep& s) {
  pb::Step m;
  m.set_t_s(s.t_s);
  *m.mutable_commanded() = toProto(s.commanded);
  *m.mutable_reported() = toProto(s.reported);
  *m.mutable_commanded_sumo() = toProto(s.commanded_sumo);
  *m.mutable_reported_sumo() = toProto(s.reported_sumo);
  m.set_speed_mps(s.speed_mps);
  m.set_gear(toProto(s.gear));
  m.set_holding(s.holding);
  for (const NearbyVehicle& v : s.nearby) {
    pb::NearbyVehicle* n = m.add_nearby();
    n->set_id(validUtf8(v.id));
    for (const Point2& p : v.footprint) *n->add_footprint() = toProto(p);
    n->set_speed_mps(v.speed_mps);
  }
  for (const std::string& e : s.events) m.add_events(validUtf8(e));
  m.set_sumo_length_m(s.sumo_length_m);
  m.set_sumo_driven(s.sumo_driven);
  m.set_arrived(s.arrived);
  return m;
}

RunStep fromProto(const pb::Step& m) {
  RunStep s;
  s.t_s = m.t_s();
  s.commanded = fromProto(m.commanded());
  s.reported = fromProto(m.reported());
  s.commanded_sumo = fromProto(m.commanded_sumo());
  s.reported_sumo = fromProto(m.reported_sumo());
  s.speed_mps = m.speed_mps();
  s.gear = m.gear() == pb::GEAR_UNSPECIFIED ? Gear::Forward : fromProto(m.gear());
  s.holding = m.holding();
  for (const pb::NearbyVehicle& n : m.nearby()) {
    if (n.footprint_size() != 4) throw InputError("step nearby vehicle \"" + n.id() + "\" footprint needs 4 points");
    NearbyVehicle v{n.id(), {}, n.speed_mps()};
    for (int i = 0; i < 4; ++i) v.footprint[static_cast<std::size_t>(i)] = fromProto(n.footprint(i));
    s.nearby.push_back(std::move(v));
  }
  s.events.assign(m.events().begin(), m.events().end());
  s.sumo_length_m = m.sumo_length_m();
  s.sumo_driven = m.sumo_driven();
  s.arrived = m.arrived();
  return s;
}

pb::Outcome toProto(const RunOutcome& o) {
  pb::Outcome m;
  m.set_status(toString(o.status));
  m.set_reason(validUtf8(o.reason));
  m.set_goal_kind(o.goal_kind);
  m.set_take_over_s(o.take_over_s);
  m.set_plan_ms(o.plan_ms);
  m.set_length_m(o.length_m);
  m.set_cusps(o.cusps);
  m.set_maneuver_s(o.maneuver_s);
  m.set_final_pos_err_m(o.final_pos_err_m);
  m.set_final_heading_err_deg(o.final_heading_err_deg);
  m.set_min_clearance_m(o.min_clearance_m);
  m.set_collisions_hypark(o.collisions_hypark);
  m.set_collisions_sumo(o.collisions_sumo);
  m.set_yield_s(o.yield_s);
  m.set_replans(o.replans);
  m.set_lane_blocked_s(o.lane_blocked_s);
  m.set_steps(o.steps);
  m.set_max_command_err_m(o.max_command_err_m);
  m.set_duration_s(o.duration_s);
  m.set_traffic_delay_s(o.traffic_delay_s);
  m.set_vehicles_delayed(o.vehicles_delayed);
  m.set_max_queue(o.max_queue);
  m.set_live_lane_intrusion_m(o.live_lane_intrusion_m);
  m.set_live_lane_s(o.live_lane_s);
  m.set_longest_live_lane_s(o.longest_live_lane_s);
  return m;
}

RunOutcome fromProto(const pb::Outcome& m) {
  RunOutcome o;
  const std::optional<RunStatus> status = runStatusFromString(m.status());
  if (!status) throw InputError("outcome status \"" + m.status() + "\" is unknown");
  o.status = *status;
  o.reason = m.reason();
  o.goal_kind = m.goal_kind();
  o.take_over_s = m.take_over_s();
  o.plan_ms = m.plan_ms();
  o.length_m = m.length_m();
  o.cusps = m.cusps();
  o.maneuver_s = m.maneuver_s();
  o.final_pos_err_m = m.final_pos_err_m();
  o.final_heading_err_deg = m.final_heading_err_deg();
  o.min_clearance_m = m.min_clearance_m();
  o.collisions_hypark = m.collisions_hypark();
  o.collisions_sumo = m.collisions_sumo();
  o.yield_s = m.yield_s();
  o.replans = m.replans();
  o.lane_blocked_s = m.lane_blocked_s();
  o.steps = m.steps();
  o.max_command_err_m = m.max_command_err_m();
  o.duration_s = m.duration_s();
  o.traffic_delay_s = m.traffic_delay_s();
  o.vehicles_delayed = m.vehicles_delayed();
  o.max_queue = m.max_queue();
  o.live_lane_intrusion_m = m.live_lane_intrusion_m();
  o.live_lane_s = m.live_lane_s();
  o.longest_live_lane_s = m.longest_live_lane_s();
  return o;
}

}  // namespace hypark
