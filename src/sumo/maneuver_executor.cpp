#include "sumo/maneuver_executor.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sumo/ego_commands.h"
#include "sumo/sumo_bridge.h"
#include "sumo/sumo_pose.h"

namespace hypark {

namespace {

/// Spacing of the ego's upcoming footprints in the conflict check.
constexpr double kUpcomingSpacing_m = 0.25;
/// After yielding, the way must be clear this long before the ego moves again.
constexpr double kResumeAfterClear_s = 1.0;
/// Yielding brakes this many times harder than the maneuver's acceleration limit.
constexpr double kYieldBrakeFactor = 2.0;
/// Backing up farther than this along the lane holds the drivers behind.
constexpr double kBackingHold_m = 0.05;

double headingErrorDeg(double a, double b) { return std::abs(normalizeAngle(a - b)) * 180.0 / std::numbers::pi; }

}  // namespace

ManeuverExecutor::ManeuverExecutor(RunStepper& stepper, const ScenarioSpec& spec, const TakenOverEgo& ego,
                                   const RunWorld& world, RunObserver& observer, RunOutcome& outcome, Replan replan)
    : stepper_(&stepper),
      sumo_(&stepper.sumo()),
      spec_(&spec),
      ego_(&ego),
      world_(&world),
      observer_(&observer),
      outcome_(&outcome),
      replan_(std::move(replan)),
      dt_(stepper.sumo().stepLength_s()),
      end_s_(stepper.sumo().endTime_s()),
      lanes_(stepper.sumo(), Point2{ego.start.x, ego.start.y}, kNearbyRadius_m),
      followers_(stepper.sumo(), spec.ego, ego.car, spec.execution, lanes_),
      sumo_length_m_(ego.car.length_m()),
      last_driven_(ego.start) {}

RunEnd ManeuverExecutor::run(const ManeuverPlan& plan) {
  // One trajectory point per step: another spacing would drive it faster or slower than planned.
  const auto& pts = plan.trajectory.points;
  for (std::size_t i = 1; i + 1 < pts.size(); ++i)
    if (std::abs(pts[i].t_s - pts[i - 1].t_s - dt_) > 1e-9)
      throw SumoError("trajectory step " + std::to_string(pts[i].t_s - pts[i - 1].t_s) +
                      " s differs from the simulation's step length " + std::to_string(dt_) + " s");
  path_ = plan.path;
  timed_ = {plan.trajectory, 0.0, 0};
  return drive();
}

// SUMO's drivers see every vehicle as an interval of its lane behind the
// front bumper, as long as its vType. A car turned across the aisle covers far
// less of the lane than that, and a follower that stopped behind what SUMO
// thinks is its rear would "collide" the moment the ego reverses, metres
// away in truth. So SUMO is told the length the ego really covers behind its
// bumper along the lane it is mapped to.
double ManeuverExecutor::sumoBodyLength(const SumoPose& front, const Pose2& rear_axle) {
  const CarModel& car = ego_->car;
  const std::optional<LaneFrame> lane = lane_frames_.at(*sumo_, front);
  if (!lane) return car.length_m();
  const double rear = lane->rearMost(car.footprint(rear_axle));
  if (!std::isfinite(rear)) return 0.1;
  return std::clamp(lane->along({front.x, front.y}) - rear, 0.1, car.length_m());
}

void ManeuverExecutor::command(const TrajectoryPoint& p, RunStep& step) {
  // Removed between two steps (by another libsumo client, say): a command
  // would only raise SUMO's "not known".
  if (!sumo_->hasVehicle(spec_->ego)) throw SumoError(egoLeft("(SUMO removed it between two steps)"));
  if (!std::isfinite(p.pose.x) || !std::isfinite(p.pose.y) || !std::isfinite(p.pose.theta))
    throw SumoError("refusing to send a non-finite pose to SUMO (it would remove the vehicle)");
  const SumoPose cmd = sumoFromRearAxle(p.pose, ego_->car);
  const EgoCommand c{cmd, p.speed_mps, sumoBodyLength(cmd, p.pose), ego_->was_parked && !resumed_};
  sendEgoCommand(*sumo_, spec_->ego, c, sumo_length_m_);
  resumed_ = resumed_ || c.resume;
  step.commanded = p.pose;
  step.commanded_sumo = cmd;
  step.sumo_length_m = c.length_m;
  step.speed_mps = p.speed_mps;
  step.gear = p.gear;
  if (c.resume) step.events.push_back("resume");
  step.events.insert(step.events.begin(), pending_events_.begin(), pending_events_.end());
  pending_events_.clear();
}

// SUMO removes vehicles on its own (a vaporizer, a teleport that gives up,
// an arrival at a route's end, a libsumo client's remove): said in one line.
std::string ManeuverExecutor::egoLeft(const std::string& when) const {
  return "the ego \"" + spec_->ego + "\" left the simulation at t = " + std::to_string(sumo_->time_s()) + " s " + when;
}

bool ManeuverExecutor::simulationEndsBefore(double t_s) const { return end_s_ > 0 && t_s > end_s_ + 1e-9; }

void ManeuverExecutor::afterStep(RunStep& step, bool maneuvering) {
  const CarModel& car = ego_->car;
  RunOutcome& outcome = *outcome_;
  step.t_s = sumo_->time_s();
  if (!sumo_->hasVehicle(spec_->ego))
    throw SumoError(egoLeft(maneuvering ? "(SUMO removed it mid-maneuver)" : "(SUMO removed it)"));
  step.reported_sumo = sumo_->pose(spec_->ego);
  step.reported = rearAxleFromSumo(step.reported_sumo, car);
  ++outcome.steps;
  outcome.max_command_err_m = std::max(
      outcome.max_command_err_m, std::hypot(step.reported.x - step.commanded.x, step.reported.y - step.commanded.y));

  // hypark's own check: the static world, then the vehicles around.
  const bool hit = world_->checker->collidesExact(step.reported);
  const Footprint ego = car.footprint(step.reported);
  const std::vector<MovingVehicle> around =
      vehiclesNear(*sumo_, {step.reported.x, step.reported.y}, kNearbyRadius_m, spec_->ego, world_->static_ids);
  collisions_.checkOwn(hit, ego, around, outcome, step);
  collisions_.countSumo(sumo_->collisions(), spec_->ego, outcome, step);
  step.nearby = asNearby(around);
  if (maneuvering) {
    if (last_driven_) {
      const double d = std::hypot(step.commanded.x - last_driven_->x, step.commanded.y - last_driven_->y);
      outcome.length_m += d;
      if (d > 0 && step.gear != driven_gear_ && driven_moved_) ++outcome.cusps;
      if (d > 0) {
        driven_gear_ = step.gear;
        driven_moved_ = true;
      }
    }
    last_driven_ = step.commanded;
    min_clearance_m_ = std::min(min_clearance_m_, world_->checker->clearance(step.reported));
    if (lanes_.covers(ego)) outcome.lane_blocked_s += dt_;
  }
  observer_->onStep(step);
}

RunEnd ManeuverExecutor::drive() {
  const ExecutionSettings& x = spec_->execution;
  const CarModel& car = ego_->car;
  RunOutcome& outcome = *outcome_;
  enum class Mode { Following, Braking, Holding } mode = Mode::Following;
  double blocked_s = 0.0, clear_s = 0.0;
  std::string blocker;
  const double start_t = outcome.take_over_s;
  for (;;) {
    const double t = sumo_->time_s();
    if (t - start_t > x.max_maneuver_s)
      return {RunStatus::Blocked, "the maneuver did not finish within " + std::to_string(x.max_maneuver_s) +
                                      " s of simulation time" +
                                      (blocker.empty() ? "" : " (held by \"" + blocker + "\")")};
    if (simulationEndsBefore(t + dt_))
      return {RunStatus::Error, "the simulation ends at t = " + std::to_string(end_s_) +
                                    " s (SUMO's end time) before the maneuver finished"};
    if (mode == Mode::Following && timed_.finished()) break;

    RunStep step;
    // Look at where the ego is about to go, whatever its timing will be.
    const TrajectoryPoint here = timed_.now();
    std::vector<Footprint> upcoming;
    bool leaves_sumo_view = false;  // its bumper leaves every lane while its body still covers one
    const double reach = std::max(2.0, x.limits.forward_speed_mps * x.yield_horizon_s);
    for (double s = kUpcomingSpacing_m; s <= reach && timed_.pathS() + s <= path_.length() + 1e-9;
         s += kUpcomingSpacing_m) {
      const Pose2 pose = poseAlong(path_, timed_.pathS() + s);
      upcoming.push_back(car.footprint(pose));
      const SumoPose front = sumoFromRearAxle(pose, car);
      leaves_sumo_view = leaves_sumo_view || (!lanes_.contains({front.x, front.y}) && lanes_.covers(upcoming.back()));
    }
    // How far the ego's rear is about to move backwards along its lane: SUMO's
    // drivers behind keep their gap to it and cannot back off.
    double backing_m = 0.0;
    if (const std::optional<LaneFrame> lane = lane_frames_.at(*sumo_, sumoFromRearAxle(here.pose, car))) {
      const double now_rear = lane->rearMost(car.footprint(here.pose));
      if (std::isfinite(now_rear))
        for (const Footprint& f : upcoming)
          if (const double r = lane->rearMost(f); std::isfinite(r)) backing_m = std::max(backing_m, now_rear - r);
    }
    auto around = vehiclesNear(*sumo_, {here.pose.x, here.pose.y}, kNearbyRadius_m, spec_->ego, world_->static_ids,
                               !leaves_sumo_view);
    followers_.update(around, leaves_sumo_view || backing_m > kBackingHold_m, here.pose,
                      pathFrom(path_, timed_.pathS()), step);
    std::optional<std::string> conflict =
        firstConflict(upcoming, around, x.yield_horizon_s, kPredictionSample_s, x.yield_margin_m);
    // Already standing in that vehicle's way: a driver that does not see the
    // ego will not stop, so stopping here is the one sure collision. The ego
    // goes on and clears its way ("don't stop in the junction").
    if (conflict && firstConflict({car.footprint(here.pose)}, around, x.yield_horizon_s, kPredictionSample_s, 0.0)) {
      if (committed_to_ != *conflict) step.events.push_back("commit " + *conflict);
      committed_to_ = *conflict;
      conflict.reset();
    }
    std::string conflict_kind = conflict ? (leaves_sumo_view ? "reach, leaving SUMO's view" : "reach") : "";
    // In SUMO's view a follower keeps its gap to the ego's rear along the
    // lane; backing into that gap is a collision to SUMO even where the
    // footprints stay apart.
    if (!conflict)
      for (const MovingVehicle& v : around) {
        const std::pair<std::string, double> leader = sumo_->leader(v.id, kNearbyRadius_m);
        // getLeader's gap leaves out the follower's minGap; a collision is
        // the bumpers meeting (--collision.mingap-factor 0).
        if (leader.first == spec_->ego && backing_m > leader.second + sumo_->minGap(v.id) - x.yield_margin_m) {
          conflict = v.id;
          conflict_kind = "lane gap";
          break;
        }
      }
    // Resume only after the way has been clear for a while, not the first
    // step a prediction flickers off.
    if (conflict)
      clear_s = 0.0;
    else
      clear_s += dt_;
    if (!conflict && mode != Mode::Following && clear_s < kResumeAfterClear_s) conflict = blocker;

    if (conflict) {
      if (mode == Mode::Following) {
        step.events.push_back("yield " + *conflict + " (" + conflict_kind + ")");
        const Path rest = pathFrom(path_, timed_.pathS());
        if (here.speed_mps > 0) {
          timed_ = {brakeAlong(rest, here.speed_mps, kYieldBrakeFactor * x.limits.accel_mps2, dt_), timed_.pathS(), 0};
          observer_->onTrajectory(t, timed_.trajectory);
          mode = Mode::Braking;
        } else {
          mode = Mode::Holding;
        }
      }
      blocker = *conflict;
      outcome.yield_s += dt_;
      if (mode == Mode::Holding || (mode == Mode::Braking && timed_.finished())) blocked_s += dt_;
      if (blocked_s >= x.replan_after_s) {
        blocked_s = 0.0;
        if (outcome.replans >= x.max_replans)
          return {RunStatus::Blocked,
                  "still held by \"" + blocker + "\" after " + std::to_string(outcome.replans) + " replans"};
        ++outcome.replans;
        step.events.push_back("replan");
        // From where it stands, with the vehicles standing around it now as
        // obstacles; with no way around it keeps waiting on the old plan.
        if (std::optional<ManeuverPlan> again = replan_(here.pose)) {
          path_ = std::move(again->path);
          timed_ = {std::move(again->trajectory), 0.0, 0};
          mode = Mode::Following;
          blocker.clear();
          // This iteration ends here: the next step carries what it did.
          pending_events_.insert(pending_events_.end(), step.events.begin(), step.events.end());
          continue;
        }
      }
    } else {
      blocked_s = 0.0;
      if (mode != Mode::Following) {
        const Path rest = pathFrom(path_, timed_.pathS());
        try {
          timed_ = {timeParameterize(rest, ego_->limits, dt_, here.speed_mps), timed_.pathS(), 0};
          mode = Mode::Following;
          observer_->onTrajectory(t, timed_.trajectory);
        } catch (const std::invalid_argument&) {
          // Too fast to stop where the stretch ends: keep braking, resume from rest.
        }
        if (mode == Mode::Following && timed_.finished()) break;
      }
    }

    TrajectoryPoint next = here;
    if (mode == Mode::Holding || (mode == Mode::Braking && timed_.finished())) {
      next.speed_mps = 0.0;
      step.holding = true;
    } else {
      ++timed_.index;
      next = timed_.now();
      step.holding = mode == Mode::Braking;
    }
    command(next, step);
    stepper_->step();
    afterStep(step, true);
  }
  outcome.maneuver_s = sumo_->time_s() - start_t;
  followers_.releaseAll(pending_events_);
  return std::holds_alternative<ExitToLane>(spec_->goal) ? handBack() : holdAtGoal();
}

RunEnd ManeuverExecutor::holdAtGoal() {
  const ResolvedGoal& goal = ego_->goal;
  // Off every lane the ego vanishes unless commanded, so hypark keeps it in
  // its space for the rest of the run.
  const TrajectoryPoint at{0.0, goal.rear_axle, 0.0, timed_.now().gear, 0.0};
  Pose2 last = rearAxleFromSumo(sumo_->pose(spec_->ego), ego_->car);
  const double until = sumo_->time_s() + spec_->execution.settle_s;
  while (sumo_->time_s() < until - 1e-9 && !simulationEndsBefore(sumo_->time_s() + dt_)) {
    RunStep step;
    command(at, step);
    stepper_->step();
    afterStep(step, false);
    last = step.reported;
  }
  outcome_->final_pos_err_m = std::hypot(last.x - goal.rear_axle.x, last.y - goal.rear_axle.y);
  outcome_->final_heading_err_deg = headingErrorDeg(last.theta, goal.rear_axle.theta);
  return {RunStatus::Parked, ""};
}

RunEnd ManeuverExecutor::handBack() {
  SumoBridge& sumo = *sumo_;
  const std::string& ego = spec_->ego;
  const ResolvedGoal& goal = ego_->goal;
  RunOutcome& outcome = *outcome_;
  const Pose2 last = rearAxleFromSumo(sumo.pose(ego), ego_->car);
  outcome.final_pos_err_m = std::hypot(last.x - goal.rear_axle.x, last.y - goal.rear_axle.y);
  outcome.final_heading_err_deg = headingErrorDeg(last.theta, goal.rear_axle.theta);
  handEgoBack(sumo, ego, ego_->route, ego_->car.length_m());
  const double until = sumo.time_s() + spec_->execution.max_maneuver_s;
  bool first = true;
  // Where the ego was last seen on its route. SUMO lists a vehicle it
  // vaporized or removed among the arrived ones too; only one that was at
  // (or one step from) the end of its route has really arrived.
  bool near_route_end = false;
  std::string last_edge = sumo.roadID(ego);
  while (sumo.time_s() < until) {
    // libsumo would step on past its end time; the run must not.
    if (simulationEndsBefore(sumo.time_s() + dt_))
      return {RunStatus::Error, "the simulation ends at t = " + std::to_string(end_s_) +
                                    " s (SUMO's end time) before the ego arrived after the hand-back"};
    stepper_->step();
    // SUMO's driver has the ego: steps are recorded, nothing is commanded.
    RunStep step;
    step.t_s = sumo.time_s();
    step.sumo_driven = true;
    if (first) {
      step.events = pending_events_;
      pending_events_.clear();
      step.events.push_back("hand_back");
    }
    first = false;
    const auto arrived = sumo.arrivedIDs();
    if (std::find(arrived.begin(), arrived.end(), ego) != arrived.end()) {
      if (!near_route_end)
        return {RunStatus::Error, egoLeft("on edge \"" + last_edge +
                                          "\", short of the end of its route (SUMO removed it after the hand-back)")};
      step.arrived = true;
      step.events.push_back("arrived");
      observer_->onStep(step);
      return {RunStatus::Exited, ""};
    }
    if (!sumo.hasVehicle(ego))
      return {RunStatus::Error, egoLeft("without arriving (SUMO removed it after the hand-back)")};
    step.reported_sumo = sumo.pose(ego);
    step.reported = rearAxleFromSumo(step.reported_sumo, ego_->car);
    step.commanded = step.reported;
    step.commanded_sumo = step.reported_sumo;
    step.speed_mps = sumo.speed(ego);
    {
      const std::vector<std::string> route = sumo.route(ego);
      const int index = sumo.routeIndex(ego);
      const std::string lane = sumo.laneID(ego);
      const double left_on_lane = lane.empty() ? 0.0 : sumo.laneLength(lane) - sumo.lanePosition(ego);
      const int last_index = static_cast<int>(route.size()) - 1;
      near_route_end = index == last_index || (index == last_index - 1 && left_on_lane <= step.speed_mps * dt_ + 1.0);
      if (index >= 0 && index <= last_index) last_edge = route[static_cast<std::size_t>(index)];
    }
    collisions_.countSumo(sumo.collisions(), ego, outcome, step);
    observer_->onStep(step);
  }
  return {RunStatus::Blocked, "the ego did not complete its route within " +
                                  std::to_string(spec_->execution.max_maneuver_s) + " s after the hand-back"};
}

}  // namespace hypark
