#pragma once

#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "collision/timed_conflict.h"
#include "scenario/run_observer.h"
#include "scenario/run_outcome.h"
#include "scenario/scenario_spec.h"
#include "sumo/collision_tally.h"
#include "sumo/follower_holds.h"
#include "sumo/lane_frame.h"
#include "sumo/run_planning.h"
#include "sumo/run_stop.h"
#include "sumo/run_world.h"
#include "sumo/take_over.h"
#include "sumo/traffic_cost.h"
#include "sumo/traffic_view.h"

namespace hypark {

/// How a run ended, as the executor sees it.
struct RunEnd {
  RunStatus status{RunStatus::Error};
  std::string reason;  ///< "" for none
};

/// Drives a planned maneuver through SUMO, one trajectory point per step:
/// moveToXY at the front-bumper pose (keepRoute 2), speed mode 0 and
/// setSpeed(|v|), with the ego's SUMO length set to what its footprint
/// covers along its lane. Before each step it predicts the vehicles around
/// and yields (brakes, holds, goes on once the way has been clear a while,
/// replans when blocked too long), holds the SUMO drivers that cannot see
/// the ego (FollowerHolds), and after it checks the reported pose for
/// collisions (hypark's and SUMO's) and records the step. At the goal it
/// holds the ego in its space (park in) or hands it back to SUMO's driver
/// until it arrives (park out).
///
/// Throws SumoError when SUMO loses the ego or refuses a command,
/// SumoCallError for a libsumo call SUMO refuses, StopRequested when the
/// run is asked to stop.
class ManeuverExecutor {
 public:
  /// Plans again from `from` (rear axle, standing): none when there is no way.
  using Replan = std::function<std::optional<ManeuverPlan>(const Pose2& from)>;

  /// `world` is read at every step (a replan replaces it); `outcome` gets the
  /// driven length, cusps, steps, collisions, yield and lane times.
  ManeuverExecutor(RunStepper& stepper, const ScenarioSpec& spec, const TakenOverEgo& ego, const RunWorld& world,
                   RunObserver& observer, RunOutcome& outcome, Replan replan);
  // Its FollowerHolds point at its LaneStrips.
  ManeuverExecutor(const ManeuverExecutor&) = delete;
  ManeuverExecutor& operator=(const ManeuverExecutor&) = delete;

  /// Drives `plan` (its first point is where the ego is) and what follows it
  /// to the end: start, then beforeStep, a simulation step and afterStep
  /// until one of them ends the run. Throws SumoError when the trajectory's
  /// step is not the simulation's.
  RunEnd run(const ManeuverPlan& plan);

  /// The same one step at a time, for a run that drives several cars in one
  /// simulation: start once, then around every simulation step beforeStep
  /// (decides and sends this step's command; the end, with nothing sent,
  /// when the run is over) and afterStep (reads the step back and records
  /// it; the end when that ends the run).
  void start(const ManeuverPlan& plan);
  std::optional<RunEnd> beforeStep();
  std::optional<RunEnd> afterStep();

  /// Over the executed poses, to the static world; infinity before the first.
  double minClearance_m() const { return min_clearance_m_; }

  /// Where the ego's body will be over the next `horizon_s` as it drives now
  /// (standing where it is when held, parked or handed back): what other
  /// cars hypark drives yield to.
  std::vector<TimedFootprint> timeline(double horizon_s) const;
  /// Still driving its maneuver (not parked, not handed back).
  bool driving() const { return phase_ == Phase::Driving; }
  /// The step recorded last (after afterStep).
  const RunStep& lastStep() const { return step_; }
  /// The vehicle it is held by this step, "" when it is not held.
  const std::string& heldBy() const { return held_by_; }
  /// Lets every driver it holds go. A maneuver that ends otherwise than by
  /// finishing (blocked, failed) must, or those drivers stand for good.
  void releaseDrivers();
  /// Before the next step: replan now, as if blocked long enough; `why`
  /// ("deadlock arr_1 arr_2") is an event of the next step recorded.
  void requestReplan(const std::string& why) {
    replan_now_ = true;
    pending_events_.push_back(why);
  }

  /// Where it would stand if it braked now, over `horizon_s`: what a car
  /// that has the way over this one keeps clear of (this one yields to it).
  std::vector<TimedFootprint> stopEnvelope(double horizon_s) const;

  /// Other cars hypark drives, by id: their timelines (see timeline()) replace
  /// SUMO's view of them in the yield check. Read at every step; may be null.
  /// `stops` (may be null): their stop envelopes (see stopEnvelope()), used
  /// instead for the cars `yields_to_this` names: those give way to this
  /// one, so it keeps out of where they could stop, not of all they plan.
  void setOtherEgos(const std::map<std::string, std::vector<TimedFootprint>>* others,
                    const std::map<std::string, std::vector<TimedFootprint>>* stops = nullptr,
                    std::function<bool(const std::string&)> yields_to_this = {}) {
    other_egos_ = others;
    other_stops_ = stops;
    yields_to_this_ = std::move(yields_to_this);
  }

