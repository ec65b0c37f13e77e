#include "sumo/lot_run.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "core/sample_quantile.h"
#include "plan/roadmap_library.h"
#include "sumo/ego_car.h"
#include "sumo/ego_commands.h"
#include "sumo/goal_resolution.h"
#include "sumo/maneuver_executor.h"
#include "sumo/run_inputs.h"
#include "sumo/run_planning.h"
#include "sumo/sumo_bridge.h"
#include "sumo/sumo_pose.h"
#include "sumo/take_over.h"
#include "sumo/traffic_view.h"
#include "sumo/wait_rings.h"
#include "sumo/world_extraction.h"

namespace hypark {

namespace {

/// Below this a vehicle stands.
constexpr double kStandingSpeed_mps = 0.1;
/// A car that could not plan its way out tries again this often.
constexpr double kRetryPlan_s = 2.0;
/// Out of the lot: the exit point lies this far along the lane past the lot
/// (or on the next edge of the route when the lane ends sooner).
constexpr double kExitAhead_m = 10.0;

/// A parked car is watched standing this long, then taken out of SUMO until it leaves.
constexpr double kParkedSettle_s = 1.0;
// A car SUMO parked is taken over this long before its stop ends: SUMO must
// not end the stop itself (see takeOverParked).
constexpr double kParkedTakeOverLead_s = 1.0;

enum class Stage { ParkingIn, Standing, Reappearing, ParkingOut, WaitingToLeave, Done };

/// A car hypark drives in the lot.
struct LotCar {
  std::string id;
  int order{0};
  std::string area;
  int lot{-1};
  ScenarioSpec spec;  // ego = id; the goal of the maneuver it drives now
  TakenOverEgo ego;
  std::vector<std::string> route;  // SUMO's route when hypark first took it over
  std::string vtype;               // its vType then (hypark's setLength makes SUMO copy it)
  double stay_s{0.0};              // how long it stands once parked
  double stand_until_s{0.0};
  int reappearances{0};
  std::unique_ptr<RunPlanner> planner;
  std::unique_ptr<ManeuverExecutor> executor;
  RunOutcome outcome;
  Stage stage{Stage::ParkingIn};
  std::string kind;
  double retry_at_s{0.0};
  Pose2 standing_at;  // WaitingToLeave: where it is held
  double held_run_s{0.0};
  double mutual_wait_s{0.0};
};

/// The lots of `area` in SUMO's order that no standing vehicle covers and no
/// hypark car has taken: the first one, or -1.
int firstFreeLot(const SumoBridge& sumo, const ParkingAreaXml& area, const CarModel& car, const std::string& self,
                 const std::set<int>& taken) {
  WorldExtractionOptions o;
  o.ego_id = self;
  const WorldSpec now = extractWorld(sumo, o);
  const LaneGeometry lane = laneGeometry(sumo, area.lane);
  for (int i = 0; i < area.lotCount(); ++i) {
    if (taken.count(i)) continue;
    const Footprint lot = car.footprint(rearAxleFromSumo(parkedFrontPose(area, i, lane), car));
    if (!carCovering(now.obstacles, lot)) return i;
  }
  return -1;
}

class LotRun {
 public:
  LotRun(const ScenarioSpec& spec, const RunInputs& inputs, SumoBridge& sumo, RunStepper& stepper,
         RunObserver& observer, const RunStop& stop, const RunRoadmaps& roadmaps)
      : spec_(spec),
        inputs_(inputs),
        sumo_(sumo),
        stepper_(stepper),
        observer_(observer),
        stop_(stop),
        dt_(sumo.stepLength_s()),
        managed_(spec.managed_parking_areas.begin(), spec.managed_parking_areas.end()),
        roadmaps_{roadmaps.library ? roadmaps.library : &own_roadmaps_, roadmaps.required_file} {
    for (const ParkingAreaXml& a : inputs.areas)
      if (managed_.count(a.id)) lot_lanes_.push_back(a.lane);
    for (const RouteVehicle& v : inputs.vehicles) parked_until_[v.id] = v.parked_until_s;
  }

