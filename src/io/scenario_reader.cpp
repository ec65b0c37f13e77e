#include "io/scenario_reader.h"

#include <google/protobuf/text_format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/number_format.h"
#include "core/polygon.h"
#include "io/input_error.h"
#include "io/input_file.h"
#include "io/problem_reader.h"
#include "io/proto_convert.h"
#include "io/text_format_errors.h"
#include "proto/hypark.pb.h"
#include "scenario/planner_setting_fields.h"

namespace hypark {

void validateScenario(const ScenarioSpec& s, const std::string& source) {
  auto fail = [&source](const std::string& what) { return InputError(source + ": " + what); };
  if (s.sumocfg.empty()) throw fail("sumocfg is missing (the SUMO configuration file)");
  if (s.managesLot()) {
    // Whole-lot mode drives every vehicle parking there: one ego would be a second meaning.
    if (!s.ego.empty())
      throw fail("ego \"" + s.ego +
                 "\" and managed_parking_areas are given: give one (one ego, or every car of the lot)");
    if (s.goal.index() != 0)
      throw fail("a goal and managed_parking_areas are given: whole-lot mode takes each car's goal from its route");
    for (const std::string& a : s.managed_parking_areas)
      if (a.empty()) throw fail("managed_parking_areas holds an empty id");
  } else if (s.ego.empty()) {
    throw fail("ego is missing (the id of the vehicle hypark drives), or give managed_parking_areas");
  }
  auto finite = [&](double v, const std::string& field) {
    if (!std::isfinite(v)) throw fail(field + " " + shortestNumber(v) + " is not finite");
  };
  auto positive = [&](double v, const std::string& field) {
    finite(v, field);
    if (v <= 0.0) throw fail(field + " must be > 0, got " + shortestNumber(v));
  };
  auto nonNegative = [&](double v, const std::string& field) {
    finite(v, field);
    if (v < 0.0) throw fail(field + " must be >= 0, got " + shortestNumber(v));
  };
  switch (s.goal.index()) {
    case 0:
      if (s.managesLot()) break;
      throw fail("no goal: give park_in, goal_pose or exit_to");
    case 1: {
      const auto& g = std::get<ParkInGoal>(s.goal);
      if (g.parking_area.empty()) throw fail("park_in.parking_area is empty");
      if (g.space_index < -1)
        throw fail("park_in.space_index must be >= 0 (or -1: the first free lot), got " +
                   std::to_string(g.space_index));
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
  positive(s.take_over_distance_m, "take_over_distance_m");
  forEachPlannerSetting([&](const auto& field) {
    if (const auto& v = s.planner.*field.member)
      if (const std::string d = settingDefect(field.range, *v); !d.empty())
        throw fail("planner." + std::string(field.name) + " " + d);
  });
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
  nonNegative(x.gap_time_margin_s, "execution.gap_time_margin_s");
  nonNegative(x.prediction_speed_share, "execution.prediction_speed_share");
  nonNegative(x.prediction_accel_mps2, "execution.prediction_accel_mps2");
  positive(x.force_gap_after_s, "execution.force_gap_after_s");
  if (!s.boundary.empty()) {
    if (const std::string d = polygonDefect(s.boundary); !d.empty()) throw fail("boundary " + d);
    if (const auto* g = std::get_if<GoalPose>(&s.goal); g && !containsPoint(s.boundary, {g->x, g->y}))
      throw fail("goal_pose (" + shortestNumber(g->x) + ", " + shortestNumber(g->y) +
                 ") lies outside the boundary polygon (the area the ego may use)");
  }
}

ScenarioSpec readScenarioFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::string file = path;
  std::error_code ec;
  if (fs::is_directory(path, ec)) file = (fs::path(path) / "scenario.pbtxt").string();
  return parseScenario(readInputFile(file, "scenario file"), file);
}

ScenarioSpec parseScenario(const std::string& text, const std::string& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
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
