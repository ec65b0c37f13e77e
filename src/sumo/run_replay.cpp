#include "sumo/run_replay.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/number_format.h"
#include "plan/maneuver_planner.h"
#include "sumo/ego_commands.h"
#include "sumo/parking_area_xml.h"
#include "sumo/scenario_files.h"
#include "sumo/sumo_bridge.h"
#include "sumo/sumo_pose.h"

namespace hypark {

namespace {

bool has(const std::vector<std::string>& events, const std::string& e) {
  return std::find(events.begin(), events.end(), e) != events.end();
}

/// The logged SUMO options without the FCD output: a replay must not
/// overwrite the trace of the run it checks.
std::vector<std::string> replayArgs(const std::vector<std::string>& logged) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < logged.size(); ++i) {
    if (logged[i] == "--fcd-output") {
      ++i;
      continue;
    }
    out.push_back(logged[i]);
  }
  return out;
}

/// What a replay measures for the outcome, from SUMO's reports.
struct ReplayedOutcome {
  int steps{0};
  int sumo_collisions{0};
  double max_command_err_m{0.0};
  std::optional<Pose2> last_commanded_report;  // the rear axle SUMO reported after the last command
  bool arrived{false};
};

class Replay {
 public:
  Replay(const RunRecord& log, const ReplayTolerance& tol)
      : log_(log), tol_(tol), ego_(log.header.scenario->ego), car_(log.take_over->car) {}

  // Compares SUMO's ego pose now with `logged`, in both frames: SUMO's
  // front bumper and the planner's rear axle. Records the first difference
  // (prefixed by `where`) and returns false when one is off.
  bool compareReported(const SumoBridge& sumo, const std::string& where, const SumoPose& logged_sumo,
                       const Pose2& logged, const char* sumo_field, const char* field, ReplayReport& r) {
    const SumoPose p = sumo.pose(ego_);
    r.max_position_err_m = std::max(r.max_position_err_m, std::hypot(p.x - logged_sumo.x, p.y - logged_sumo.y));
    r.max_angle_err_rad =
        std::max(r.max_angle_err_rad,
                 std::abs(std::remainder(p.angle_deg - logged_sumo.angle_deg, 360.0)) * std::numbers::pi / 180.0);
    ++r.steps_compared;
    if (differs(where, poseDifference(sumo_field, logged_sumo, p, tol_), r)) return false;
    return !differs(where, poseDifference(field, logged, rearAxleFromSumo(p, car_), tol_), r);
  }

  bool differs(const std::string& where, const std::optional<std::string>& difference, ReplayReport& r) const {
    if (!difference) return false;
    r.first_divergence = where + ": " + *difference;
    return true;
  }

  // The drivers the run held behind the ego and let go, as it did.
  static void applyDriverHolds(SumoBridge& sumo, const std::vector<std::string>& events) {
    for (const std::string& e : events) {
      if (e.rfind("hold_driver ", 0) == 0) sumo.setSpeed(e.substr(12), 0.0);
      if (e.rfind("release_driver ", 0) == 0) sumo.setSpeed(e.substr(15), -1);
    }
  }

