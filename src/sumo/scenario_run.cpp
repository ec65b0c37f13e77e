#include "sumo/scenario_run.h"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <set>

#include "collision/collision_world.h"
#include "plan/maneuver_planner.h"
#include "sumo/ego_car.h"
#include "sumo/ego_commands.h"
#include "sumo/goal_resolution.h"
#include "sumo/parking_area_xml.h"
#include "sumo/scenario_files.h"
#include "sumo/sumo_session.h"
#include "sumo/traffic_view.h"
#include "sumo/world_extraction.h"

namespace hypark {

namespace {

/// Vehicles farther than this from the ego cannot reach it within the yield
/// horizon at urban speeds; they are not looked at.
constexpr double kNearbyRadius_m = 60.0;
/// How often the other vehicles' predicted motion is sampled.
constexpr double kPredictionSample_s = 0.25;
/// Spacing of the ego's upcoming footprints in the conflict check.
constexpr double kUpcomingSpacing_m = 0.25;
/// Margin of the default area around the network, lots and obstacles.
constexpr double kAreaMargin_m = 1.0;
/// Below this the ego counts as standing at take-over.
constexpr double kStandingSpeed_mps = 0.05;
/// After yielding, the way must be clear this long before the ego moves again.
constexpr double kResumeAfterClear_s = 1.0;
/// Yielding brakes this many times harder than the maneuver's acceleration limit.
constexpr double kYieldBrakeFactor = 2.0;
/// Backing up farther than this along the lane holds the drivers behind.
constexpr double kBackingHold_m = 0.05;

bool present(const std::string& id) {
  const auto ids = libsumo::Vehicle::getIDList();
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

bool parked(const std::string& id) { return present(id) && (libsumo::Vehicle::getStopState(id) & 2) != 0; }

SumoPose sumoPoseOf(const std::string& id) {
  const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition(id);
  return {p.x, p.y, libsumo::Vehicle::getAngle(id)};
}

bool hasOption(const std::vector<std::string>& args, const std::string& name) {
  return std::find(args.begin(), args.end(), name) != args.end();
}

void grow(Bounds& b, const Point2& p) {
  b = {std::min(b.min_x, p.x), std::min(b.min_y, p.y), std::max(b.max_x, p.x), std::max(b.max_y, p.y)};
}

/// The area the ego may use. A boundary polygon gives its bounding box, and
/// its outline becomes a wall so a non-rectangular boundary holds too.
/// Without one: the network's bounding box grown to hold every obstacle, every
/// lot of every parking area, the start and the goal, plus a margin.
void setArea(WorldSpec& world, const std::vector<Point2>& boundary, const std::vector<Point2>& must_hold) {
  if (!boundary.empty()) {
    world.bounds = {boundary[0].x, boundary[0].y, boundary[0].x, boundary[0].y};
    for (const Point2& p : boundary) grow(world.bounds, p);
    Obstacle outline{.kind = ObstacleKind::Wall, .id = "boundary", .points = boundary, .width_m = 0.1};
    outline.points.push_back(boundary.front());
    world.obstacles.push_back(std::move(outline));
    return;
  }
  Bounds& b = world.bounds;
  for (const Obstacle& o : world.obstacles)
    for (const Point2& p : o.points) grow(b, p);
  for (const Point2& p : must_hold) grow(b, p);
  b = {b.min_x - kAreaMargin_m, b.min_y - kAreaMargin_m, b.max_x + kAreaMargin_m, b.max_y + kAreaMargin_m};
}

double headingErrorDeg(double a, double b) { return std::abs(normalizeAngle(a - b)) * 180.0 / std::numbers::pi; }

/// The lane SUMO maps the ego to, around where it is: SUMO's drivers see
/// only the part of the ego on that lane, as a stretch of it.
struct LaneFrame {
  Point2 origin;
  double theta{0.0};
  double half_width_m{1.6};

  double along(const Point2& p) const { return (p.x - origin.x) * std::cos(theta) + (p.y - origin.y) * std::sin(theta); }
  double across(const Point2& p) const { return -(p.x - origin.x) * std::sin(theta) + (p.y - origin.y) * std::cos(theta); }

  /// The rear-most point, along the lane, of the part of `f` on the lane
  /// strip (the footprint clipped to |across| <= half width); infinity when
  /// none of it is on the lane.
  double rearMost(const Footprint& f) const {
    std::vector<std::pair<double, double>> poly;  // (along, across)
    for (const Point2& c : f) poly.push_back({along(c), across(c)});
    for (const double side : {half_width_m, -half_width_m}) {  // across <= hw, then across >= -hw
      std::vector<std::pair<double, double>> kept;
      auto inside = [&](const std::pair<double, double>& q) { return side > 0 ? q.second <= side : q.second >= side; };
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const auto& a = poly[i];
        const auto& b = poly[(i + 1) % poly.size()];
        if (inside(a)) kept.push_back(a);
        if (inside(a) != inside(b)) {
          const double t = (side - a.second) / (b.second - a.second);
          kept.push_back({a.first + t * (b.first - a.first), side});
        }
      }
      poly = std::move(kept);
      if (poly.empty()) return std::numeric_limits<double>::infinity();
    }
    double r = std::numeric_limits<double>::infinity();
    for (const auto& q : poly) r = std::min(r, q.first);
    return r;
  }
};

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

/// Thrown at a step boundary when the run was asked to stop; ends the run
/// with status interrupted.
struct StopRequested {
  std::string reason;
};

class Run {
 public:
  Run(const ScenarioSpec& spec, const RunOutputs& outputs, RunObserver& observer, const RunStop& stop)
      : spec_(spec), outputs_(outputs), observer_(observer), stop_(stop) {}

