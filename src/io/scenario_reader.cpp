#include "io/scenario_reader.h"

#include <google/protobuf/text_format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "io/input_error.h"
#include "io/problem_reader.h"
#include "io/text_format_errors.h"
#include "plan/cost_model.h"
#include "proto/hypark.pb.h"

namespace hypark {

namespace {

template <typename T, typename P>
void copyIf(std::optional<T>& to, bool has, const P& value) {
  if (has) to = static_cast<T>(value);
}

ScenarioSpec fromProto(const pb::Scenario& m) {
  ScenarioSpec s;
  s.name = m.name();
  s.sumocfg = m.sumocfg();
  s.ego = m.ego();
  switch (m.goal_case()) {
    case pb::Scenario::kParkIn: s.goal = ParkInGoal{m.park_in().parking_area(), m.park_in().space_index()}; break;
    case pb::Scenario::kGoalPose:
      s.goal = GoalPose{m.goal_pose().x(), m.goal_pose().y(), m.goal_pose().angle_deg()};
      break;
    case pb::Scenario::kExitTo: s.goal = ExitToLane{m.exit_to().lane(), m.exit_to().pos_m()}; break;
    case pb::Scenario::GOAL_NOT_SET: break;
  }
  if (m.has_take_over_at_s()) s.take_over_at_s = m.take_over_at_s();
  if (m.has_seed()) s.seed = m.seed();
  const pb::PlannerSettings& p = m.planner();
  copyIf(s.planner.k, p.has_k(), p.k());
  copyIf(s.planner.objective, p.has_objective(), p.objective());
  copyIf(s.planner.time_budget_ms, p.has_time_budget_ms(), p.time_budget_ms());
  copyIf(s.planner.threads, p.has_threads(), p.threads());
  copyIf(s.planner.w_length, p.has_w_length(), p.w_length());
  copyIf(s.planner.w_cusp, p.has_w_cusp(), p.w_cusp());
  copyIf(s.planner.w_reverse, p.has_w_reverse(), p.w_reverse());
  copyIf(s.planner.w_smooth, p.has_w_smooth(), p.w_smooth());
  copyIf(s.planner.w_clearance, p.has_w_clearance(), p.w_clearance());
  copyIf(s.planner.safe_distance_m, p.has_safe_distance_m(), p.safe_distance_m());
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
  s.ignore_polygon_types.assign(m.ignore_polygon_types().begin(), m.ignore_polygon_types().end());
  for (const pb::Point2& q : m.boundary()) s.boundary.push_back({q.x(), q.y()});
  s.sumo_args.assign(m.sumo_args().begin(), m.sumo_args().end());
  return s;
}

template <typename T, typename Set>
void setIf(const std::optional<T>& v, Set set) {
  if (v) set(*v);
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
  pb::PlannerSettings* p = m.mutable_planner();
  setIf(s.planner.k, [&](int v) { p->set_k(v); });
  setIf(s.planner.objective, [&](const std::string& v) { p->set_objective(v); });
  setIf(s.planner.time_budget_ms, [&](double v) { p->set_time_budget_ms(v); });
  setIf(s.planner.threads, [&](int v) { p->set_threads(v); });
  setIf(s.planner.w_length, [&](double v) { p->set_w_length(v); });
  setIf(s.planner.w_cusp, [&](double v) { p->set_w_cusp(v); });
  setIf(s.planner.w_reverse, [&](double v) { p->set_w_reverse(v); });
  setIf(s.planner.w_smooth, [&](double v) { p->set_w_smooth(v); });
  setIf(s.planner.w_clearance, [&](double v) { p->set_w_clearance(v); });
  setIf(s.planner.safe_distance_m, [&](double v) { p->set_safe_distance_m(v); });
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
  for (const std::string& t : s.ignore_polygon_types) m.add_ignore_polygon_types(t);
  for (const Point2& q : s.boundary) {
    pb::Point2* o = m.add_boundary();
    o->set_x(q.x);
    o->set_y(q.y);
  }
  for (const std::string& a : s.sumo_args) m.add_sumo_args(a);
  return m;
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

}  // namespace

void validateScenario(const ScenarioSpec& s, const std::string& source) {
  auto fail = [&source](const std::string& what) { return InputError(source + ": " + what); };
  if (s.sumocfg.empty()) throw fail("sumocfg is missing (the SUMO configuration file)");
  if (s.ego.empty()) throw fail("ego is missing (the id of the vehicle hypark drives)");
  auto finite = [&](double v, const std::string& field) {
    if (!std::isfinite(v)) throw fail(field + " " + num(v) + " is not finite");
  };
  auto positive = [&](double v, const std::string& field) {
    finite(v, field);
    if (v <= 0.0) throw fail(field + " must be > 0, got " + num(v));
  };
  auto nonNegative = [&](double v, const std::string& field) {
    finite(v, field);
    if (v < 0.0) throw fail(field + " must be >= 0, got " + num(v));
  };
  switch (s.goal.index()) {
    case 0: throw fail("no goal: give park_in, goal_pose or exit_to");
    case 1: {
      const auto& g = std::get<ParkInGoal>(s.goal);
      if (g.parking_area.empty()) throw fail("park_in.parking_area is empty");
      if (g.space_index < -1)
        throw fail("park_in.space_index must be >= 0 (or -1: the first free lot), got " + std::to_string(g.space_index));
      break;
    }
    case 2: {
      const auto& g = std::get<GoalPose>(s.goal);
      finite(g.x, "goal_pose.x");
      finite(g.y, "goal_pose.y");
      finite(g.angle_deg, "goal_pose.angle_deg");
      break;
    }
    case 3: {
      const auto& g = std::get<ExitToLane>(s.goal);
      if (g.lane.empty()) throw fail("exit_to.lane is empty");
      nonNegative(g.pos_m, "exit_to.pos_m");
      break;
    }
  }
  if (s.take_over_at_s) nonNegative(*s.take_over_at_s, "take_over_at_s");
  const PlannerSettings& p = s.planner;
  if (p.k && (*p.k < 1 || *p.k > 64)) throw fail("planner.k must be in 1..64, got " + std::to_string(*p.k));
  if (p.threads && (*p.threads < 1 || *p.threads > 64))
    throw fail("planner.threads must be in 1..64, got " + std::to_string(*p.threads));
  if (p.time_budget_ms) positive(*p.time_budget_ms, "planner.time_budget_ms");
  if (p.objective) {
    const auto names = costPresetNames();
    if (std::find(names.begin(), names.end(), *p.objective) == names.end())
      throw fail("planner.objective \"" + *p.objective + "\" is not one of shortest, fewest-reversals, smooth, safe");
  }
  for (const auto& [v, field] : {std::pair{p.w_length, "planner.w_length"}, {p.w_cusp, "planner.w_cusp"},
                                 {p.w_reverse, "planner.w_reverse"}, {p.w_smooth, "planner.w_smooth"},
                                 {p.w_clearance, "planner.w_clearance"}, {p.safe_distance_m, "planner.safe_distance_m"}})
    if (v) nonNegative(*v, field);
  const ExecutionSettings& x = s.execution;
  positive(x.limits.forward_speed_mps, "execution.forward_speed_mps");
  positive(x.limits.reverse_speed_mps, "execution.reverse_speed_mps");
  positive(x.limits.accel_mps2, "execution.accel_mps2");
  nonNegative(x.limits.cusp_dwell_s, "execution.cusp_dwell_s");
  positive(x.yield_horizon_s, "execution.yield_horizon_s");
  nonNegative(x.yield_margin_m, "execution.yield_margin_m");
  positive(x.replan_after_s, "execution.replan_after_s");
  if (x.max_replans < 0) throw fail("execution.max_replans must be >= 0, got " + std::to_string(x.max_replans));
  positive(x.max_maneuver_s, "execution.max_maneuver_s");
  nonNegative(x.settle_s, "execution.settle_s");
  nonNegative(x.parked_wait_s, "execution.parked_wait_s");
  if (!s.boundary.empty())
    if (const std::string d = polygonDefect(s.boundary); !d.empty()) throw fail("boundary " + d);
}

ScenarioSpec readScenarioFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::string file = path;
  std::error_code ec;
  if (fs::is_directory(path, ec)) file = (fs::path(path) / "scenario.pbtxt").string();
  const std::string text = readInputFile(file, "scenario file");
  pb::Scenario msg;
  FirstErrorCollector errors;
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(text, &msg))
    throw InputError(file + ":" + (errors.message().empty() ? std::string("1:1: cannot parse") : errors.message()));
  ScenarioSpec spec = fromProto(msg);
  const fs::path folder = fs::path(file).parent_path();
  if (!spec.sumocfg.empty() && fs::path(spec.sumocfg).is_relative())
    spec.sumocfg = (folder.empty() ? fs::path(spec.sumocfg) : folder / spec.sumocfg).lexically_normal().string();
  if (spec.name.empty()) {
    const fs::path abs = fs::absolute(folder.empty() ? fs::path(".") : folder, ec).lexically_normal();
    spec.name = abs.has_filename() ? abs.filename().string() : abs.parent_path().filename().string();
  }
  validateScenario(spec, file);
  return spec;
}

std::string scenarioText(const ScenarioSpec& spec) {
  std::string text;
  google::protobuf::TextFormat::Printer printer;
  printer.PrintToString(toProto(spec), &text);
  return text;
}

}  // namespace hypark
