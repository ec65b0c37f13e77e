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

class Replay {
 public:
  Replay(const RunRecord& log, const ReplayTolerance& tol) : log_(log), tol_(tol), ego_(log.header.scenario->ego) {}

  // Compares SUMO's ego pose now with `logged`; false (and the divergence) when off.
  bool compare(const SumoBridge& sumo, double t, const SumoPose& logged, ReplayReport& r) {
    const SumoPose p = sumo.pose(ego_);
    const double angle = p.angle_deg;
    const double dpos = std::hypot(p.x - logged.x, p.y - logged.y);
    const double dang = std::abs(std::remainder(angle - logged.angle_deg, 360.0)) * std::numbers::pi / 180.0;
    r.max_position_err_m = std::max(r.max_position_err_m, dpos);
    r.max_angle_err_rad = std::max(r.max_angle_err_rad, dang);
    ++r.steps_compared;
    if (dpos <= tol_.position_m && dang <= tol_.angle_rad) return true;
    r.first_divergence = "t = " + shortestNumber(t) + " s: SUMO reports the ego at (" + shortestNumber(p.x) + ", " +
                         shortestNumber(p.y) + ", " + shortestNumber(angle) + " deg), the log has (" +
                         shortestNumber(logged.x) + ", " + shortestNumber(logged.y) + ", " +
                         shortestNumber(logged.angle_deg) + " deg)";
    return false;
  }

  // The drivers the run held behind the ego and let go, as it did.
  static void applyDriverHolds(SumoBridge& sumo, const std::vector<std::string>& events) {
    for (const std::string& e : events) {
      if (e.rfind("hold_driver ", 0) == 0) sumo.setSpeed(e.substr(12), 0.0);
      if (e.rfind("release_driver ", 0) == 0) sumo.setSpeed(e.substr(15), -1);
    }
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
    if (!compare(sumo, take.t_s, take.start_sumo, r)) return r;
    r.steps_compared = 0;  // the take-over pose is not a step
    const std::vector<std::string> route = sumo.route(ego_);
    double length = take.car.length_m();
    int sumo_collisions = 0;
    std::vector<std::string> hits;
    std::optional<SumoPose> last_commanded_report;
    for (const RunStep& s : log_.steps) {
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
          ++sumo_collisions;
        }
      }
      if (s.arrived) {
        const auto arrived = sumo.arrivedIDs();
        if (std::find(arrived.begin(), arrived.end(), ego_) == arrived.end()) {
          r.first_divergence = "t = " + shortestNumber(s.t_s) + " s: the log has the ego arriving, SUMO does not";
          return r;
        }
        continue;
      }
      if (!sumo.hasVehicle(ego_)) {
        r.first_divergence = "t = " + shortestNumber(s.t_s) + " s: SUMO lost the ego, the log has it at (" +
                             shortestNumber(s.reported_sumo.x) + ", " + shortestNumber(s.reported_sumo.y) + ")";
        return r;
      }
      if (!compare(sumo, s.t_s, s.reported_sumo, r)) return r;
      if (!s.sumo_driven) last_commanded_report = s.reported_sumo;
    }
    if (log_.outcome) {
      const RunOutcome& o = *log_.outcome;
      if (sumo_collisions != o.collisions_sumo) {
        r.first_divergence = "SUMO reported " + std::to_string(sumo_collisions) + " collision(s) of the ego, the log " +
                             std::to_string(o.collisions_sumo);
        return r;
      }
      if (last_commanded_report) {
        const Pose2 end = rearAxleFromSumo(*last_commanded_report, take.car);
        const double err = std::hypot(end.x - take.goal.x, end.y - take.goal.y);
        if ((o.status == RunStatus::Parked || o.status == RunStatus::Exited) &&
            std::abs(err - o.final_pos_err_m) > tol_.position_m) {
          r.first_divergence = "final position error " + shortestNumber(err) + " m, the log has " +
                               shortestNumber(o.final_pos_err_m) + " m";
          return r;
        }
      }
    }
    r.reproduced = true;
    return r;
  }

 private:
  const RunRecord& log_;
  ReplayTolerance tol_;
  std::string ego_;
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