  LotOutcome run() {
    const double end_s = sumo_.endTime_s();
    try {
      for (;;) {
        if (end_s > 0 && sumo_.time_s() + dt_ > end_s + 1e-9) break;
        if (sumo_.expectedVehicles() == 0 && hidden_cars_.empty()) break;
        takeOvers();
        beforeStep();
        breakDeadlocks();
        stepper_.step();
        afterStep();
        tallyLot();
      }
      out_.status = RunStatus::Parked;
    } catch (const StopRequested& e) {
      out_.status = RunStatus::Interrupted;
      out_.reason = e.reason;
    } catch (const SumoCallError& e) {
      out_.status = RunStatus::Error;
      out_.reason = std::string("SUMO: ") + e.what();
    } catch (const SumoError& e) {
      out_.status = RunStatus::Error;
      out_.reason = e.what();
    }
    // Whatever still runs ends with the run.
    for (auto& car : cars_)
      if (car->stage == Stage::ParkingIn || car->stage == Stage::ParkingOut)
        end(*car,
            {out_.status == RunStatus::Parked ? RunStatus::Blocked : out_.status,
             out_.status == RunStatus::Parked ? "the simulation ended before the maneuver finished" : out_.reason});
    summarize();
    return out_;
  }

 private:
  bool managedStop(const std::string& id, SumoStop* stop) const {
    const std::vector<SumoStop> stops = sumo_.stops(id);
    if (stops.empty() || !managed_.count(stops.front().parking_area)) return false;
    if (stop) *stop = stops.front();
    return true;
  }

  const ParkingAreaXml& area(const std::string& id) const {
    return *std::find_if(inputs_.areas.begin(), inputs_.areas.end(),
                         [&](const ParkingAreaXml& a) { return a.id == id; });
  }

  std::set<int> takenLots(const std::string& area_id) const {
    std::set<int> taken;
    for (const auto& car : cars_)
      if (car->area == area_id && car->lot >= 0 && car->stage != Stage::Done && car->kind == "park_in")
        taken.insert(car->lot);
    return taken;
  }

  /// New cars to drive: those coming up to a managed stop, and those whose
  /// parking there (SUMO's own, from the start) is about to end.
  void takeOvers() {
    const double now = sumo_.time_s();
    for (const std::string& id : sumo_.vehicleIDs()) {
      if (handled_.count(id) || others_.count(id)) continue;
      SumoStop stop;
      if (!managedStop(id, &stop)) {
        others_.insert(id);
        continue;
      }
      if (sumo_.isParked(id)) {
        const auto until = parked_until_.find(id);
        const double leaves = until == parked_until_.end() ? stop.until_s : until->second;
        if (std::isfinite(leaves) && leaves >= 0 && now + kParkedTakeOverLead_s >= leaves - 1e-9)
          takeOverParked(id, stop);
        continue;
      }
      const std::string edge = stop.lane.substr(0, stop.lane.rfind('_'));
      const double d = sumo_.drivingDistance(id, edge, stop.end_pos_m);
      // A car inserted at its stop (departPos="stop") stands there a step
      // before SUMO parks it: it is SUMO's to park, not an arrival.
      if (d < 1.0 && sumo_.speed(id) < kStandingSpeed_mps) continue;
      if (d >= 0 && d <= spec_.take_over_distance_m) takeOverArriving(id, stop);
    }
  }

  LotCar& newCar(const std::string& id, const std::string& area_id) {
    handled_.insert(id);
    auto car = std::make_unique<LotCar>();
    car->id = id;
    car->order = static_cast<int>(cars_.size());
    car->area = area_id;
    car->spec = spec_;
    car->spec.ego = id;
    car->spec.managed_parking_areas.clear();
    cars_.push_back(std::move(car));
    return *cars_.back();
  }

