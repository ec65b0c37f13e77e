#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "plan/plan_problem.h"
#include "plan/plan_result.h"
#include "plan/planner_config.h"
#include "plan/trajectory.h"
#include "scenario/run_observer.h"
#include "scenario/run_outcome.h"
#include "scenario/scenario_spec.h"

namespace hypark {

/// A log's header in hypark's own types.
struct LogHeader {
  std::uint32_t format_version{0};
  std::string hypark_version;
  std::string protobuf_version;
  std::string sumo_version;
  std::vector<std::string> command_line;
  std::string created_utc;               ///< wall clock
  std::optional<ScenarioSpec> scenario;  ///< `hypark run` logs
  std::vector<std::string> sumo_args;
  std::uint64_t seed{0};
};

struct LoggedWorld {
  double t_s{0.0};
  WorldSpec world;
};

struct LoggedPlan {
  double t_s{0.0};
  PlanProblem problem;
  HybridConfig config;
  PlanResult result;
};

struct LoggedTrajectory {
  double t_s{0.0};  ///< simulation time it starts at
  Trajectory trajectory;
};

/// Everything a run (or a plan) recorded, as its log holds it, in hypark's
/// own types: what replay, render and inspect work from, so that code outside
/// io/ never sees generated protobuf types.
/// Whole-lot logs: what one car's records hold (a car parks in, then out:
/// two take-overs and two outcomes), in log order.
struct VehicleRecord {
  std::string vehicle;
  std::vector<LoggedWorld> worlds;
  std::vector<LoggedPlan> plans;
  std::vector<TakeOver> take_overs;
  std::vector<LoggedTrajectory> trajectories;
  std::vector<RunStep> steps;
  std::vector<RunOutcome> outcomes;
};

struct RunRecord {
  LogHeader header;
  /// Whole-lot logs: every car, in the order it first appears (the
  /// one-ego fields below stay empty then).
  std::vector<VehicleRecord> vehicles;
  std::vector<LoggedWorld> worlds;
  std::vector<LoggedPlan> plans;
  std::optional<TakeOver> take_over;
  std::vector<LoggedTrajectory> trajectories;
  std::vector<RunStep> steps;
  std::optional<RunOutcome> outcome;
  bool truncated_tail{false};
  std::string warning;  ///< one line when the tail was truncated
};

}  // namespace hypark