  RunOutcome execute();

 private:
  void prepareInputs();
  std::vector<std::string> sumoArgs() const;
  ScenarioGoal chooseGoal() const;
  std::optional<std::string> waitForTakeOver();
  std::optional<std::string> waitForParkedCars();
  WorldSpec worldNow(const Pose2& start) const;
  bool plan(const Pose2& start, double speed_mps);
  void command(const TrajectoryPoint& p, RunStep& step);
  double sumoBodyLength(const SumoPose& front, const Pose2& rear_axle);
  void holdFollowers(std::vector<MovingVehicle>& around, bool needed, const Pose2& ego, RunStep& step);
  void releaseFollowers(RunStep* step = nullptr);
  std::optional<LaneFrame> laneFrame(const SumoPose& front);
  void afterStep(RunStep& step, bool maneuvering);
  void checkStop() const;
  std::string egoLeft(const std::string& when) const;
  void stepSumo();
  bool simulationEndsBefore(double t_s) const;
  RunOutcome finish(RunStatus status, const std::string& reason);
  RunOutcome drive();
  RunOutcome holdAtGoal();
  RunOutcome handBack();

  const ScenarioSpec& spec_;
  const RunOutputs& outputs_;
  RunObserver& observer_;
  const RunStop& stop_;

  SumoConfigFiles files_;
  std::vector<ParkingAreaXml> areas_;
  std::vector<RouteVehicle> vehicles_;
  std::unique_ptr<SumoSession> sumo_;
  double dt_{0.1};
  double end_s_{-1.0};  // SUMO's end time (sumocfg <end> or --end), < 0 for none

  CarModel car_;
  ResolvedGoal goal_;
  bool ego_was_parked_{false};
  std::vector<std::string> ego_route_;
  WorldSpec world_;
  std::unique_ptr<CollisionWorld> checker_;
  std::set<std::string> static_ids_;
  std::unique_ptr<LaneStrips> lanes_;
  Path path_;
  Timed timed_;