  void takeOverArriving(const std::string& id, const SumoStop& stop) {
    const ParkingAreaXml& a = area(stop.parking_area);
    const CarModel car_model = egoCarModel(sumo_, id);
    const int lot = firstFreeLot(sumo_, a, car_model, id, takenLots(a.id));
    if (lot < 0) {
      // No lot for it: SUMO drives it past (without its stop) and out.
      handled_.insert(id);
      ++out_.refused;
      sumo_.removeNextStop(id);
      return;
    }
    LotCar& car = newCar(id, a.id);
    car.lot = lot;
    car.kind = "park_in";
    car.spec.goal = ParkInGoal{a.id, lot};
    // It stands for its stop's duration (or until its end) once parked.
    const double now = sumo_.time_s();
    car.stay_s = stop.duration_s >= 0 ? stop.duration_s : (stop.until_s >= 0 ? std::max(0.0, stop.until_s - now) : 0.0);
    car.spec.execution.settle_s = std::min(car.stay_s, kParkedSettle_s);
    car.vtype = sumo_.vehicleTypeID(id);
    sumo_.removeNextStop(id);  // hypark parks it: SUMO must not stop it on the lane
    start(car);
  }

  /// A car SUMO parked leaves its parking the way one hypark parked does:
  /// out of SUMO and back in its space at the next step (reappear), then
  /// planned out. Resumed and moved by hypark in its parking instead, SUMO
  /// at times also put it back on its lane itself: it was then listed on two
  /// lanes, drove at twice its speed and SUMO aborted (an assertion in
  /// MSLane::executeMovements) when it passed the end of one of them.
  void takeOverParked(const std::string& id, const SumoStop& stop) {
    LotCar& car = newCar(id, stop.parking_area);
    car.vtype = sumo_.vehicleTypeID(id);
    car.kind = "park_out";
    car.spec.goal = exitGoal(sumo_.pose(id), sumo_.route(id));
    try {
      car.ego = takeOverEgo(sumo_, car.spec, inputs_.areas, inputs_.desired_max_speeds);
    } catch (const SumoInputError& e) {
      car.stage = Stage::ParkingOut;
      end(car, {RunStatus::Error, e.what()});
      return;
    }
    car.route = car.ego.route;
    car.ego.goal.rear_axle = car.ego.start;  // where it parked: what reappear() puts it back at
    hide(car);
    // Back at the next step: SUMO frees the id in the step that removes it.
    car.stand_until_s = sumo_.time_s() + 2 * dt_;
  }

  /// Out of the lot onto the lane it parked from, past its lot; the next
  /// edge of its route when the lane ends sooner.
  ExitToLane exitGoal(const SumoPose& parked_front, const std::vector<std::string>& route) const {
    const SumoRoadPosition at = sumo_.convertRoad({parked_front.x, parked_front.y});
    const std::string lane = at.edge_id + "_0";
    const double length = sumo_.laneLength(lane);
    if (at.pos_m + kExitAhead_m <= length - 1.0) return {lane, at.pos_m + kExitAhead_m};
    const auto here = std::find(route.begin(), route.end(), at.edge_id);
    if (here != route.end() && here + 1 != route.end()) {
      const std::string next = *(here + 1) + "_0";
      return {next, std::min(kExitAhead_m, std::max(0.0, sumo_.laneLength(next) - 1.0))};
    }
    return {lane, std::max(0.0, length - 1.0)};
  }

  /// Takes the car over for its maneuver, plans it and starts driving it.
  void start(LotCar& car) {
    observer_.onVehicle(car.id);
    car.outcome = RunOutcome{};
    car.outcome.goal_kind = goalKind(car.spec.goal);
    car.outcome.take_over_s = sumo_.time_s();
    try {
      if (car.route.empty()) {
        car.ego = takeOverEgo(sumo_, car.spec, inputs_.areas, inputs_.desired_max_speeds);
      } else {
        // Out of the space hypark parked it in: the same car (its vType's
        // length in SUMO now is what hypark set), standing where it stands.
        TakenOverEgo& ego = car.ego;
        ego.goal = resolveGoal(sumo_, car.spec.goal, inputs_.areas, ego.car);
        ego.was_parked = false;
        ego.lane_id = sumo_.laneID(car.id);
        ego.start_sumo = sumo_.pose(car.id);
        ego.start = rearAxleFromSumo(ego.start_sumo, ego.car);
        ego.speed_mps = 0.0;
      }
    } catch (const SumoInputError& e) {
      end(car, {RunStatus::Error, e.what()});
      return;
    }
    if (car.route.empty()) car.route = car.ego.route;
    car.ego.route = car.route;
    TakenOverEgo& ego = car.ego;
    observer_.onTakeOver({car.outcome.take_over_s, ego.car, ego.start, ego.start_sumo, ego.speed_mps, ego.was_parked,
                          ego.goal.rear_axle, ego.goal.front, ego.goal.description});
    car.planner =
        std::make_unique<RunPlanner>(sumo_, car.spec, inputs_.areas, car.ego, observer_, stop_.cancel_planning);
    car.planner->setHiddenCars(&hidden_cars_);
    car.planner->useRoadmaps(roadmaps_);
    roadmaps_.required_file.clear();  // the first plan checks the file; later cars' worlds differ
    const std::optional<ManeuverPlan> plan = car.planner->plan(ego.start, ego.speed_mps, car.outcome);
    if (!plan) {
      planFailed(car);
      return;
    }
    drive(car, *plan);
  }