  // One logged step after SUMO stepped: false (and the divergence) when off.
  bool compareStep(const SumoBridge& sumo, const RunStep& s, const std::string& where, ReplayedOutcome& seen,
                   ReplayReport& r) {
    if (s.arrived) {
      const auto arrived = sumo.arrivedIDs();
      if (std::find(arrived.begin(), arrived.end(), ego_) == arrived.end()) {
        r.first_divergence = where + ": the log has the ego arriving, SUMO does not";
        return false;
      }
      seen.arrived = true;
      // The arrival step has no pose: every pose field of it is zero.
      for (const auto& [field, pose] : {std::pair{"reported", s.reported}, {"commanded", s.commanded}})
        if (differs(where, poseDifference(field, pose, Pose2{}, tol_), r)) return false;
      for (const auto& [field, pose] :
           {std::pair{"reported_sumo", s.reported_sumo}, {"commanded_sumo", s.commanded_sumo}})
        if (differs(where, poseDifference(field, pose, SumoPose{}, tol_), r)) return false;
      return true;
    }
    if (!sumo.hasVehicle(ego_)) {
      r.first_divergence = where + ": SUMO lost the ego, the log has it at (" + shortestNumber(s.reported_sumo.x) +
                           ", " + shortestNumber(s.reported_sumo.y) + ")";
      return false;
    }
    if (!compareReported(sumo, where, s.reported_sumo, s.reported, "reported_sumo", "reported", r)) return false;
    const Pose2 reported = rearAxleFromSumo(sumo.pose(ego_), car_);
    if (s.sumo_driven) {
      // SUMO's driver had the ego: the log keeps copies of the report as the commands.
      if (differs(where, poseDifference("commanded_sumo", s.commanded_sumo, sumo.pose(ego_), tol_), r)) return false;
      return !differs(where, poseDifference("commanded", s.commanded, reported, tol_), r);
    }
    // The replay sent commanded_sumo; the planner-frame command is its rear axle.
    if (differs(where, poseDifference("commanded", s.commanded, rearAxleFromSumo(s.commanded_sumo, car_), tol_), r))
      return false;
    ++seen.steps;
    seen.max_command_err_m =
        std::max(seen.max_command_err_m, std::hypot(reported.x - s.commanded.x, reported.y - s.commanded.y));
    seen.last_commanded_report = reported;
    return true;
  }

  // The logged outcome against what the replay saw; false (and the divergence) when off.
  bool compareOutcome(const RunOutcome& o, const ReplayedOutcome& seen, ReplayReport& r) const {
    const TakeOver& take = *log_.take_over;
    const std::string where = "outcome";
    if (differs(where, numberDifference("take_over_s", o.take_over_s, take.t_s, 1e-9), r)) return false;
    if (differs(where, numberDifference("steps", o.steps, seen.steps, 0.0), r)) return false;
    if (differs(where, numberDifference("collisions_sumo", o.collisions_sumo, seen.sumo_collisions, 0.0), r))
      return false;
    if (differs(where,
                numberDifference("max_command_err_m", o.max_command_err_m, seen.max_command_err_m, tol_.position_m), r))
      return false;
    const bool exited = o.status == RunStatus::Exited;
    if (exited != seen.arrived && o.status != RunStatus::Collision) {
      r.first_divergence = where + ": status: the log has " + toString(o.status) + ", the replayed ego " +
                           (seen.arrived ? "arrived" : "did not arrive");
      return false;
    }
    if (seen.last_commanded_report && (o.status == RunStatus::Parked || exited || o.status == RunStatus::Collision)) {
      const Pose2& end = *seen.last_commanded_report;
      const double err = std::hypot(end.x - take.goal.x, end.y - take.goal.y);
      if (differs(where, numberDifference("final_pos_err_m", o.final_pos_err_m, err, tol_.position_m), r)) return false;
      const double heading_deg = std::abs(normalizeAngle(end.theta - take.goal.theta)) * 180.0 / std::numbers::pi;
      if (differs(where,
                  numberDifference("final_heading_err_deg", o.final_heading_err_deg, heading_deg,
                                   tol_.angle_rad * 180.0 / std::numbers::pi),
                  r))
        return false;
    }
    return true;
  }