  RunOutcome outcome_;
  bool in_collision_{false};
  std::set<std::string> vehicles_hit_, sumo_hits_;
  double min_clearance_{std::numeric_limits<double>::infinity()};
  bool resumed_{false};
  double sumo_length_{0.0};
  std::optional<Pose2> last_driven_;  // for the driven length and gear changes
  Gear driven_gear_{Gear::Forward};
  bool driven_moved_{false};
  std::map<std::string, LaneGeometry> lane_cache_;
  std::set<std::string> held_;                 // drivers hypark holds behind the ego
  std::string committed_to_;                   // the vehicle the ego is clearing the way for
  std::vector<std::string> pending_events_;    // for the next commanded step
};

void Run::prepareInputs() {
  files_ = readSumoConfig(spec_.sumocfg);
  for (const std::string& f : files_.additional_files) {
    std::vector<ParkingAreaXml> a = readParkingAreas(f);
    areas_.insert(areas_.end(), a.begin(), a.end());
  }
  vehicles_ = readRouteVehicles(files_.route_files);
  if (std::none_of(vehicles_.begin(), vehicles_.end(), [&](const RouteVehicle& v) { return v.id == spec_.ego; })) {
    std::string list;
    for (const std::string& f : files_.route_files) list += (list.empty() ? "" : ", ") + f;
    throw SumoInputError("unknown ego \"" + spec_.ego + "\": no <vehicle> or <trip> with that id in " +
                         (list.empty() ? std::string("the routes (none listed in ") + spec_.sumocfg + ")" : list));
  }
  if (const auto* g = std::get_if<ParkInGoal>(&spec_.goal); g && g->space_index >= 0) findParkingLot(*g, areas_);
  // Before SUMO: it crashes on some of these, or says only "Process Error".
  for (const std::string& note : checkSumoInputs(files_, spec_.ego, spec_.ignore_polygon_types))
    observer_.onInputNote(note);
}

ScenarioGoal Run::chooseGoal() const {
  const auto* g = std::get_if<ParkInGoal>(&spec_.goal);
  if (!g || g->space_index >= 0) return spec_.goal;
  // "Any lot": the first one, in SUMO's order, that no standing car covers.
  ParkInGoal probe{g->parking_area, 0};
  const ParkingAreaXml& area = findParkingLot(probe, areas_);
  WorldExtractionOptions o;
  o.ego_id = spec_.ego;
  const WorldSpec now = extractWorld(o);
  const LaneGeometry lane = laneGeometry(area.lane);
  for (int i = 0; i < area.lotCount(); ++i) {
    const Footprint lot = car_.footprint(rearAxleFromSumo(parkedFrontPose(area, i, lane), car_));
    const bool taken = std::any_of(now.obstacles.begin(), now.obstacles.end(), [&](const Obstacle& ob) {
      return ob.kind == ObstacleKind::Car && ob.points.size() == 4 &&
             footprintsOverlap(lot, {ob.points[0], ob.points[1], ob.points[2], ob.points[3]});
    });
    if (!taken) return ParkInGoal{g->parking_area, i};
  }
  throw SumoInputError("parking area \"" + g->parking_area + "\" has no free lot");
}

std::vector<std::string> Run::sumoArgs() const {
  std::vector<std::string> args{"-c", spec_.sumocfg, "--collision.action", "warn", "--collision.mingap-factor", "0",
                                "--no-step-log", "true"};
  if (!files_.step_length_s && !hasOption(spec_.sumo_args, "--step-length")) {
    args.push_back("--step-length");
    args.push_back("0.1");
  }
  if (!outputs_.fcd_file.empty()) {
    args.push_back("--fcd-output");
    args.push_back(outputs_.fcd_file);
  }
  args.insert(args.end(), spec_.sumo_args.begin(), spec_.sumo_args.end());
  return args;
}

std::optional<std::string> Run::waitForTakeOver() {
  const auto ego = std::find_if(vehicles_.begin(), vehicles_.end(), [&](const RouteVehicle& v) { return v.id == spec_.ego; });
  const double due = spec_.take_over_at_s.value_or(std::isfinite(ego->depart_s) ? ego->depart_s : 0.0);
  const double deadline = due + spec_.execution.parked_wait_s;
  while (!(present(spec_.ego) && sumo_->time_s() >= (spec_.take_over_at_s ? *spec_.take_over_at_s - 1e-9 : 0.0))) {
    if (sumo_->time_s() > deadline)
      return "the ego \"" + spec_.ego + "\" did not appear in the simulation by t = " +
             std::to_string(sumo_->time_s()) + " s";
    stepSumo();
  }
  return std::nullopt;
}

std::optional<std::string> Run::waitForParkedCars() {
  const double now = sumo_->time_s(), deadline = now + spec_.execution.parked_wait_s;
  std::vector<std::string> expected;
  for (const RouteVehicle& v : vehicles_)
    if (!v.parks_at.empty() && v.id != spec_.ego && v.depart_s <= now + 1e-9 && v.parked_until_s > now + 1.0)
      expected.push_back(v.id);
  for (;;) {
    std::vector<std::string> missing;
    for (const std::string& id : expected)
      if (!parked(id)) missing.push_back(id);
    if (missing.empty()) return std::nullopt;
    if (sumo_->time_s() > deadline) {
      std::string list;
      for (const std::string& id : missing) list += (list.empty() ? "" : ", ") + id;
      return "parked cars did not reach their spaces within " + std::to_string(spec_.execution.parked_wait_s) +
             " s: " + list;
    }
    // The ego waits with the rest: hypark has not taken it over yet.
    stepSumo();
    if (!present(spec_.ego)) return "SUMO removed the ego \"" + spec_.ego + "\" before the take-over";
  }
}

WorldSpec Run::worldNow(const Pose2& start) const {
  WorldExtractionOptions o;
  o.ego_id = spec_.ego;
  o.ignore_polygon_types = spec_.ignore_polygon_types;
  WorldSpec world = extractWorld(o);
  world.bounds = {};
  std::vector<Point2> hold;
  for (const Footprint& f : {car_.footprint(start), car_.footprint(goal_.rear_axle)}) hold.insert(hold.end(), f.begin(), f.end());
  if (spec_.boundary.empty()) {
    const libsumo::TraCIPositionVector net = libsumo::Simulation::getNetBoundary();
    for (const libsumo::TraCIPosition& p : net.value) hold.push_back({p.x, p.y});
    for (const ParkingAreaXml& a : areas_)
      for (const ParkingSpaceXml& s : a.spaces) hold.push_back({s.x, s.y});
    world.bounds = {hold[0].x, hold[0].y, hold[0].x, hold[0].y};
  }
  setArea(world, spec_.boundary, hold);
  return world;
}

bool Run::plan(const Pose2& start, double speed_mps) {
  const double t = sumo_->time_s();
  world_ = worldNow(start);
  // A SUMO driver following the ego keeps its gap along the lane and cannot
  // back off: the lane across its whole width, from behind it to a margin
  // ahead of its bumper, is closed to the ego (the lane-gap check would
  // hold any plan that went there).
  for (const MovingVehicle& v : vehiclesNear({start.x, start.y}, kNearbyRadius_m, spec_.ego, {})) {
    if (parked(v.id) || libsumo::Vehicle::getLeader(v.id, kNearbyRadius_m).first != spec_.ego) continue;
    const libsumo::TraCIPosition f = libsumo::Vehicle::getPosition(v.id);
    const std::optional<LaneFrame> lane = laneFrame({f.x, f.y, libsumo::Vehicle::getAngle(v.id)});
    if (!lane) continue;
    const double front = lane->along({f.x, f.y}) + spec_.execution.yield_margin_m;
    const double back = front - spec_.execution.yield_margin_m - libsumo::Vehicle::getLength(v.id);
    Obstacle gap{.kind = ObstacleKind::Polygon, .id = "sumo_gap " + v.id, .points = {}, .width_m = 0.0};
    const double c = std::cos(lane->theta), sn = std::sin(lane->theta), hw = lane->half_width_m;
    for (const auto& [a, l] : {std::pair{back, -hw}, {front, -hw}, {front, hw}, {back, hw}})
      gap.points.push_back({lane->origin.x + c * a - sn * l, lane->origin.y + sn * a + c * l});
    world_.obstacles.push_back(std::move(gap));
  }
  // The plan avoids every vehicle standing now, but only parked ones stay
  // put: the others are watched (and checked) as traffic, and the static
  // checker holds only what cannot move.
  static_ids_.clear();
  WorldSpec fixed = world_;
  std::erase_if(fixed.obstacles, [](const Obstacle& o) {
    return (o.kind == ObstacleKind::Car && !parked(o.id)) || o.id.rfind("sumo_gap ", 0) == 0;
  });
  for (const Obstacle& o : fixed.obstacles)
    if (o.kind == ObstacleKind::Car) static_ids_.insert(o.id);
  checker_ = std::make_unique<CollisionWorld>(fixed, car_, CollisionConfig{.margin_m = 0.001});
  observer_.onWorld(t, world_);

  // A moving ego first brakes straight ahead; the maneuver starts where it
  // would stop, and the trajectory runs the two together without a jump.
  Path prefix;
  Pose2 from = start;
  if (speed_mps > kStandingSpeed_mps) {
    prefix.append(Segment{start, speed_mps * speed_mps / (2 * spec_.execution.limits.accel_mps2), 0.0, Gear::Forward});
    from = prefix.end();
  }
  PlanProblem problem{spec_.name, car_, from, goal_.rear_axle, world_};
  const HybridConfig config =
      hybridConfigFrom(spec_.planner, spec_.seed + static_cast<std::uint64_t>(outcome_.replans), spec_.execution.limits);
  if (std::holds_alternative<ParkInGoal>(spec_.goal)) {
    const Footprint g = car_.footprint(goal_.rear_axle);
    for (const Obstacle& o : world_.obstacles)
      if (o.kind == ObstacleKind::Car && o.points.size() == 4 &&
          footprintsOverlap(g, {o.points[0], o.points[1], o.points[2], o.points[3]})) {
        PlanResult occupied;
        occupied.status = PlanStatus::GoalInCollision;
        occupied.reason = "the goal space " + goal_.description + " is occupied by \"" + o.id + "\"";
        observer_.onPlan(t, problem, config, occupied);
        outcome_.reason = occupied.reason;
        return false;
      }
  }
  const PlanResult result = planManeuver(problem, config, stop_.cancel_planning);
  observer_.onPlan(t, problem, config, result);
  outcome_.plan_ms += result.plan_ms;
  if (!result.solved()) {
    outcome_.reason = toString(result.status) + std::string(": ") + result.reason;
    return false;
  }
  path_ = prefix;
  path_.append(result.path);
  timed_ = {timeParameterize(path_, spec_.execution.limits, dt_, speed_mps), 0.0, 0};
  if (outcome_.replans == 0) outcome_.duration_s = timed_.trajectory.duration_s();
  observer_.onTrajectory(t, timed_.trajectory);
  return true;
}

// SUMO's drivers see every vehicle as an interval of its lane behind the
// front bumper, as long as its vType. A car turned across the aisle covers far
// less of the lane than that, and a follower that stopped behind what SUMO
// thinks is its rear would "collide" the moment the ego reverses, metres
// away in truth. So SUMO is told the length the ego really covers behind its
// bumper along the lane it is mapped to.
std::optional<LaneFrame> Run::laneFrame(const SumoPose& front) {
  const libsumo::TraCIRoadPosition road = libsumo::Simulation::convertRoad(front.x, front.y);
  if (road.edgeID.empty() || road.laneIndex < 0) return std::nullopt;
  const std::string lane = road.edgeID + "_" + std::to_string(road.laneIndex);
  auto it = lane_cache_.find(lane);
  if (it == lane_cache_.end()) it = lane_cache_.emplace(lane, laneGeometry(lane)).first;
  const LanePoint at = it->second.at(road.pos);
  return LaneFrame{at.point, at.theta, 0.5 * it->second.width_m};
}

double Run::sumoBodyLength(const SumoPose& front, const Pose2& rear_axle) {
  const std::optional<LaneFrame> lane = laneFrame(front);
  if (!lane) return car_.length_m();
  const double rear = lane->rearMost(car_.footprint(rear_axle));
  if (!std::isfinite(rear)) return 0.1;
  return std::clamp(lane->along({front.x, front.y}) - rear, 0.1, car_.length_m());
}

void Run::command(const TrajectoryPoint& p, RunStep& step) {
  // Removed between two steps (by another libsumo client, say): a command
  // would only raise SUMO's "not known".
  if (!present(spec_.ego)) throw SumoError(egoLeft("(SUMO removed it between two steps)"));
  if (!std::isfinite(p.pose.x) || !std::isfinite(p.pose.y) || !std::isfinite(p.pose.theta))
    throw SumoError("refusing to send a non-finite pose to SUMO (it would remove the vehicle)");
  const SumoPose cmd = sumoFromRearAxle(p.pose, car_);
  const EgoCommand c{cmd, p.speed_mps, sumoBodyLength(cmd, p.pose), ego_was_parked_ && !resumed_};
  sendEgoCommand(spec_.ego, c, sumo_length_);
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

// A driver right behind the ego sees it only while SUMO maps it to the lane,
// and keeps its gap to it as if it could only go forward. When the ego is
// about to turn off the lane with its body still across it, or to back up,
// that driver would drive into it or leave it no room: hypark holds such
// drivers where they are (as a real one would wait) until the ego is visible
// again or off the lanes, and records it in the step's events.
void Run::holdFollowers(std::vector<MovingVehicle>& around, bool needed, const Pose2& ego, RunStep& step) {
  auto hold = [&](const std::string& id) {
    libsumo::Vehicle::setSpeed(id, 0.0);
    held_.insert(id);
    step.events.push_back("hold_driver " + id);
  };
  if (needed)
    for (const MovingVehicle& v : around)
      if (!held_.count(v.id) && libsumo::Vehicle::getLeader(v.id, kNearbyRadius_m).first == spec_.ego) hold(v.id);
  const SumoPose front = sumoFromRearAxle(ego, car_);
  // Backing out across a lane with its bumper off it, the ego is invisible to
  // SUMO's drivers although its body is in their way: a real driver coming
  // there would see it and stop, so one that can reach it is held.
  const Footprint body = car_.footprint(ego);
  if (!lanes_->contains({front.x, front.y}) && lanes_->covers(body))
    for (const MovingVehicle& v : around) {
      if (held_.count(v.id) || !firstConflict({body}, {v}, spec_.execution.yield_horizon_s, kPredictionSample_s,
                                              spec_.execution.yield_margin_m))
        continue;
      hold(v.id);
      needed = true;
    }
  // Let go only once the ego is off the lanes, or visible with no reversing left.
  bool reversing_left = false;
  const Path rest = pathFrom(path_, timed_.pathS());
  for (const Segment& seg : rest.segments()) reversing_left |= seg.gear == Gear::Reverse;
  if (!held_.empty() && !needed &&
      (!lanes_->covers(car_.footprint(ego)) || (lanes_->contains({front.x, front.y}) && !reversing_left))) {
    releaseFollowers(&step);
    return;
  }
  for (MovingVehicle& v : around)
    if (held_.count(v.id)) {
      v.accel_mps2 = 0.0;  // it only brakes now
      const double speed = std::hypot(v.vx_mps, v.vy_mps);
      v.max_travel_m = speed * speed / (2 * libsumo::Vehicle::getDecel(v.id));
    }
}

void Run::releaseFollowers(RunStep* step) {
  for (const std::string& id : held_) {
    if (!present(id)) continue;
    libsumo::Vehicle::setSpeed(id, -1);
    (step ? step->events : pending_events_).push_back("release_driver " + id);
  }
  held_.clear();
}

// SUMO removes vehicles on its own (a vaporizer, a teleport that gives up,
// an arrival at a route's end, a libsumo client's remove): said in one line.
std::string Run::egoLeft(const std::string& when) const {
  return "the ego \"" + spec_.ego + "\" left the simulation at t = " + std::to_string(sumo_->time_s()) + " s " + when;
}

void Run::checkStop() const {
  if (!stop_.check) return;
  if (std::string why = stop_.check(); !why.empty())
    throw StopRequested{why + " at t = " + std::to_string(sumo_->time_s()) + " s"};
}

void Run::stepSumo() {
  checkStop();
  sumo_->step();
}

bool Run::simulationEndsBefore(double t_s) const { return end_s_ > 0 && t_s > end_s_ + 1e-9; }

void Run::afterStep(RunStep& step, bool maneuvering) {
  step.t_s = sumo_->time_s();
  if (!present(spec_.ego)) throw SumoError(egoLeft(maneuvering ? "(SUMO removed it mid-maneuver)" : "(SUMO removed it)"));
  step.reported_sumo = sumoPoseOf(spec_.ego);
  step.reported = rearAxleFromSumo(step.reported_sumo, car_);
  ++outcome_.steps;
  outcome_.max_command_err_m = std::max(
      outcome_.max_command_err_m, std::hypot(step.reported.x - step.commanded.x, step.reported.y - step.commanded.y));

  // hypark's own check: the static world, then the vehicles around.
  const bool hit = checker_->collidesExact(step.reported);
  if (hit && !in_collision_) {
    ++outcome_.collisions_hypark;
    step.events.push_back("collision static");
  }
  in_collision_ = hit;
  const Footprint ego = car_.footprint(step.reported);
  const std::vector<MovingVehicle> around = vehiclesNear({step.reported.x, step.reported.y}, kNearbyRadius_m,
                                                          spec_.ego, static_ids_);
  for (const MovingVehicle& v : around)
    if (footprintsOverlap(ego, v.footprint) && vehicles_hit_.insert(v.id).second) {
      ++outcome_.collisions_hypark;
      step.events.push_back("collision " + v.id);
    }
  for (const libsumo::TraCICollision& c : libsumo::Simulation::getCollisions()) {
    if (c.collider != spec_.ego && c.victim != spec_.ego) continue;
    const std::string other = c.collider == spec_.ego ? c.victim : c.collider;
    if (sumo_hits_.insert(other).second) {
      ++outcome_.collisions_sumo;
      step.events.push_back("sumo_collision " + other);
    }
  }
  step.nearby = asNearby(around);
  if (maneuvering) {
    if (last_driven_) {
      const double d = std::hypot(step.commanded.x - last_driven_->x, step.commanded.y - last_driven_->y);
      outcome_.length_m += d;
      if (d > 0 && step.gear != driven_gear_ && driven_moved_) ++outcome_.cusps;
      if (d > 0) {
        driven_gear_ = step.gear;
        driven_moved_ = true;
      }
    }
    last_driven_ = step.commanded;
    min_clearance_ = std::min(min_clearance_, checker_->clearance(step.reported));
    if (lanes_->covers(ego)) outcome_.lane_blocked_s += dt_;
  }
  observer_.onStep(step);
}

RunOutcome Run::finish(RunStatus status, const std::string& reason) {
  outcome_.status = status;
  if (!reason.empty()) outcome_.reason = reason;
  if (succeeded(status) && (outcome_.collisions_hypark > 0 || outcome_.collisions_sumo > 0)) {
    outcome_.status = RunStatus::Collision;
    outcome_.reason = std::to_string(outcome_.collisions_hypark) + " collision(s) by hypark's checker, " +
                      std::to_string(outcome_.collisions_sumo) + " reported by SUMO";
  }
  outcome_.min_clearance_m = std::isfinite(min_clearance_) ? min_clearance_ : 0.0;
  observer_.onOutcome(outcome_);
  return outcome_;
}

RunOutcome Run::drive() {
  const ExecutionSettings& x = spec_.execution;
  enum class Mode { Following, Braking, Holding } mode = Mode::Following;
  double blocked_s = 0.0, clear_s = 0.0;
  std::string blocker;
  const double start_t = outcome_.take_over_s;
  for (;;) {
    const double t = sumo_->time_s();
    if (t - start_t > x.max_maneuver_s)
      return finish(RunStatus::Blocked, "the maneuver did not finish within " + std::to_string(x.max_maneuver_s) +
                                            " s of simulation time" + (blocker.empty() ? "" : " (held by \"" + blocker + "\")"));
    if (simulationEndsBefore(t + dt_))
      return finish(RunStatus::Error, "the simulation ends at t = " + std::to_string(end_s_) +
                                          " s (SUMO's end time) before the maneuver finished");
    if (mode == Mode::Following && timed_.finished()) break;

    RunStep step;
    // Look at where the ego is about to go, whatever its timing will be.
    const TrajectoryPoint here = timed_.now();
    std::vector<Footprint> upcoming;
    bool leaves_sumo_view = false;  // its bumper leaves every lane while its body still covers one
    const double reach = std::max(2.0, x.limits.forward_speed_mps * x.yield_horizon_s);
    for (double s = kUpcomingSpacing_m; s <= reach && timed_.pathS() + s <= path_.length() + 1e-9; s += kUpcomingSpacing_m) {
      const Pose2 pose = poseAlong(path_, timed_.pathS() + s);
      upcoming.push_back(car_.footprint(pose));
      const SumoPose front = sumoFromRearAxle(pose, car_);
      leaves_sumo_view = leaves_sumo_view || (!lanes_->contains({front.x, front.y}) && lanes_->covers(upcoming.back()));
    }
    // How far the ego's rear is about to move backwards along its lane: SUMO's
    // drivers behind keep their gap to it and cannot back off.
    double backing_m = 0.0;
    if (const std::optional<LaneFrame> lane = laneFrame(sumoFromRearAxle(here.pose, car_))) {
      const double now_rear = lane->rearMost(car_.footprint(here.pose));
      if (std::isfinite(now_rear))
        for (const Footprint& f : upcoming)
          if (const double r = lane->rearMost(f); std::isfinite(r)) backing_m = std::max(backing_m, now_rear - r);
    }
    auto around = vehiclesNear({here.pose.x, here.pose.y}, kNearbyRadius_m, spec_.ego, static_ids_, !leaves_sumo_view);
    holdFollowers(around, leaves_sumo_view || backing_m > kBackingHold_m, here.pose, step);
    std::optional<std::string> conflict =
        firstConflict(upcoming, around, x.yield_horizon_s, kPredictionSample_s, x.yield_margin_m);
    // Already standing in that vehicle's way: a driver that does not see the
    // ego will not stop, so stopping here is the one sure collision. The ego
    // goes on and clears its way ("don't stop in the junction").
    if (conflict && firstConflict({car_.footprint(here.pose)}, around, x.yield_horizon_s, kPredictionSample_s, 0.0)) {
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
        const std::pair<std::string, double> leader = libsumo::Vehicle::getLeader(v.id, kNearbyRadius_m);
        // getLeader's gap leaves out the follower's minGap; a collision is
        // the bumpers meeting (--collision.mingap-factor 0).
        if (leader.first == spec_.ego &&
            backing_m > leader.second + libsumo::Vehicle::getMinGap(v.id) - x.yield_margin_m) {
          conflict = v.id;
          conflict_kind = "lane gap";
          break;
        }
      }
    // Resume only after the way has been clear for a while, not the first
    // step a prediction flickers off.
    if (conflict) clear_s = 0.0; else clear_s += dt_;
    if (!conflict && mode != Mode::Following && clear_s < kResumeAfterClear_s) conflict = blocker;

    if (conflict) {
      if (mode == Mode::Following) {
        step.events.push_back("yield " + *conflict + " (" + conflict_kind + ")");
        const Path rest = pathFrom(path_, timed_.pathS());
        if (here.speed_mps > 0) {
          timed_ = {brakeAlong(rest, here.speed_mps, kYieldBrakeFactor * x.limits.accel_mps2, dt_), timed_.pathS(), 0};
          observer_.onTrajectory(t, timed_.trajectory);
          mode = Mode::Braking;
        } else {
          mode = Mode::Holding;
        }
      }
      blocker = *conflict;
      outcome_.yield_s += dt_;
      if (mode == Mode::Holding || (mode == Mode::Braking && timed_.finished())) blocked_s += dt_;
      if (blocked_s >= x.replan_after_s) {
        blocked_s = 0.0;
        if (outcome_.replans >= x.max_replans)
          return finish(RunStatus::Blocked, "still held by \"" + blocker + "\" after " +
                                                std::to_string(outcome_.replans) + " replans");
        ++outcome_.replans;
        step.events.push_back("replan");
        // From where it stands, with the vehicles standing around it now as obstacles.
        const Path old_path = path_;
        const Timed old_timed = timed_;
        if (plan(here.pose, 0.0)) {
          mode = Mode::Following;
          blocker.clear();
          // This iteration ends here: the next step carries what it did.
          pending_events_.insert(pending_events_.end(), step.events.begin(), step.events.end());
          continue;
        }
        path_ = old_path;  // no way around: keep waiting on the old plan
        timed_ = old_timed;
      }
    } else {
      blocked_s = 0.0;
      if (mode != Mode::Following) {
        const Path rest = pathFrom(path_, timed_.pathS());
        try {
          timed_ = {timeParameterize(rest, x.limits, dt_, here.speed_mps), timed_.pathS(), 0};
          mode = Mode::Following;
          observer_.onTrajectory(t, timed_.trajectory);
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
    stepSumo();
    afterStep(step, true);
  }
  outcome_.maneuver_s = sumo_->time_s() - start_t;
  releaseFollowers();
  return std::holds_alternative<ExitToLane>(spec_.goal) ? handBack() : holdAtGoal();
}

RunOutcome Run::holdAtGoal() {
  // Off every lane the ego vanishes unless commanded, so hypark keeps it in
  // its space for the rest of the run.
  const TrajectoryPoint at{0.0, goal_.rear_axle, 0.0, timed_.now().gear, 0.0};
  Pose2 last = rearAxleFromSumo(sumoPoseOf(spec_.ego), car_);
  const double until = sumo_->time_s() + spec_.execution.settle_s;
  while (sumo_->time_s() < until - 1e-9 && !simulationEndsBefore(sumo_->time_s() + dt_)) {
    RunStep step;
    command(at, step);
    stepSumo();
    afterStep(step, false);
    last = step.reported;
  }
  outcome_.final_pos_err_m = std::hypot(last.x - goal_.rear_axle.x, last.y - goal_.rear_axle.y);
  outcome_.final_heading_err_deg = headingErrorDeg(last.theta, goal_.rear_axle.theta);
  return finish(RunStatus::Parked, "");
}

RunOutcome Run::handBack() {
  const Pose2 last = rearAxleFromSumo(sumoPoseOf(spec_.ego), car_);
  outcome_.final_pos_err_m = std::hypot(last.x - goal_.rear_axle.x, last.y - goal_.rear_axle.y);
  outcome_.final_heading_err_deg = headingErrorDeg(last.theta, goal_.rear_axle.theta);
  handEgoBack(spec_.ego, ego_route_, car_.length_m());
  const double until = sumo_->time_s() + spec_.execution.max_maneuver_s;
  bool first = true;
  // Where the ego was last seen on its route. SUMO lists a vehicle it
  // vaporized or removed among the arrived ones too; only one that was at
  // (or one step from) the end of its route has really arrived.
  bool near_route_end = false;
  std::string last_edge = libsumo::Vehicle::getRoadID(spec_.ego);
  while (sumo_->time_s() < until) {
    // libsumo would step on past its end time; the run must not.
    if (simulationEndsBefore(sumo_->time_s() + dt_))
      return finish(RunStatus::Error, "the simulation ends at t = " + std::to_string(end_s_) +
                                          " s (SUMO's end time) before the ego arrived after the hand-back");
    stepSumo();
    // SUMO's driver has the ego: steps are recorded, nothing is commanded.
    RunStep step;
    step.t_s = sumo_->time_s();
    step.sumo_driven = true;
    if (first) {
      step.events = pending_events_;
      pending_events_.clear();
      step.events.push_back("hand_back");
    }
    first = false;
    const auto arrived = libsumo::Simulation::getArrivedIDList();
    if (std::find(arrived.begin(), arrived.end(), spec_.ego) != arrived.end()) {
      if (!near_route_end)
        return finish(RunStatus::Error, egoLeft("on edge \"" + last_edge +
                                                "\", short of the end of its route (SUMO removed it after the hand-back)"));
      step.arrived = true;
      step.events.push_back("arrived");
      observer_.onStep(step);
      return finish(RunStatus::Exited, "");
    }
    if (!present(spec_.ego)) return finish(RunStatus::Error, egoLeft("without arriving (SUMO removed it after the hand-back)"));
    step.reported_sumo = sumoPoseOf(spec_.ego);
    step.reported = rearAxleFromSumo(step.reported_sumo, car_);
    step.commanded = step.reported;
    step.commanded_sumo = step.reported_sumo;
    step.speed_mps = libsumo::Vehicle::getSpeed(spec_.ego);
    {
      const std::vector<std::string> route = libsumo::Vehicle::getRoute(spec_.ego);
      const int index = libsumo::Vehicle::getRouteIndex(spec_.ego);
      const std::string lane = libsumo::Vehicle::getLaneID(spec_.ego);
      const double left_on_lane = lane.empty() ? 0.0 : libsumo::Lane::getLength(lane) - libsumo::Vehicle::getLanePosition(spec_.ego);
      const int last = static_cast<int>(route.size()) - 1;
      near_route_end = index == last || (index == last - 1 && left_on_lane <= step.speed_mps * dt_ + 1.0);
      if (index >= 0 && index <= last) last_edge = route[static_cast<std::size_t>(index)];
    }
    for (const libsumo::TraCICollision& c : libsumo::Simulation::getCollisions())
      if ((c.collider == spec_.ego || c.victim == spec_.ego) &&
          sumo_hits_.insert(c.collider == spec_.ego ? c.victim : c.collider).second) {
        ++outcome_.collisions_sumo;
        step.events.push_back("sumo_collision " + (c.collider == spec_.ego ? c.victim : c.collider));
      }
    observer_.onStep(step);
  }
  return finish(RunStatus::Blocked, "the ego did not complete its route within " +
                                        std::to_string(spec_.execution.max_maneuver_s) + " s after the hand-back");
}

RunOutcome Run::execute() {
  prepareInputs();
  const std::vector<std::string> args = sumoArgs();
  observer_.onSumoStart(args);
  sumo_ = std::make_unique<SumoSession>(args);
  outcome_.goal_kind = goalKind(spec_.goal);
  try {
    dt_ = sumo_->stepLength_s();
    end_s_ = libsumo::Simulation::getEndTime();
    if (auto problem = waitForTakeOver()) return finish(RunStatus::Error, *problem);
    if (auto problem = waitForParkedCars()) return finish(RunStatus::Error, *problem);
    outcome_.take_over_s = sumo_->time_s();
    car_ = egoCarModel(spec_.ego);
    sumo_length_ = car_.length_m();
    goal_ = resolveGoal(chooseGoal(), areas_, car_);
    ego_was_parked_ = parked(spec_.ego);
    ego_route_ = libsumo::Vehicle::getRoute(spec_.ego);
    const Pose2 start = rearAxleFromSumo(sumoPoseOf(spec_.ego), car_);
    last_driven_ = start;
    const double speed = ego_was_parked_ ? 0.0 : libsumo::Vehicle::getSpeed(spec_.ego);
    lanes_ = std::make_unique<LaneStrips>(Point2{start.x, start.y}, kNearbyRadius_m);
    observer_.onTakeOver({outcome_.take_over_s, car_, start, sumoPoseOf(spec_.ego), speed, ego_was_parked_,
                          goal_.rear_axle, goal_.front, goal_.description});
    if (!plan(start, speed)) {
      checkStop();  // a plan cut short by the stop is not a missing maneuver
      return finish(RunStatus::NoPlan, "");
    }
    return drive();
  } catch (const StopRequested& e) {
    return finish(RunStatus::Interrupted, e.reason);
  } catch (const SumoError& e) {
    return finish(RunStatus::Error, e.what());
  } catch (const libsumo::TraCIException& e) {
    return finish(RunStatus::Error, std::string("SUMO: ") + e.what());
  }
}

}  // namespace

RunOutcome runScenario(const ScenarioSpec& spec, const RunOutputs& outputs, RunObserver& observer,
                       const RunStop& stop) {
  Run run(spec, outputs, observer, stop);
  return run.execute();
}

}  // namespace hypark
