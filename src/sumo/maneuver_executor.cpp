#include "sumo/maneuver_executor.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "collision/lane_strip.h"
#include "sumo/ego_commands.h"
#include "sumo/sumo_bridge.h"
#include "sumo/sumo_pose.h"

namespace hypark {

namespace {

/// Spacing of the ego's upcoming footprints in the conflict check.
constexpr double kUpcomingSpacing_m = 0.25;
/// Starting from a standstill towards a conflict, the ego moves on only when
/// it could drive this many steps and still stop clear: no creeping forward a
/// centimetre at a time.
constexpr std::size_t kCreepSteps = 10;
/// A vehicle slower than this stands: waiting will not get it out of the way.
constexpr double kStandingSpeed_mps = 0.1;
/// Yielding brakes this many times harder than the maneuver's acceleration limit.
constexpr double kYieldBrakeFactor = 2.0;
/// Backing up farther than this along the lane holds the drivers behind.
constexpr double kBackingHold_m = 0.05;
/// SUMO is told a body that ends this far after the start of its lane.
constexpr double kBackOffLaneStart_m = 0.05;
/// A car of the static world stands where that world has it while its centre
/// is this close to its obstacle's (the two footprints are built alike).
constexpr double kStandsAsPlanned_m = 0.1;

/// The ego's footprints every kPredictionSample_s along `traj` from point
/// `from` on (times from then), standing at its last pose after it ends, up
/// to `horizon_s`.
std::vector<TimedFootprint> timelineOf(const std::vector<TrajectoryPoint>& pts, std::size_t from, double horizon_s,
                                       const CarModel& car, double t_shift_s = 0.0) {
  std::vector<TimedFootprint> out;
  if (from >= pts.size()) return out;
  const double t0 = pts[from].t_s;
  double next_t = 0.0;
  for (std::size_t i = from; i < pts.size(); ++i) {
    const double t = pts[i].t_s - t0 + t_shift_s;
    if (t > horizon_s) return out;
    if (t + 1e-9 >= next_t || i + 1 == pts.size()) {
      out.push_back({t, car.footprint(pts[i].pose)});
      next_t = t + kPredictionSample_s;
    }
  }
  for (double t = std::max(next_t, out.empty() ? 0.0 : out.back().t_s + kPredictionSample_s); t <= horizon_s;
       t += kPredictionSample_s)
    out.push_back({t, car.footprint(pts.back().pose)});
  return out;
}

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

void ManeuverExecutor::start(const ManeuverPlan& plan) {
  // One trajectory point per step: another spacing would drive it faster or slower than planned.
  const auto& pts = plan.trajectory.points;
  for (std::size_t i = 1; i + 1 < pts.size(); ++i)
    if (std::abs(pts[i].t_s - pts[i - 1].t_s - dt_) > 1e-9)
      throw SumoError("trajectory step " + std::to_string(pts[i].t_s - pts[i - 1].t_s) +
                      " s differs from the simulation's step length " + std::to_string(dt_) + " s");
  path_ = plan.path;
  timed_ = {plan.trajectory, 0.0, 0};
  phase_ = Phase::Driving;
  mode_ = Mode::Following;
  start_t_ = outcome_->take_over_s;
}

RunEnd ManeuverExecutor::run(const ManeuverPlan& plan) {
  start(plan);
  for (;;) {
    if (std::optional<RunEnd> end = beforeStep()) return *end;
    stepper_->step();
    if (std::optional<RunEnd> end = afterStep()) return *end;
  }
}

std::optional<RunEnd> ManeuverExecutor::beforeStep() {
  if (phase_ != Phase::Driving) held_by_.clear();
  switch (phase_) {
    case Phase::Driving:
      return driveBeforeStep();
    case Phase::Holding:
      return holdBeforeStep();
    case Phase::HandedBack:
      return handBackBeforeStep();
  }
  return std::nullopt;
}

std::optional<RunEnd> ManeuverExecutor::afterStep() {
  switch (phase_) {
    case Phase::Driving:
      recordStep(step_, true);
      return std::nullopt;
    case Phase::Holding:
      recordStep(step_, false);
      hold_last_ = step_.reported;
      return std::nullopt;
    case Phase::HandedBack:
      return handBackAfterStep();
  }
  return std::nullopt;
}

std::vector<TimedFootprint> ManeuverExecutor::timeline(double horizon_s) const {
  // Braking, it still moves on to where it stops: the others must not take
  // where it stands now for all it will cover.
  if (phase_ == Phase::Driving && (mode_ == Mode::Following || (mode_ == Mode::Braking && !timed_.finished())))
    return timelineOf(timed_.trajectory.points, timed_.index, horizon_s, ego_->car);
  // SUMO's driver has it back: SUMO's view of it is the right one.
  if (phase_ == Phase::HandedBack) return {};
  // Held, or parked.
  const Pose2 at = phase_ == Phase::Driving ? timed_.now().pose : hold_at_.pose;
  return {{0.0, ego_->car.footprint(at)}};
}

std::vector<TimedFootprint> ManeuverExecutor::stopEnvelope(double horizon_s) const {
  if (phase_ == Phase::Driving && mode_ == Mode::Following && !stop_envelope_.empty()) return stop_envelope_;
  return timeline(horizon_s);
}

bool ManeuverExecutor::isOtherEgo(const std::string& id) const { return other_egos_ && other_egos_->count(id) > 0; }

void ManeuverExecutor::useOtherEgos(std::vector<MovingVehicle>& around) const {
  if (!other_egos_) return;
  // A car that gives way to this one: where it could still stop.
  auto timelineFor = [&](const std::string& id, const std::vector<TimedFootprint>& plan) {
    if (!other_stops_ || !yields_to_this_ || !yields_to_this_(id)) return plan;
    const auto stop = other_stops_->find(id);
    return stop == other_stops_->end() || stop->second.empty() ? plan : stop->second;
  };
  // In the static world already (it stood there when this plan was made) and
  // standing there still: the static checker has it. One that has moved
  // since is watched like any other.
  auto standsAsPlanned = [&](const std::string& id, const std::vector<TimedFootprint>& timeline) {
    if (timeline.size() != 1 || !world_->static_ids.count(id)) return false;
    const Point2 now = footprintCentre(timeline.front().footprint);
    for (const Obstacle& o : world_->planned.obstacles) {
      if (o.id != id || o.points.empty()) continue;
      Point2 c{0.0, 0.0};
      for (const Point2& q : o.points) c = {c.x + q.x / o.points.size(), c.y + q.y / o.points.size()};
      return std::hypot(c.x - now.x, c.y - now.y) < kStandsAsPlanned_m;
    }
    return false;
  };
  std::erase_if(around, [&](const MovingVehicle& v) {
    const auto it = other_egos_->find(v.id);
    return it != other_egos_->end() && standsAsPlanned(v.id, it->second);
  });
  for (MovingVehicle& v : around) {
    const auto it = other_egos_->find(v.id);
    if (it == other_egos_->end() || it->second.empty()) continue;
    v.planned = timelineFor(v.id, it->second);
  }
  // One SUMO does not have now (parked, taken out while it stands) or does
  // not show here: where its timeline says.
  for (const auto& [id, timeline] : *other_egos_) {
    if (id == spec_->ego || timeline.empty() || standsAsPlanned(id, timeline)) continue;
    if (std::any_of(around.begin(), around.end(), [&](const MovingVehicle& v) { return v.id == id; })) continue;
    MovingVehicle v{id, timeline.front().footprint, 0.0, 0.0};
    v.planned = timelineFor(id, timeline);
    around.push_back(std::move(v));
  }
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
  // Nor farther back than its lane's start: SUMO keeps the lanes a vehicle's
  // back reaches into, and for one moved there and shortened at once it
  // lost track of them (an internal lane of a junction) and aborted.
  const double along = lane->along({front.x, front.y});
  const double to_lane_start = lane->origin_pos_m + along - kBackOffLaneStart_m;
  return std::clamp(std::min(along - rear, to_lane_start), 0.1, car.length_m());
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

void ManeuverExecutor::recordStep(RunStep& step, bool maneuvering) {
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
  std::vector<MovingVehicle> with_egos = around;  // and the hypark cars SUMO does not have
  useOtherEgos(with_egos);
  collisions_.checkOwn(hit, ego, with_egos, outcome, step);
  traffic_cost_.afterStep(*sumo_, footprintCentre(ego), around);
  traffic_cost_.writeTo(outcome);
  collisions_.countSumo(sumo_->collisions(), spec_->ego, outcome, step,
                        [this](const std::string& id) { return isOtherEgo(id); });
  step.nearby = asNearby(with_egos);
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
    // Over a lane the traffic uses (not its own): how deep, how long, how long in a row.
    const double reach = deepestIntrusion_m(world_->live_lanes, ego);
    outcome.live_lane_intrusion_m = std::max(outcome.live_lane_intrusion_m, reach);
    live_lane_run_s_ = reach > 0.0 ? live_lane_run_s_ + dt_ : 0.0;
    if (reach > 0.0) outcome.live_lane_s += dt_;
    outcome.longest_live_lane_s = std::max(outcome.longest_live_lane_s, live_lane_run_s_);
  }
  observer_->onStep(step);
}

std::vector<TimedFootprint> ManeuverExecutor::egoTimeline(const Trajectory& go, std::size_t from,
                                                          double horizon_s) const {
  return timelineOf(go.points, from, horizon_s, ego_->car);
}

std::vector<TimedFootprint> ManeuverExecutor::stopTimeline(const Trajectory& go, std::size_t from, std::size_t ahead,
                                                           double path_s, double horizon_s) const {
  const std::vector<TrajectoryPoint>& pts = go.points;
  std::vector<TrajectoryPoint> driven(pts.begin() + static_cast<std::ptrdiff_t>(from),
                                      pts.begin() + static_cast<std::ptrdiff_t>(ahead) + 1);
  const TrajectoryPoint& last = pts[ahead];
  const Path rest = pathFrom(path_, path_s + last.s_m - pts[from].s_m);
  const Trajectory brake =
      brakeAlong(rest, last.speed_mps, kYieldBrakeFactor * spec_->execution.limits.accel_mps2, dt_);
  for (std::size_t i = 1; i < brake.points.size(); ++i) {
    TrajectoryPoint p = brake.points[i];
    p.t_s += last.t_s;
    driven.push_back(p);
  }
  return timelineOf(driven, 0, horizon_s, ego_->car);
}

bool ManeuverExecutor::forceGap(const std::vector<TimedFootprint>& go, std::vector<MovingVehicle>& around,
                                const PredictionMargins& margins, RunStep& step) {
  // Tried on copies first: nobody is held unless all of them can stop.
  std::vector<MovingVehicle> trial = around;
  std::vector<std::string> to_hold;
  for (std::optional<TimedConflict> c = firstTimedConflict(go, trial, margins); c;
       c = firstTimedConflict(go, trial, margins)) {
    const auto v = std::find_if(trial.begin(), trial.end(), [&](const MovingVehicle& m) { return m.id == c->id; });
    // Another car hypark drives yields on its own: it cannot be made to stop.
    if (v == trial.end() || !v->planned.empty() || std::find(to_hold.begin(), to_hold.end(), c->id) != to_hold.end())
      return false;
    FollowerHolds::predictBraking(*v, sumo_->decel(v->id));
    to_hold.push_back(c->id);
  }
  step.events.push_back("force_gap");
  for (const std::string& id : to_hold) followers_.holdYielding(id, around, step);
  return true;
}

std::optional<RunEnd> ManeuverExecutor::driveBeforeStep() {
  const ExecutionSettings& x = spec_->execution;
  const CarModel& car = ego_->car;
  RunOutcome& outcome = *outcome_;
  for (;;) {
    const double t = sumo_->time_s();
    if (t - start_t_ > x.max_maneuver_s)
      return RunEnd{RunStatus::Blocked, "the maneuver did not finish within " + std::to_string(x.max_maneuver_s) +
                                            " s of simulation time" +
                                            (blocker_.empty() ? "" : " (held by \"" + blocker_ + "\")")};
    if (simulationEndsBefore(t + dt_))
      return RunEnd{RunStatus::Error, "the simulation ends at t = " + std::to_string(end_s_) +
                                          " s (SUMO's end time) before the maneuver finished"};
    if (mode_ == Mode::Following && timed_.finished()) return finishDriving();

    step_ = RunStep{};
    RunStep& step = step_;
    held_by_.clear();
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
    auto around = vehiclesNear(*sumo_, {here.pose.x, here.pose.y}, predictionRadius_m(x.yield_horizon_s), spec_->ego,
                               world_->static_ids, !leaves_sumo_view, predictionRadius_m(x.yield_horizon_s));
    useOtherEgos(around);
    const std::vector<MovingVehicle> unheld = around;
    const Path rest = pathFrom(path_, timed_.pathS());
    followers_.update(around, leaves_sumo_view || backing_m > kBackingHold_m, here.pose, rest, step);
    const PredictionMargins margins = x.prediction();
    auto conflictOf = [&](const std::vector<TimedFootprint>& timeline) {
      return firstTimedConflict(timeline, around, margins);
    };
    // Going on: what it is driving, or, braking or holding, a fresh start from here.
    std::optional<Trajectory> fresh;
    if (mode_ != Mode::Following) try {
        fresh = timeParameterize(rest, ego_->limits, dt_, here.speed_mps);
      } catch (const std::invalid_argument&) {
        // Too fast to stop where the stretch ends: it keeps braking.
      }
    const Trajectory* go = mode_ == Mode::Following ? &timed_.trajectory : fresh ? &*fresh : nullptr;
    const std::size_t go_from = mode_ == Mode::Following ? timed_.index : 0;
    std::vector<TimedFootprint> go_timeline;
    if (go) go_timeline = egoTimeline(*go, go_from, x.yield_horizon_s);
    const std::vector<TimedFootprint> stop_timeline =
        go ? stopTimeline(*go, go_from, go_from, timed_.pathS(), x.yield_horizon_s)
           : timelineOf(timed_.trajectory.points, timed_.index, x.yield_horizon_s, car);
    stop_envelope_ = stop_timeline;
    // A driver made to stop for the ego goes on once it could not meet it any more.
    followers_.releaseYielding(
        [&](const std::string& id) {
          for (const MovingVehicle& v : unheld)
            if (v.id == id)
              return !firstTimedConflict(go_timeline, {v}, margins) && !firstTimedConflict(stop_timeline, {v}, margins);
          return true;
        },
        step.events);
    std::optional<TimedConflict> go_conflict;
    if (go) go_conflict = conflictOf(go_timeline);
    std::optional<std::string> conflict;
    std::string conflict_kind;
    if (go && go_conflict) {
      // The gap does not cover what lies ahead. Drive on while it could
      // still stop clear of everyone a little farther on (up to the edge of
      // the lane it must wait to enter, not into it); else stop here.
      const std::size_t ahead = std::min(go_from + (mode_ == Mode::Following ? 1 : kCreepSteps), go->points.size() - 1);
      const bool approach =
          ahead > go_from && !conflictOf(stopTimeline(*go, go_from, ahead, timed_.pathS(), x.yield_horizon_s));
      if (approach) {
        // Goes on: nothing to do.
      } else if (!conflictOf(stop_timeline)) {
        if (waiting_s_ >= x.force_gap_after_s && forceGap(go_timeline, around, margins, step)) {
          waiting_s_ = 0.0;
        } else {
          conflict = go_conflict->id;
          conflict_kind = leaves_sumo_view ? "reach, leaving SUMO's view" : "reach";
        }
      } else if (isOtherEgo(go_conflict->id)) {
        // Another car hypark drives sees this one's timeline and keeps out of
        // it; holding it is not this one's to do, so this one waits too and
        // a deadlock between the two is the lot's to break.
        conflict = go_conflict->id;
        conflict_kind = "hypark car";
      } else {
        // Standing here is in someone's way already: a driver that does not
        // see the ego would drive into it. So the ego goes on and clears the
        // way ("don't stop in the junction"), and the drivers about to meet
        // it stop, as real ones seeing it would.
        if (committed_to_ != go_conflict->id) step.events.push_back("commit " + go_conflict->id);
        committed_to_ = go_conflict->id;
        for (std::optional<TimedConflict> c = go_conflict; c && !followers_.yielding().count(c->id);
             c = conflictOf(go_timeline))
          followers_.holdYielding(c->id, around, step);
      }
    } else if (!go) {
      conflict = blocker_.empty() ? std::string("its own speed") : blocker_;
      conflict_kind = "braking";
    }
    // In SUMO's view a follower keeps its gap to the ego's rear along the
    // lane; backing into that gap is a collision to SUMO even where the
    // footprints stay apart.
    if (!conflict)
      for (const MovingVehicle& v : around) {
        if (!v.planned.empty()) continue;  // a hypark car: not a SUMO driver keeping its gap
        const std::pair<std::string, double> leader = sumo_->leader(v.id, kNearbyRadius_m);
        // getLeader's gap leaves out the follower's minGap; a collision is
        // the bumpers meeting (--collision.mingap-factor 0).
        if (leader.first == spec_->ego && backing_m > leader.second + sumo_->minGap(v.id) - x.yield_margin_m) {
          conflict = v.id;
          conflict_kind = "lane gap";
          break;
        }
      }

    if (conflict) {
      if (mode_ == Mode::Following) {
        step.events.push_back("yield " + *conflict + " (" + conflict_kind + ")");
        if (here.speed_mps > 0) {
          timed_ = {brakeAlong(rest, here.speed_mps, kYieldBrakeFactor * x.limits.accel_mps2, dt_), timed_.pathS(), 0};
          observer_->onTrajectory(t, timed_.trajectory);
          mode_ = Mode::Braking;
        } else {
          mode_ = Mode::Holding;
        }
      }
      blocker_ = *conflict;
      held_by_ = blocker_;
      outcome.yield_s += dt_;
      // Waiting for moving traffic is what a driver does; a vehicle that
      // stands in the way will not move off by itself, so only that counts
      // towards planning again.
      const auto blocking =
          std::find_if(around.begin(), around.end(), [&](const MovingVehicle& v) { return v.id == blocker_; });
      const bool standing_blocker =
          blocking == around.end() || std::hypot(blocking->vx_mps, blocking->vy_mps) < kStandingSpeed_mps;
      const bool standing = mode_ == Mode::Holding || (mode_ == Mode::Braking && timed_.finished());
      if (standing_blocker && standing) blocked_s_ += dt_;
      if (!standing_blocker && standing) waiting_s_ += dt_;
      if (blocked_s_ >= x.replan_after_s || replan_now_) {
        blocked_s_ = 0.0;
        replan_now_ = false;
        if (outcome.replans >= x.max_replans)
          return RunEnd{RunStatus::Blocked,
                        "still held by \"" + blocker_ + "\" after " + std::to_string(outcome.replans) + " replans"};
        ++outcome.replans;
        step.events.push_back("replan");
        // From where it stands, with the vehicles standing around it now as
        // obstacles; with no way around it keeps waiting on the old plan.
        if (std::optional<ManeuverPlan> again = replan_(here.pose)) {
          path_ = std::move(again->path);
          timed_ = {std::move(again->trajectory), 0.0, 0};
          mode_ = Mode::Following;
          blocker_.clear();
          // This iteration ends here: the next step carries what it did.
          pending_events_.insert(pending_events_.end(), step.events.begin(), step.events.end());
          continue;
        }
      }
    } else {
      blocked_s_ = 0.0;
      waiting_s_ = 0.0;
      if (mode_ != Mode::Following) {
        timed_ = {std::move(*fresh), timed_.pathS(), 0};
        mode_ = Mode::Following;
        observer_->onTrajectory(t, timed_.trajectory);
        if (timed_.finished()) return finishDriving();
      }
    }

    TrajectoryPoint next = here;
    if (mode_ == Mode::Holding || (mode_ == Mode::Braking && timed_.finished())) {
      next.speed_mps = 0.0;
      step.holding = true;
    } else {
      ++timed_.index;
      next = timed_.now();
      step.holding = mode_ == Mode::Braking;
    }
    command(next, step);
    return std::nullopt;
  }
}

void ManeuverExecutor::releaseDrivers() {
  // The maneuver is over: no step of it records these.
  std::vector<std::string> events;
  followers_.releaseYielding([](const std::string&) { return true; }, events);
  followers_.releaseAll(events);
}

std::optional<RunEnd> ManeuverExecutor::finishDriving() {
  outcome_->maneuver_s = sumo_->time_s() - start_t_;
  followers_.releaseYielding([](const std::string&) { return true; }, pending_events_);
  followers_.releaseAll(pending_events_);
  if (std::holds_alternative<ExitToLane>(spec_->goal)) {
    startHandBack();
    return handBackBeforeStep();
  }
  startHold();
  return holdBeforeStep();
}

void ManeuverExecutor::startHold() {
  phase_ = Phase::Holding;
  // Off every lane the ego vanishes unless commanded, so hypark keeps it in
  // its space for the rest of the run.
  hold_at_ = {0.0, ego_->goal.rear_axle, 0.0, timed_.now().gear, 0.0};
  hold_last_ = rearAxleFromSumo(sumo_->pose(spec_->ego), ego_->car);
  hold_until_s_ = sumo_->time_s() + spec_->execution.settle_s;
}

std::optional<RunEnd> ManeuverExecutor::holdBeforeStep() {
  if (sumo_->time_s() < hold_until_s_ - 1e-9 && !simulationEndsBefore(sumo_->time_s() + dt_)) {
    step_ = RunStep{};
    command(hold_at_, step_);
    return std::nullopt;
  }
  const ResolvedGoal& goal = ego_->goal;
  outcome_->final_pos_err_m = std::hypot(hold_last_.x - goal.rear_axle.x, hold_last_.y - goal.rear_axle.y);
  outcome_->final_heading_err_deg = headingErrorDeg(hold_last_.theta, goal.rear_axle.theta);
  return RunEnd{RunStatus::Parked, ""};
}

void ManeuverExecutor::startHandBack() {
  phase_ = Phase::HandedBack;
  SumoBridge& sumo = *sumo_;
  const std::string& ego = spec_->ego;
  const ResolvedGoal& goal = ego_->goal;
  const Pose2 last = rearAxleFromSumo(sumo.pose(ego), ego_->car);
  outcome_->final_pos_err_m = std::hypot(last.x - goal.rear_axle.x, last.y - goal.rear_axle.y);
  outcome_->final_heading_err_deg = headingErrorDeg(last.theta, goal.rear_axle.theta);
  handEgoBack(sumo, ego, ego_->route, ego_->car.length_m());
  hand_back_until_s_ = sumo.time_s() + spec_->execution.max_maneuver_s;
  hand_back_first_ = true;
  // Where the ego was last seen on its route. SUMO lists a vehicle it
  // vaporized or removed among the arrived ones too; only one that was at
  // (or one step from) the end of its route has really arrived.
  near_route_end_ = false;
  last_edge_ = sumo.roadID(ego);
}

std::optional<RunEnd> ManeuverExecutor::handBackBeforeStep() {
  if (!(sumo_->time_s() < hand_back_until_s_))
    return RunEnd{RunStatus::Blocked, "the ego did not complete its route within " +
                                          std::to_string(spec_->execution.max_maneuver_s) + " s after the hand-back"};
  // libsumo would step on past its end time; the run must not.
  if (simulationEndsBefore(sumo_->time_s() + dt_))
    return RunEnd{RunStatus::Error, "the simulation ends at t = " + std::to_string(end_s_) +
                                        " s (SUMO's end time) before the ego arrived after the hand-back"};
  return std::nullopt;
}

std::optional<RunEnd> ManeuverExecutor::handBackAfterStep() {
  SumoBridge& sumo = *sumo_;
  const std::string& ego = spec_->ego;
  RunOutcome& outcome = *outcome_;
  // SUMO's driver has the ego: steps are recorded, nothing is commanded.
  RunStep step;
  step.t_s = sumo.time_s();
  step.sumo_driven = true;
  if (hand_back_first_) {
    step.events = pending_events_;
    pending_events_.clear();
    step.events.push_back("hand_back");
  }
  hand_back_first_ = false;
  const auto arrived = sumo.arrivedIDs();
  if (std::find(arrived.begin(), arrived.end(), ego) != arrived.end()) {
    if (!near_route_end_)
      return RunEnd{RunStatus::Error,
                    egoLeft("on edge \"" + last_edge_ +
                            "\", short of the end of its route (SUMO removed it after the hand-back)")};
    step.arrived = true;
    step.events.push_back("arrived");
    observer_->onStep(step);
    return RunEnd{RunStatus::Exited, ""};
  }
  if (!sumo.hasVehicle(ego))
    return RunEnd{RunStatus::Error, egoLeft("without arriving (SUMO removed it after the hand-back)")};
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
    near_route_end_ = index == last_index || (index == last_index - 1 && left_on_lane <= step.speed_mps * dt_ + 1.0);
    if (index >= 0 && index <= last_index) last_edge_ = route[static_cast<std::size_t>(index)];
  }
  // SUMO's driver has this car now, but another car hypark still drives is
  // as before an interval of SUMO's lane however far across it stands: its
  // own check (which sees this car among its traffic) decides on contact.
  collisions_.countSumo(sumo.collisions(), ego, outcome, step,
                        [this](const std::string& id) { return isOtherEgo(id); });
  observer_->onStep(step);
  return std::nullopt;
}

}  // namespace hypark
