#include "sumo/run_planning.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "plan/maneuver_planner.h"
#include "sumo/live_lanes.h"
#include "sumo/sumo_bridge.h"
#include "sumo/traffic_view.h"
#include "sumo/world_extraction.h"

namespace hypark {

namespace {

/// Margin of the default area around the network, lots and obstacles.
constexpr double kAreaMargin_m = 1.0;
/// Below this the ego counts as standing at take-over.
constexpr double kStandingSpeed_mps = 0.05;
/// Live lanes are looked for this far around the start and the goal (from
/// the point halfway between them, this plus half their distance): a parking
/// maneuver strays a few car lengths at most, and a lane beyond it cannot
/// change the plan.
constexpr double kLiveLaneReach_m = 25.0;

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

}  // namespace

RunPlanner::RunPlanner(const SumoBridge& sumo, const ScenarioSpec& spec, const std::vector<ParkingAreaXml>& areas,
                       const TakenOverEgo& ego, RunObserver& observer, const std::atomic<bool>* cancel_planning)
    : sumo_(&sumo), spec_(&spec), areas_(&areas), ego_(&ego), observer_(&observer), cancel_planning_(cancel_planning) {
  std::vector<std::string> own{ego.lane_id};
  if (const auto* exit = std::get_if<ExitToLane>(&spec.goal)) own.push_back(exit->lane);
  own_lanes_ = egoOwnLanes(sumo, own);
}

WorldSpec RunPlanner::worldNow(const Pose2& start) const {
  WorldExtractionOptions o;
  o.ego_id = spec_->ego;
  o.ignore_polygon_types = spec_->ignore_polygon_types;
  WorldSpec world = extractWorld(*sumo_, o);
  if (hidden_cars_) world.obstacles.insert(world.obstacles.end(), hidden_cars_->begin(), hidden_cars_->end());
  world.bounds = {};
  std::vector<Point2> hold;
  for (const Footprint& f : {ego_->car.footprint(start), ego_->car.footprint(ego_->goal.rear_axle)})
    hold.insert(hold.end(), f.begin(), f.end());
  if (spec_->boundary.empty()) {
    for (const Point2& p : sumo_->netBoundary()) hold.push_back(p);
    for (const ParkingAreaXml& a : *areas_)
      for (const ParkingSpaceXml& s : a.spaces) hold.push_back({s.x, s.y});
    world.bounds = {hold[0].x, hold[0].y, hold[0].x, hold[0].y};
  }
  setArea(world, spec_->boundary, hold);
  return world;
}

std::optional<ManeuverPlan> RunPlanner::plan(const Pose2& start, double speed_mps, RunOutcome& outcome) {
  const SumoBridge& sumo = *sumo_;
  const ScenarioSpec& spec = *spec_;
  const CarModel& car = ego_->car;
  const ResolvedGoal& goal = ego_->goal;
  const double t = sumo.time_s();
  world_.planned = worldNow(start);
  // A SUMO driver following the ego keeps its gap along the lane and cannot
  // back off: the lane across its whole width, from behind it to a margin
  // ahead of its bumper, is closed to the ego (the lane-gap check would
  // hold any plan that went there).
  for (const MovingVehicle& v : vehiclesNear(sumo, {start.x, start.y}, kNearbyRadius_m, spec.ego, {})) {
    if (sumo.isParked(v.id) || sumo.leader(v.id, kNearbyRadius_m).first != spec.ego) continue;
    const SumoPose f = sumo.pose(v.id);
    const std::optional<LaneFrame> lane = lanes_.at(sumo, f);
    if (!lane) continue;
    const double front = lane->along({f.x, f.y}) + spec.execution.yield_margin_m;
    const double back = front - spec.execution.yield_margin_m - sumo.length(v.id);
    Obstacle gap{.kind = ObstacleKind::Polygon, .id = "sumo_gap " + v.id, .points = {}, .width_m = 0.0};
    const double c = std::cos(lane->theta), sn = std::sin(lane->theta), hw = lane->half_width_m;
    for (const auto& [a, l] : {std::pair{back, -hw}, {front, -hw}, {front, hw}, {back, hw}})
      gap.points.push_back({lane->origin.x + c * a - sn * l, lane->origin.y + sn * a + c * l});
    world_.planned.obstacles.push_back(std::move(gap));
  }
  // The plan avoids every vehicle standing now, but only parked ones stay
  // put: the others are watched (and checked) as traffic, and the static
  // checker holds only what cannot move.
  world_.static_ids.clear();
  auto hidden = [&](const Obstacle& o) {
    return hidden_cars_ &&
           std::any_of(hidden_cars_->begin(), hidden_cars_->end(), [&](const Obstacle& h) { return h.id == o.id; });
  };
  auto standsForNow = [&](const Obstacle& o) {
    return (o.kind == ObstacleKind::Car && !hidden(o) && !sumo.isParked(o.id)) || o.id.rfind("sumo_gap ", 0) == 0;
  };
  WorldSpec fixed = world_.planned;
  std::erase_if(fixed.obstacles, standsForNow);
  // A hidden car stands put for minutes, among others: in the roadmap's
  // world (as a lazy obstacle every path through the full lot would be
  // checked and thrown away edge by edge).
  const WorldSpec& lot = fixed;
  for (const Obstacle& o : fixed.obstacles)
    if (o.kind == ObstacleKind::Car) world_.static_ids.insert(o.id);
  world_.checker = std::make_unique<CollisionWorld>(fixed, car, CollisionConfig{.margin_m = 0.001});
  observer_->onWorld(t, world_.planned);

  // A moving ego first brakes straight ahead; the maneuver starts where it
  // would stop, and the trajectory runs the two together without a jump.
  Path prefix;
  Pose2 from = start;
  if (speed_mps > kStandingSpeed_mps) {
    prefix.append(Segment{start, speed_mps * speed_mps / (2 * ego_->limits.accel_mps2), 0.0, Gear::Forward});
    from = prefix.end();
  }
  const Point2 halfway{0.5 * (from.x + goal.rear_axle.x), 0.5 * (from.y + goal.rear_axle.y)};
  world_.live_lanes = liveLanesNear(
      sumo, halfway, kLiveLaneReach_m + 0.5 * std::hypot(goal.rear_axle.x - from.x, goal.rear_axle.y - from.y),
      own_lanes_);
  // The roadmap is the static world's; what stands for now (the moving
  // vehicles stopped, the followers' gaps) is checked at query time only.
  PlanProblem problem{.name = spec.name,
                      .car = car,
                      .start = from,
                      .goal = goal.rear_axle,
                      .world = lot,
                      .live_lanes = world_.live_lanes};
  std::copy_if(world_.planned.obstacles.begin(), world_.planned.obstacles.end(),
               std::back_inserter(problem.lazy_obstacles), standsForNow);
  const HybridConfig config = hybridConfigFrom(spec.planner, spec.seed, ego_->limits);
  if (std::holds_alternative<ParkInGoal>(spec.goal)) {
    if (const Obstacle* o = carCovering(world_.planned.obstacles, car.footprint(goal.rear_axle))) {
      PlanResult occupied;
      occupied.status = PlanStatus::GoalInCollision;
      occupied.reason = "the goal space " + goal.description + " is occupied by \"" + o->id + "\"";
      observer_->onPlan(t, problem, config, occupied);
      outcome.reason = occupied.reason;
      return std::nullopt;
    }
  }
  RoadmapLibrary* library = shared_roadmaps_ ? shared_roadmaps_ : roadmaps_.get();
  if (!required_roadmap_file_.empty()) {
    const RoadmapKey key = firstRoadmapKey(problem, config);
    if (!library->find(key))
      throw SumoInputError(required_roadmap_file_ + ": the roadmap file does not match this run: " +
                           library->mismatch(key) + " (write one for it with hypark run --write-roadmap)");
    required_roadmap_file_.clear();
  }
  const PlanResult result = planManeuver(problem, config, cancel_planning_, library);
  observer_->onPlan(t, problem, config, result);
  outcome.plan_ms += result.plan_ms;
  if (!result.solved()) {
    outcome.reason = toString(result.status) + std::string(": ") + result.reason;
    return std::nullopt;
  }
  ManeuverPlan m;
  m.path = prefix;
  m.path.append(result.path);
  m.trajectory = timeParameterize(m.path, ego_->limits, sumo.stepLength_s(), speed_mps);
  if (outcome.replans == 0) outcome.duration_s = m.trajectory.duration_s();
  observer_->onTrajectory(t, m.trajectory);
  return m;
}

}  // namespace hypark
