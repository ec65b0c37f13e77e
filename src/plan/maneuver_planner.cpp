#include "plan/maneuver_planner.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "collision/collision_world.h"
#include "plan/cost_model.h"
#include "plan/cprm_planner.h"

namespace hypark {

namespace {

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void requireFinite(const char* what, const Pose2& p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta))
    throw std::invalid_argument(std::string(what) + " pose must be finite");
}

WorldSpec shifted(const WorldSpec& w, double dx, double dy) {
  WorldSpec out = w;
  for (Obstacle& o : out.obstacles)
    for (Point2& p : o.points) p = {p.x + dx, p.y + dy};
  out.bounds = {w.bounds.min_x + dx, w.bounds.min_y + dy, w.bounds.max_x + dx, w.bounds.max_y + dy};
  return out;
}

Pose2 shifted(const Pose2& p, double dx, double dy) { return {p.x + dx, p.y + dy, p.theta}; }

std::string describe(const Pose2& p) {
  std::ostringstream o;
  o.precision(6);
  o << std::fixed << "(" << p.x << ", " << p.y << ", " << p.theta << " rad)";
  return o.str();
}

}  // namespace

PlanResult planManeuver(const PlanProblem& problem, const HybridConfig& config) {
  const auto t0 = Clock::now();
  problem.car.validate();
  validate(config.cprm.weights);
  requireFinite("start", problem.start);
  requireFinite("goal", problem.goal);
  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double, std::milli>(config.cprm.time_budget_ms));

  const double ox = problem.start.x, oy = problem.start.y;
  const Pose2 start{0.0, 0.0, normalizeAngle(problem.start.theta)};
  const Pose2 goal = shifted({problem.goal.x, problem.goal.y, normalizeAngle(problem.goal.theta)}, -ox, -oy);
  PlanResult result;
  const auto t_world = Clock::now();
  const CollisionWorld world(shifted(problem.world, -ox, -oy), problem.car,
                             CollisionConfig{.margin_m = config.cprm.collision_margin_m});
  result.timings.push_back({"world", msSince(t_world)});

  auto blocked = [&](const Pose2& local, const Pose2& global, PlanStatus status, const char* what) {
    if (world.collidesExact(local)) {
      result.status = status;
      result.reason = std::string(what) + " pose " + describe(global) + " overlaps an obstacle or leaves the bounds";
      return true;
    }
    if (world.collides(local)) {
      result.status = status;
      result.reason = std::string(what) + " pose " + describe(global) + " is closer than the collision margin (" +
                      std::to_string(world.margin_m()) + " m) to an obstacle or the bounds";
      return true;
    }
    return false;
  };
  if (!blocked(start, problem.start, PlanStatus::StartInCollision, "start") &&
      !blocked(goal, problem.goal, PlanStatus::GoalInCollision, "goal")) {
    CprmOutcome outcome = planCprm(world, config.cprm, start, goal, deadline);
    result.status = outcome.status;
    result.reason = outcome.reason;
    result.roadmap = outcome.stats;
    result.timings.insert(result.timings.end(), outcome.timings.begin(), outcome.timings.end());
    if (outcome.status == PlanStatus::Solved) {
      const auto t_metrics = Clock::now();
      result.metrics = computeMetrics(outcome.path, [&](const Pose2& p) { return world.clearance(p); });
      result.cost = outcome.cost;
      std::vector<Segment> segs;
      for (const Segment& sg : outcome.path.segments())
        segs.push_back({shifted(sg.start, ox, oy), sg.length_m, sg.curvature, sg.gear});
      // The first segment starts at the start exactly, not at start − origin + origin.
      if (!segs.empty()) segs.front().start = {problem.start.x, problem.start.y, start.theta};
      result.path = Path(std::move(segs));
      result.timings.push_back({"metrics", msSince(t_metrics)});
    }
  }
  result.plan_ms = msSince(t0);
  return result;
}

}  // namespace hypark