  /// Starts driving `plan`, replanning with the car's planner when blocked.
  void drive(LotCar& car, const ManeuverPlan& plan) {
    LotCar* c = &car;
    car.executor = std::make_unique<ManeuverExecutor>(stepper_, car.spec, car.ego, car.planner->world(), observer_,
                                                      car.outcome, [this, c](const Pose2& from) {
                                                        observer_.onVehicle(c->id);
                                                        return c->planner->plan(from, 0.0, c->outcome);
                                                      });
    // The way goes by arrival: a car keeps out of the plans of those taken
    // over before it, and of where the later ones could still stop.
    car.executor->setOtherEgos(&timelines_, &stop_envelopes_,
                               [this, c](const std::string& id) { return hasWayOver(*c, id); });
    car.executor->start(plan);
  }

  /// No plan: a car coming in is left to SUMO (it drives on); one leaving
  /// waits where it stands and tries again.
  void planFailed(LotCar& car) {
    if (car.kind == "park_out") {
      car.stage = Stage::WaitingToLeave;
      car.standing_at = car.ego.start;
      car.retry_at_s = sumo_.time_s() + kRetryPlan_s;
      ++car.outcome.replans;
      return;
    }
    end(car, {RunStatus::NoPlan, ""});
  }

  void beforeStep() {
    for (auto& owned : cars_) {
      LotCar& car = *owned;
      if (car.stage == Stage::Done) continue;
      observer_.onVehicle(car.id);
      if (car.stage == Stage::Standing) {
        if (sumo_.time_s() + dt_ >= car.stand_until_s - 1e-9) reappear(car);
        continue;
      }
      if (car.stage == Stage::Reappearing) {
        std::erase_if(hidden_cars_, [&](const Obstacle& o) { return o.id == car.id; });
        car.kind = "park_out";
        car.stage = Stage::ParkingOut;
        // start() makes the exit the goal: where it stands is the lot it parked in.
        const Pose2 parked_at = car.ego.goal.rear_axle;
        car.spec.goal = exitGoal(sumoFromRearAxle(parked_at, car.ego.car), car.route);
        start(car);
        if (car.stage == Stage::WaitingToLeave) {
          car.standing_at = parked_at;
          waitToLeave(car);
        } else if (car.stage == Stage::ParkingOut && car.executor) {
          if (std::optional<RunEnd> e = car.executor->beforeStep()) end(car, *e);
        }
        publish(car);
        continue;
      }
      if (car.stage == Stage::WaitingToLeave) {
        waitToLeave(car);
        publish(car);
        continue;
      }
      endOnSumoFailure(car, [&] {
        if (std::optional<RunEnd> e = car.executor->beforeStep()) end(car, *e);
      });
      publish(car);
    }
  }

  /// Whether `car` has the way over the hypark car `other`: its maneuver
  /// was taken over first.
  bool hasWayOver(const LotCar& car, const std::string& other) const {
    const auto it = std::find_if(cars_.begin(), cars_.end(), [&](const auto& o) { return o->id == other; });
    if (it == cars_.end()) return false;
    const LotCar& o = **it;
    if (car.outcome.take_over_s != o.outcome.take_over_s) return car.outcome.take_over_s < o.outcome.take_over_s;
    return car.order < o.order;
  }

