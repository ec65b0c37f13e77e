#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace hypark {

/// How a `hypark run` ended.
enum class RunStatus {
  Parked,       ///< park in / goal pose reached and held
  Exited,       ///< park out: handed back to SUMO's driver, which completed the route
  NoPlan,       ///< the planner found no maneuver (or the goal is occupied)
  Blocked,      ///< traffic kept the ego from finishing (replans used up, or out of time)
  Collision,    ///< the maneuver finished but a checker saw a collision
  Error,        ///< SUMO failed or lost the ego mid-run, or the simulation ended first
  Interrupted,  ///< stopped from outside (SIGINT, SIGTERM) before it finished
};

inline const char* toString(RunStatus s) {
  switch (s) {
    case RunStatus::Parked:
      return "parked";
    case RunStatus::Exited:
      return "exited";
    case RunStatus::NoPlan:
      return "no_plan";
    case RunStatus::Blocked:
      return "blocked";
    case RunStatus::Collision:
      return "collision";
    case RunStatus::Error:
      return "error";
    case RunStatus::Interrupted:
      return "interrupted";
  }
  return "error";
}

/// The status whose toString is `text`, or nothing.
inline std::optional<RunStatus> runStatusFromString(std::string_view text) {
  for (RunStatus s : {RunStatus::Parked, RunStatus::Exited, RunStatus::NoPlan, RunStatus::Blocked, RunStatus::Collision,
                      RunStatus::Error, RunStatus::Interrupted})
    if (text == toString(s)) return s;
  return std::nullopt;
}

inline bool succeeded(RunStatus s) { return s == RunStatus::Parked || s == RunStatus::Exited; }

/// A vehicle that lost this much time near a maneuvering ego counts as delayed by it.
inline constexpr double kDelayedVehicle_s = 1.0;

/// The outcome of one run: what `--json` prints and the log's last record.
/// Length and cusps are those driven (over all plans, when the ego replanned).
struct RunOutcome {
  RunStatus status{RunStatus::Error};
  std::string reason;
  std::string goal_kind;
  double take_over_s{0.0};  ///< simulation time hypark took over the ego
  double plan_ms{0.0};      ///< wall time of all plans of the run
  double length_m{0.0};
  int cusps{0};
  double maneuver_s{0.0};  ///< simulation time from take-over to the goal
  double duration_s{0.0};  ///< the first plan's time-parameterized duration (the maneuver as planned)
  double final_pos_err_m{0.0};
  double final_heading_err_deg{0.0};
  double min_clearance_m{0.0};  ///< over the executed poses, to the extracted obstacles and the boundary
  int collisions_hypark{0};     ///< distinct obstacles or vehicles hypark's checker saw the ego touch
  int collisions_sumo{0};       ///< SUMO's collision reports involving the ego
  double yield_s{0.0};          ///< time held or braking for other vehicles
  int replans{0};
  double lane_blocked_s{0.0};     ///< time the ego's footprint covered a lane during the maneuver
  int steps{0};                   ///< simulation steps hypark commanded the ego
  double max_command_err_m{0.0};  ///< largest distance between a commanded and SUMO's reported position
  // What the maneuver costs the traffic, from take-over until the ego is
  // parked (or handed back) and the drivers it held are let go.
  double traffic_delay_s{0.0};        ///< time the other vehicles near the ego lost against their free-flow speed
  int vehicles_delayed{0};            ///< of them, those that lost at least kDelayedVehicle_s
  int max_queue{0};                   ///< most vehicles standing behind the ego at once
  double live_lane_intrusion_m{0.0};  ///< deepest reach of the ego's footprint into a lane other traffic uses
  double live_lane_s{0.0};            ///< time the footprint was over such a lane
  double longest_live_lane_s{0.0};    ///< longest of those times in a row

  friend bool operator==(const RunOutcome&, const RunOutcome&) = default;
};

}  // namespace hypark