 private:
  /// One timed stretch of driving: a trajectory over (what is left of) the
  /// current path, `s_offset` metres into it, and how far it has been driven.
  struct Timed {
    Trajectory trajectory;
    double s_offset{0.0};
    std::size_t index{0};
    const TrajectoryPoint& now() const { return trajectory.points[index]; }
    double pathS() const { return s_offset + now().s_m; }
    bool finished() const { return index + 1 >= trajectory.points.size(); }
  };

  enum class Phase { Driving, Holding, HandedBack };
  enum class Mode { Following, Braking, Holding };

  std::optional<RunEnd> driveBeforeStep();
  /// Done driving: the hold at the goal (park in) or the hand-back (park out).
  std::optional<RunEnd> finishDriving();
  void startHold();
  std::optional<RunEnd> holdBeforeStep();
  void startHandBack();
  std::optional<RunEnd> handBackBeforeStep();
  std::optional<RunEnd> handBackAfterStep();
  /// Other cars hypark drives in `around` get their own timelines.
  void useOtherEgos(std::vector<MovingVehicle>& around) const;
  bool isOtherEgo(const std::string& id) const;
  /// Waited long enough: makes the drivers the `go` timeline would meet
  /// stop for the ego, when every one of them can (braking at its own
  /// deceleration); false, and nobody held, when one cannot.
  bool forceGap(const std::vector<TimedFootprint>& go, std::vector<MovingVehicle>& around,
                const PredictionMargins& margins, RunStep& step);
  /// The ego's footprints over `horizon_s` driving `go` from point `from` on.
  std::vector<TimedFootprint> egoTimeline(const Trajectory& go, std::size_t from, double horizon_s) const;
  /// The same up to point `ahead`, then braking to a stop along the path
  /// (`path_s` is where point `from` is on it) and standing there.
  std::vector<TimedFootprint> stopTimeline(const Trajectory& go, std::size_t from, std::size_t ahead, double path_s,
                                           double horizon_s) const;
  void command(const TrajectoryPoint& p, RunStep& step);
  double sumoBodyLength(const SumoPose& front, const Pose2& rear_axle);
  void recordStep(RunStep& step, bool maneuvering);
  std::string egoLeft(const std::string& when) const;
  bool simulationEndsBefore(double t_s) const;

  RunStepper* stepper_;
  SumoBridge* sumo_;
  const ScenarioSpec* spec_;
  const TakenOverEgo* ego_;
  const RunWorld* world_;
  RunObserver* observer_;
  RunOutcome* outcome_;
  Replan replan_;
  double dt_;
  double end_s_;  // SUMO's end time (sumocfg <end> or --end), < 0 for none

  LaneStrips lanes_;
  LaneFrames lane_frames_;
  FollowerHolds followers_;
  CollisionTally collisions_;
  TrafficCostTally traffic_cost_;
  double live_lane_run_s_{0.0};  // in a live lane without a break, up to now
  Path path_;
  Timed timed_;
  double min_clearance_m_{std::numeric_limits<double>::infinity()};
  bool resumed_{false};
  double sumo_length_m_;
  std::optional<Pose2> last_driven_;  // for the driven length and gear changes
  Gear driven_gear_{Gear::Forward};
  bool driven_moved_{false};
  std::string committed_to_;                 // the vehicle the ego is clearing the way for
  std::vector<std::string> pending_events_;  // for the next commanded step

  Phase phase_{Phase::Driving};
  RunStep step_;  // the step between beforeStep and afterStep
  // Driving:
  Mode mode_{Mode::Following};
  double blocked_s_{0.0};
  double waiting_s_{0.0};  // held in a row for moving traffic
  std::string blocker_;
  double start_t_{0.0};
  std::string held_by_;
  // Holding at the goal:
  TrajectoryPoint hold_at_;
  Pose2 hold_last_;
  double hold_until_s_{0.0};
  // Handed back:
  double hand_back_until_s_{0.0};
  bool hand_back_first_{true};
  bool near_route_end_{false};  // last seen at (or one step from) the end of its route
  std::string last_edge_;

  const std::map<std::string, std::vector<TimedFootprint>>* other_egos_{nullptr};
  const std::map<std::string, std::vector<TimedFootprint>>* other_stops_{nullptr};
  std::function<bool(const std::string&)> yields_to_this_;
  std::vector<TimedFootprint> stop_envelope_;  // from the last driving step's yield check
  bool replan_now_{false};
};

}  // namespace hypark