  /// What the other cars yield to: its timed plan, or where it stands; and
  /// where it could still stop, for those it gives way to.
  void publish(const LotCar& car) {
    const double horizon_s = spec_.execution.yield_horizon_s;
    if (car.executor && (car.stage == Stage::ParkingIn || car.stage == Stage::ParkingOut)) {
      timelines_[car.id] = car.executor->timeline(horizon_s);
      stop_envelopes_[car.id] = car.executor->stopEnvelope(horizon_s);
      return;
    }
    stop_envelopes_.erase(car.id);
    if (car.stage == Stage::WaitingToLeave)
      timelines_[car.id] = {{0.0, car.ego.car.footprint(car.standing_at)}};
    else if (car.stage == Stage::Standing || car.stage == Stage::Reappearing)
      timelines_[car.id] = {{0.0, car.ego.car.footprint(car.ego.goal.rear_axle)}};
    else
      timelines_.erase(car.id);
  }

  /// Parked: SUMO would see the car on the aisle's lane (its bumper is
  /// within reach of it) and its drivers queue behind or "collide" with it
  /// there. So it stands outside SUMO, an obstacle to hypark's plans only.
  void hide(LotCar& car) {
    sumo_.removeVehicle(car.id);
    Obstacle body{.kind = ObstacleKind::Car, .id = car.id, .points = {}, .width_m = 0.0};
    const Footprint f = car.ego.car.footprint(car.ego.goal.rear_axle);
    body.points.assign(f.begin(), f.end());
    hidden_cars_.push_back(std::move(body));
    car.stage = Stage::Standing;
    car.stand_until_s = sumo_.time_s() + std::max(0.0, car.stay_s - kParkedSettle_s);
    publish(car);
  }

  /// Its stay is over: back into SUMO in its space (inserted at the next
  /// step, exactly there), on the rest of its route from the lot's edge.
  void reappear(LotCar& car) {
    const SumoPose front = sumoFromRearAxle(car.ego.goal.rear_axle, car.ego.car);
    const SumoRoadPosition at = sumo_.convertRoad({front.x, front.y});
    auto from = std::find(car.route.begin(), car.route.end(), at.edge_id);
    if (from == car.route.end()) from = car.route.begin();
    const std::vector<std::string> rest(from, car.route.end());
    sumo_.addVehicle(car.id, "hypark_out_" + car.id + "_" + std::to_string(car.reappearances++), rest, car.vtype);
    sumo_.moveToXY(car.id, front);
    car.stage = Stage::Reappearing;
  }

  /// Runs `f` for one car: SUMO losing or refusing it ends its maneuver
  /// (status error), not the run.
  template <typename F>
  void endOnSumoFailure(LotCar& car, F&& f) {
    try {
      f();
    } catch (const SumoError& e) {
      end(car, {RunStatus::Error, e.what()});
    } catch (const SumoCallError& e) {
      end(car, {RunStatus::Error, std::string("SUMO: ") + e.what()});
    }
  }

  /// Held in its space, it tries to plan its way out every kRetryPlan_s.
  void waitToLeave(LotCar& car) {
    if (sumo_.time_s() + 1e-9 >= car.retry_at_s) {
      car.retry_at_s = sumo_.time_s() + kRetryPlan_s;
      const std::optional<ManeuverPlan> plan = car.planner->plan(car.standing_at, 0.0, car.outcome);
      if (plan) {
        drive(car, *plan);
        car.stage = Stage::ParkingOut;
        if (std::optional<RunEnd> e = car.executor->beforeStep()) end(car, *e);
        return;
      }
      if (car.outcome.replans > spec_.execution.max_replans) {
        end(car, {RunStatus::NoPlan, car.outcome.reason});
        return;
      }
    }
    double length = car.ego.car.length_m();
    sendEgoCommand(sumo_, car.id, {sumoFromRearAxle(car.standing_at, car.ego.car), 0.0, length, false}, length);
  }