  ReplayReport run(bool gui) {
    ReplayReport r;
    // The run's own check of its configuration, before SUMO starts: SUMO
    // names a sumocfg it cannot find (a scenario folder moved since the run)
    // only as "Process Error".
    readSumoConfig(log_.header.scenario->sumocfg);
    SumoBridge sumo(replayArgs(log_.header.sumo_args), gui);
    const TakeOver& take = *log_.take_over;
    while (sumo.time_s() < take.t_s - 1e-9) sumo.step();
    if (!sumo.hasVehicle(ego_)) {
      r.first_divergence = "t = " + shortestNumber(sumo.time_s()) + " s: the ego \"" + ego_ +
                           "\" is not in the simulation at the take-over";
      return r;
    }
    if (!compareReported(sumo, "take-over (t = " + shortestNumber(take.t_s) + " s)", take.start_sumo, take.start,
                         "start_sumo", "start", r))
      return r;
    r.steps_compared = 0;  // the take-over pose is not a step
    const std::vector<std::string> route = sumo.route(ego_);
    double length = take.car.length_m();
    ReplayedOutcome seen;
    std::vector<std::string> hits;
    for (std::size_t i = 0; i < log_.steps.size(); ++i) {
      const RunStep& s = log_.steps[i];
      applyDriverHolds(sumo, s.events);
      if (!s.sumo_driven) {
        sendEgoCommand(sumo, ego_, {s.commanded_sumo, s.speed_mps, s.sumo_length_m, has(s.events, "resume")}, length);
      } else if (has(s.events, "hand_back")) {
        handEgoBack(sumo, ego_, route, take.car.length_m());
      }
      sumo.step();
      if (std::abs(sumo.time_s() - s.t_s) > 1e-9) {
        r.first_divergence =
            "simulation time " + shortestNumber(sumo.time_s()) + " s where the log has " + shortestNumber(s.t_s) + " s";
        return r;
      }
      for (const SumoCollision& c : sumo.collisions()) {
        if (c.collider != ego_ && c.victim != ego_) continue;
        const std::string other = c.collider == ego_ ? c.victim : c.collider;
        if (std::find(hits.begin(), hits.end(), other) == hits.end()) {
          hits.push_back(other);
          ++seen.sumo_collisions;
        }
      }
      const std::string where = "step " + std::to_string(i + 1) + " (t = " + shortestNumber(s.t_s) + " s)";
      if (!compareStep(sumo, s, where, seen, r)) return r;
    }
    if (log_.outcome && !compareOutcome(*log_.outcome, seen, r)) return r;
    r.reproduced = true;
    return r;
  }

 private:
  const RunRecord& log_;
  ReplayTolerance tol_;
  std::string ego_;
  CarModel car_;
};

}  // namespace

ReplayReport replayRun(const RunRecord& log, bool gui, const ReplayTolerance& tolerance) {
  if (!log.header.scenario) throw SumoInputError("the log is not a hypark run log (its header has no scenario)");
  if (log.header.sumo_args.empty()) throw SumoInputError("the log does not say how SUMO was started (no sumo_args)");
  if (!log.take_over)
    throw SumoInputError("the log has no take-over record: the run ended before hypark took the ego over");
  Replay replay(log, tolerance);
  return replay.run(gui);
}

std::string replanDifference(const RunRecord& log) {
  for (std::size_t i = 0; i < log.plans.size(); ++i) {
    const LoggedPlan& p = log.plans[i];
    const PlanResult again = planManeuver(p.problem, p.config);
    const std::string which = "plan " + std::to_string(i + 1) + " (t = " + shortestNumber(p.t_s) + " s): ";
    if (again.status != p.result.status) {
      // The run decides an occupied goal space itself, before planning.
      if (p.result.status == PlanStatus::GoalInCollision && p.result.reason.find("occupied") != std::string::npos)
        continue;
      return which + "status " + toString(again.status) + ", the log has " + toString(p.result.status);
    }
    if (!again.solved()) continue;
    const auto& a = again.path.segments();
    const auto& b = p.result.path.segments();
    if (a.size() != b.size())
      return which + std::to_string(a.size()) + " segments, the log has " + std::to_string(b.size());
    for (std::size_t k = 0; k < a.size(); ++k)
      if (!(a[k] == b[k])) return which + "segment " + std::to_string(k + 1) + " differs";
  }
  return "";
}

}  // namespace hypark
