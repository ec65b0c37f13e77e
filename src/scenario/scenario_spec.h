#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "collision/timed_conflict.h"
#include "core/pose2.h"
#include "plan/trajectory.h"
#include "scenario/planner_settings.h"
#include "scenario/sumo_pose.h"

namespace hypark {

/// Park in: lot `space_index` of a `<parkingArea>` (SUMO's lot order:
/// roadside lots first, then the `<space>`s); -1 is the first free lot.
struct ParkInGoal {
  std::string parking_area;
  int space_index{0};
};

/// An explicit goal in SUMO's convention (front bumper, navigation degrees).
using GoalPose = SumoPose;

/// Park out: the ego starts parked, leaves its space and is handed back to
/// SUMO's driver with its front bumper at `pos_m` on `lane`.
struct ExitToLane {
  std::string lane;
  double pos_m{0.0};
};

using ScenarioGoal = std::variant<std::monostate, ParkInGoal, GoalPose, ExitToLane>;

/// How the ego drives its maneuver among the traffic; in-class values are the defaults.
struct ExecutionSettings {
  TrajectoryLimits limits;
  /// The conflict check compares the ego's timed trajectory with the other
  /// vehicles' predicted motion this far ahead.
  double yield_horizon_s{8.0};
  /// Grown around other vehicles' footprints in the conflict check.
  double yield_margin_m{0.5};
  /// The ego's own timing may be off by this much either way: a gap must
  /// cover a phase of the maneuver with this to spare at both ends.
  double gap_time_margin_s{0.5};
  /// Another driver's speed may be off by this share, and change by this
  /// much, over the horizon: how fast the predictions' margins grow.
  double prediction_speed_share{0.05};
  double prediction_accel_mps2{0.5};
  /// Waiting this long for a gap in moving traffic, the ego goes when the
  /// drivers it would meet can all stop for it (as a driver edging out
  /// into a busy street makes the others let it in).
  double force_gap_after_s{20.0};

  PredictionMargins prediction() const {
    PredictionMargins m;
    m.speed_share = prediction_speed_share;
    m.accel_mps2 = prediction_accel_mps2;
    m.lateral_m = yield_margin_m;
    m.ego_time_s = gap_time_margin_s;
    return m;
  }
  /// Blocked this long: plan again from where the ego stands.
  double replan_after_s{8.0};
  int max_replans{3};
  /// Simulation time from take-over until the maneuver must be finished.
  double max_maneuver_s{300.0};
  /// After parking, the ego is watched standing still this long.
  double settle_s{5.0};
  /// How long (simulation time) to wait for the parked cars to reach their spaces.
  double parked_wait_s{60.0};
};

/// Everything `hypark run` is asked to do: a scenario file (scenario.pbtxt)
/// or the same fields given as flags. Paths are as given (the reader makes
/// them relative to the scenario file's folder).
struct ScenarioSpec {
  std::string name;
  std::string sumocfg;
  std::string ego;
  ScenarioGoal goal;
  std::optional<double> take_over_at_s;  ///< default: when the ego first appears
  std::uint64_t seed{1};
  PlannerSettings planner;
  ExecutionSettings execution;
  std::vector<std::string> ignore_polygon_types;
  std::vector<Point2> boundary;  ///< empty: the network's boundary grown to cover the lots and polygons
  std::vector<std::string> sumo_args;
  /// Whole-lot mode: every vehicle whose route stops at one of these
  /// parkingAreas is driven in and out by hypark (`ego` and `goal` unused).
  std::vector<std::string> managed_parking_areas;
  /// Whole-lot mode: how far before its parking stop (along its route) a vehicle is taken over.
  double take_over_distance_m{30.0};

  bool managesLot() const { return !managed_parking_areas.empty(); }
};

/// The goal's kind as the outcome and the log name it.
inline std::string goalKind(const ScenarioGoal& goal) {
  switch (goal.index()) {
    case 1:
      return "park_in";
    case 2:
      return "goal_pose";
    case 3:
      return "exit_to";
    default:
      return "none";
  }
}

}  // namespace hypark