  void afterStep() {
    for (auto& owned : cars_) {
      LotCar& car = *owned;
      if (car.stage != Stage::ParkingIn && car.stage != Stage::ParkingOut) continue;
      observer_.onVehicle(car.id);
      endOnSumoFailure(car, [&] {
        if (std::optional<RunEnd> e = car.executor->afterStep()) end(car, *e);
      });
      if (car.executor && !car.executor->heldBy().empty()) {
        car.held_run_s += dt_;
        out_.longest_hold_s = std::max(out_.longest_hold_s, car.held_run_s);
      } else {
        car.held_run_s = 0.0;
      }
    }
  }

  /// Cars held by each other in a ring for kDeadlockWait_s: the latest
  /// arrival of the ring plans again (with the others standing as obstacles).
  void breakDeadlocks() {
    std::map<std::string, std::string> held_by;
    std::map<std::string, LotCar*> driving;
    for (auto& car : cars_)
      if (car->executor && (car->stage == Stage::ParkingIn || car->stage == Stage::ParkingOut)) {
        held_by[car->id] = car->executor->heldBy();
        driving[car->id] = car.get();
      }
    const std::map<std::string, std::set<std::string>> rings = waitRings(held_by);
    for (auto& [id, car] : driving) car->mutual_wait_s = rings.count(id) ? car->mutual_wait_s + dt_ : 0.0;
    std::set<std::string> broken;
    for (const auto& [id, ring] : rings) {
      if (broken.count(id)) continue;
      LotCar* latest = nullptr;
      double waited = 0.0;
      for (const std::string& m : ring) {
        LotCar* c = driving.at(m);
        waited = std::max(waited, c->mutual_wait_s);
        if (!latest || c->order > latest->order) latest = c;
      }
      broken.insert(ring.begin(), ring.end());
      if (waited < kDeadlockWait_s) continue;
      ++out_.deadlocks;
      for (const std::string& m : ring) driving.at(m)->mutual_wait_s = 0.0;
      std::string why = "deadlock";  // the ring's members, this car among them
      for (const std::string& m : ring) why += " " + m;
      latest->executor->requestReplan(why);
    }
  }

  /// A maneuver ended: its outcome is reported, and a car that parked in
  /// plans its way out at once (its stand was the executor's hold).
  void end(LotCar& car, RunEnd e) {
    RunOutcome& o = car.outcome;
    o.status = e.status;
    if (!e.reason.empty()) o.reason = e.reason;
    if (succeeded(e.status) && (o.collisions_hypark > 0 || o.collisions_sumo > 0)) {
      o.status = RunStatus::Collision;
      o.reason = std::to_string(o.collisions_hypark) + " collision(s) by hypark's checker, " +
                 std::to_string(o.collisions_sumo) + " reported by SUMO";
    }
    const double clearance = car.executor ? car.executor->minClearance_m() : 0.0;
    o.min_clearance_m = std::isfinite(clearance) ? clearance : 0.0;
    observer_.onVehicle(car.id);
    observer_.onOutcome(o);
    out_.maneuvers.push_back({car.id, car.kind, o});
    const bool parked_in = car.kind == "park_in" && (e.status == RunStatus::Parked);
    if (car.executor) try {
        car.executor->releaseDrivers();
      } catch (const SumoCallError&) {
        // Refused for one SUMO lost meanwhile: nobody left to let go.
      }
    if (!succeeded(e.status)) takeOut(car);
    car.executor.reset();
    timelines_.erase(car.id);
    stop_envelopes_.erase(car.id);
    if (!parked_in) {
      car.stage = Stage::Done;
      return;
    }
    hide(car);
  }

  /// A car hypark stops driving before its maneuver is done, off the lanes
  /// or across them mid-maneuver: SUMO's driver cannot take it from there
  /// (SUMO aborts on some), so it is taken out of the simulation, as SUMO
  /// teleports a car that is stuck. One never commanded (no plan) or
  /// already handed back stays SUMO's.
  void takeOut(LotCar& car) {
    if (!car.executor || !car.executor->driving() || !sumo_.hasVehicle(car.id)) return;
    sumo_.removeVehicle(car.id);
  }

  /// The lot's figures of this step.
  void tallyLot() {
    bool blocked = false;
    for (const auto& car : cars_)
      if (car->executor && car->executor->driving())
        blocked = blocked || coversLotLane(car->ego.car.footprint(car->executor->lastStep().reported));
    if (blocked) out_.aisle_blocked_s += dt_;
    int queue = 0;
    for (const std::string& id : sumo_.vehicleIDs()) {
      if (timelines_.count(id) || sumo_.isParked(id)) continue;
      if (sumo_.speed(id) < kStandingSpeed_mps && !sumo_.laneID(id).empty()) ++queue;
      if (others_.count(id) && !handled_.count(id)) through_loss_[id] = sumo_.timeLoss(id);
    }
    out_.max_queue = std::max(out_.max_queue, queue);
    for (const SumoCollision& c : sumo_.collisions())
      if (timelines_.count(c.collider) && timelines_.count(c.victim))
        lane_overlaps_.insert(std::min(c.collider, c.victim) + " " + std::max(c.collider, c.victim));
  }

  bool coversLotLane(const Footprint& f) {
    if (!lot_strips_) {
      std::vector<Point2> pts;
      for (const std::string& l : lot_lanes_)
        for (const Point2& p : sumo_.laneShape(l)) pts.push_back(p);
      Point2 c{0, 0};
      for (const Point2& p : pts) c = {c.x + p.x / pts.size(), c.y + p.y / pts.size()};
      double r = 0;
      for (const Point2& p : pts) r = std::max(r, std::hypot(p.x - c.x, p.y - c.y));
      lot_strips_.emplace(sumo_, c, r + 5.0);
    }
    return lot_strips_->covers(f);
  }

  void summarize() {
    std::vector<double> times;
    for (const LotManeuver& m : out_.maneuvers) {
      if (succeeded(m.outcome.status)) {
        ++out_.maneuvers_done;
        times.push_back(m.outcome.maneuver_s);
      } else {
        ++out_.maneuvers_failed;
      }
      out_.collisions_hypark += m.outcome.collisions_hypark;
      out_.collisions_sumo += m.outcome.collisions_sumo;
      out_.plan_ms += m.outcome.plan_ms;
    }
    if (!times.empty()) {
      out_.median_maneuver_s = sampleQuantile(times, 0.5);
      out_.max_maneuver_s = *std::max_element(times.begin(), times.end());
    }
    for (const auto& [id, loss] : through_loss_) out_.through_delay_s += loss;
    out_.simulated_s = sumo_.time_s();
    out_.sumo_lane_overlaps = static_cast<int>(lane_overlaps_.size());
  }

  const ScenarioSpec& spec_;
  const RunInputs& inputs_;
  SumoBridge& sumo_;
  RunStepper& stepper_;
  RunObserver& observer_;
  const RunStop& stop_;
  double dt_;
  std::set<std::string> managed_;
  std::vector<std::string> lot_lanes_;
  std::map<std::string, double> parked_until_;
  std::vector<std::unique_ptr<LotCar>> cars_;
  std::set<std::string> handled_;  // taken over (or refused) once: never again
  std::set<std::string> others_;   // no stop in a managed area
  std::map<std::string, std::vector<TimedFootprint>> timelines_;
  std::map<std::string, std::vector<TimedFootprint>> stop_envelopes_;  // of the cars driving a maneuver
  std::map<std::string, double> through_loss_;
  std::optional<LaneStrips> lot_strips_;
  std::set<std::string> lane_overlaps_;  // "A B" pairs of hypark cars SUMO reported
  std::vector<Obstacle> hidden_cars_;    // parked cars taken out of SUMO while they stand
  RoadmapLibrary own_roadmaps_;          // the lot's, built once for every car's plans,
  RunRoadmaps roadmaps_;                 // unless the run was given a library
  LotOutcome out_;
};

}  // namespace

LotOutcome runLot(const ScenarioSpec& spec, const RunOutputs& outputs, RunObserver& observer, const RunStop& stop,
                  const RunRoadmaps& roadmaps) {
  const RunInputs inputs = readRunInputs(spec, observer);
  const std::vector<std::string> args = sumoArgs(spec, inputs, outputs.fcd_file);
  observer.onSumoStart(args);
  SumoBridge sumo(args);
  RunStepper stepper(sumo, stop);
  LotRun lot(spec, inputs, sumo, stepper, observer, stop, roadmaps);
  return lot.run();
}

}  // namespace hypark
