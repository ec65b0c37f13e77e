#include "plan/maneuver_planner.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "collision/collision_world.h"
#include "plan/cost_model.h"
#include "plan/cprm_planner.h"
#include "plan/path_hybridization.h"
#include "plan/path_shortcut.h"
#include "plan/random.h"
#include "plan/roadmap_library.h"
#include "plan/trajectory.h"

namespace hypark {

namespace {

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

std::vector<Obstacle> shifted(std::vector<Obstacle> obstacles, double dx, double dy) {
  for (Obstacle& o : obstacles)
    for (Point2& p : o.points) p = {p.x + dx, p.y + dy};
  return obstacles;
}

std::vector<LaneStrip> shifted(std::vector<LaneStrip> lanes, double dx, double dy) {
  for (LaneStrip& l : lanes)
    for (Point2& p : l.centreline) p = {p.x + dx, p.y + dy};
  return lanes;
}

// Back from the local frame; the first segment starts at the problem's start
// exactly, not at start − origin + origin.
Path toProblemFrame(const Path& local, const Pose2& start, double ox, double oy) {
  std::vector<Segment> segs;
  for (const Segment& sg : local.segments())
    segs.push_back({shifted(sg.start, ox, oy), sg.length_m, sg.curvature, sg.gear});
  if (!segs.empty()) segs.front().start = {start.x, start.y, normalizeAngle(start.theta)};
  return Path(std::move(segs));
}

// The seed of run i: run 0 uses the configured seed (so k = 1 is plain
// C-PRM with that seed), the others a stream derived from it.
std::uint64_t runSeed(std::uint64_t seed, int i) {
  if (i == 0) return seed;
  Rng rng(seed ^ (0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(i)));
  return rng.next();
}

/// Where a run's roadmaps come from: built over `world` (the static world,
/// without the lazy obstacles), looked up in and added to `library` when given.
struct RoadmapSource {
  const CollisionWorld& world;
  const RoadmapWorldKey& key;
  RoadmapLibrary* library{nullptr};

  RoadmapRounds rounds(const CprmConfig& base) const {
    return library ? RoadmapRounds(world, base, key, *library) : RoadmapRounds(world, base);
  }
};

// The k independent C-PRM runs on a small thread pool. Each run writes only
// its own slot, so the outcome does not depend on the number of threads.
std::vector<CprmOutcome> runCprmPool(const CollisionWorld& world, const RoadmapSource& source,
                                     const HybridConfig& config, const Pose2& start, const Pose2& goal,
                                     const CostWorld& cost, Deadline deadline) {
  const int k = std::max(1, config.k);
  std::vector<CprmOutcome> runs(static_cast<std::size_t>(k));
  EscapeConfig escape_config{.max_moves = config.cprm.escape_depth};
  escape_config.min_move_m = std::max(escape_config.min_move_m, config.cprm.min_stroke_m);
  // The escapes are searched once, by the first run that asks, while the
  // other runs wait for them: the search gets the threads.
  escape_config.threads = std::max(1, config.threads);
  const QueryEscapes escapes(world, start, goal, escape_config, deadline);
  // A roadmap per run (Berger et al.); or, shared, one for all k runs
  // (built by whichever asks first, the same whichever it is), each run but
  // the first searching it with its own edge-cost noise.
  const RoadmapRounds shared = source.rounds(config.cprm);
  std::atomic<int> next{0};
  auto work = [&]() {
    for (int i = next++; i < k; i = next++) {
      CprmConfig c = config.cprm;
      if (config.shared_roadmap) {
        if (i > 0) {
          c.query_seed = runSeed(config.cprm.seed, i);
          c.query_cost_noise = config.run_cost_noise;
        }
      } else {
        c.seed = runSeed(config.cprm.seed, i);
      }
      // Only run 0 grows its roadmap when the first one holds no route: the
      // denser rounds cost several times a run, and hybridization needs just
      // one solved input (run 0 is the k = 1 plan), not six.
      if (i > 0) c.roadmap_rounds = 1;
      const RoadmapRounds own = source.rounds(c);
      runs[static_cast<std::size_t>(i)] =
          planCprm(world, c, start, goal, escapes, cost, deadline, config.shared_roadmap ? &shared : &own);
    }
  };
  const int threads = std::clamp(config.threads, 1, k);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return runs;
}

std::string describe(const Pose2& p) {
  std::ostringstream o;
  o.precision(6);
  o << std::fixed << "(" << p.x << ", " << p.y << ", " << p.theta << " rad)";
  return o.str();
}

bool hasArea(const Bounds& b) { return b.width() > 0.0 && b.height() > 0.0; }

}  // namespace

Point2 lotOrigin(const PlanProblem& problem) {
  const Bounds& b = problem.world.bounds;
  if (hasArea(b) && std::isfinite(b.min_x) && std::isfinite(b.min_y)) return {b.min_x, b.min_y};
  return {problem.start.x, problem.start.y};
}

RoadmapKey firstRoadmapKey(const PlanProblem& problem, const HybridConfig& config) {
  const Point2 o = lotOrigin(problem);
  return roadmapKey(roadmapWorldKey(shifted(problem.world, -o.x, -o.y), problem.car,
                                    CollisionConfig{.margin_m = config.cprm.collision_margin_m}),
                    config.cprm);
}

PlanResult planManeuver(const PlanProblem& problem, const HybridConfig& config, const std::atomic<bool>* cancel,
                        RoadmapLibrary* roadmaps) {
  const auto t0 = Clock::now();
  problem.car.validate();
  validate(config.cprm.weights);
  requireFinite("start", problem.start);
  requireFinite("goal", problem.goal);
  for (const LaneStrip& lane : problem.live_lanes) validate(lane);
  const Deadline deadline(t0 + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double, std::milli>(config.cprm.time_budget_ms)),
                          cancel);

  if (std::hypot(problem.goal.x - problem.start.x, problem.goal.y - problem.start.y) < 1e-9 &&
      std::abs(normalizeAngle(problem.goal.theta - problem.start.theta)) < 1e-9) {
    PlanResult trivial;
    trivial.status = PlanStatus::Solved;
    trivial.reason = "the start is the goal";
    trivial.plan_ms = msSince(t0);
    return trivial;  // an empty path: nothing to drive
  }
  const Point2 origin = lotOrigin(problem);
  const double ox = origin.x, oy = origin.y;
  const Pose2 start = shifted({problem.start.x, problem.start.y, normalizeAngle(problem.start.theta)}, -ox, -oy);
  const Pose2 goal = shifted({problem.goal.x, problem.goal.y, normalizeAngle(problem.goal.theta)}, -ox, -oy);
  PlanResult result;
  const WorldSpec static_world = shifted(problem.world, -ox, -oy);
  WorldSpec local_world = static_world;
  for (Obstacle& o : shifted(problem.lazy_obstacles, -ox, -oy)) local_world.obstacles.push_back(std::move(o));
  const std::vector<LaneStrip> local_lanes = shifted(problem.live_lanes, -ox, -oy);
  // One attempt with a given collision margin; returns whether a smaller
  // margin could change the answer.
  auto attempt = [&](double margin_m) {
    result = PlanResult{};
    bool margin_blocked = false;
    const auto t_world = Clock::now();
    const CollisionConfig collision{.margin_m = margin_m};
    const CollisionWorld world(local_world, problem.car, collision);
    // The roadmaps' world: the static one, without the lazy obstacles.
    std::optional<CollisionWorld> roadmap_world;
    if (!problem.lazy_obstacles.empty()) roadmap_world.emplace(static_world, problem.car, collision);
    const RoadmapWorldKey roadmap_key =
        roadmaps ? roadmapWorldKey(static_world, problem.car, collision) : RoadmapWorldKey{};
    const RoadmapSource source{roadmap_world ? *roadmap_world : world, roadmap_key, roadmaps};
    const CostWorld cost = costWorld(world, config.cprm.weights, local_lanes);
    result.collision_margin_m = margin_m;
    result.timings.push_back({"world", msSince(t_world)});

    auto blocked = [&](const Pose2& local, const Pose2& global, PlanStatus status, const char* what) {
      // The message says what is in the way (the one place worth the slow lookup).
      if (world.collidesExact(local)) {
        std::string blocker = world.blockerOf(local, false);
        if (blocker.empty()) blocker = "an obstacle";
        result.status = status;
        result.reason = std::string(what) + " pose " + describe(global) +
                        (blocker == "the bounds" ? " leaves the bounds" : " overlaps " + blocker);
        return true;
      }
      if (world.collides(local)) {
        margin_blocked = true;
        result.status = status;
        result.reason = std::string(what) + " pose " + describe(global) + " is closer than the collision margin (" +
                        std::to_string(world.margin_m()) + " m) to " +
                        (world.blockerOf(local, true).empty() ? "an obstacle" : world.blockerOf(local, true));
        return true;
      }
      return false;
    };
    const bool ends_free = !blocked(start, problem.start, PlanStatus::StartInCollision, "start") &&
                           !blocked(goal, problem.goal, PlanStatus::GoalInCollision, "goal");
    if (ends_free && !world.bodyMayTravel(start, goal)) {
      // Shown impossible: no amount of roadmap would find a way.
      result.status = PlanStatus::NoPath;
      std::ostringstream o;
      o << "the goal is enclosed apart from the start: no gap lets the car's width (" << problem.car.width_m
        << " m) through from one to the other";
      result.reason = o.str();
    } else if (ends_free) {
      const auto t_cprm = Clock::now();
      std::vector<CprmOutcome> runs = runCprmPool(world, source, config, start, goal, cost, deadline);
      const double cprm_wall_ms = msSince(t_cprm);
      // Phase times summed over the k runs (CPU time; the runs overlap on the pool).
      for (const CprmOutcome& r : runs)
        for (const PhaseTiming& t : r.timings) addTiming(result.timings, t.phase, t.ms);
      result.timings.push_back({"cprm_wall", cprm_wall_ms});
      result.roadmap = runs.front().stats;
      std::vector<Path> inputs;
      for (const CprmOutcome& r : runs)
        if (r.status == PlanStatus::Solved) inputs.push_back(r.path);
      if (inputs.empty()) {
        result.status = runs.front().status;
        result.reason = runs.front().reason;
      } else {
        result.status = PlanStatus::Solved;
        Path local = inputs.front();
        auto metricsOf = [&](const Path& p, double clearance_spacing_m = 0.05) {
          // Only the smallest clearance is reported: a pose the distance
          // field shows to be no nearer than the smallest so far needs no
          // exact (FCL) figure. The minimum is the same, to the bit.
          double smallest = std::numeric_limits<double>::infinity();
          const ClearanceFn below_smallest = [&](const Pose2& q) {
            const double c = world.clearanceBelow(q, smallest);
            smallest = std::min(smallest, c);
            return c;
          };
          PathMetrics m = computeMetrics(p, below_smallest, clearance_spacing_m);
          m.duration_s = maneuverDuration_s(p, config.cprm.weights.limits);
          m.live_lane_intrusion_m = deepestIntrusionAlong_m(local_lanes, problem.car, p);
          return m;
        };
        result.cost = runs.front().cost;
        // Cancelled (Ctrl-C): no hybrid graph, whose building over k inputs
        // takes seconds before it looks at the clock; the best input it is.
        if (config.k > 1 && !deadline.cancelled()) {
          // Hybridize, then again with the hybrid among the inputs: its states
          // open crossovers the first graph did not have. Stop when a round
          // no longer lowers the cost.
          std::vector<Path> pool = inputs;
          double best = std::numeric_limits<double>::infinity();
          for (int round = 0; round < std::max(1, config.hybrid_rounds); ++round) {
            const HybridizationOutcome h = hybridize(pool, world, config.cprm.weights, cost, config, deadline);
            addTiming(result.timings, "hybrid_graph", h.graph_ms);
            addTiming(result.timings, "hybrid_search", h.search_ms);
            addTiming(result.timings, "hybrid_checks", h.check_ms);
            if (round == 0) result.hybrid = {h.states, h.edges, h.crossovers_checked, h.crossovers_rejected, 0};
            result.hybrid.lazy_iterations += h.lazy_iterations;
            const bool improved = h.cost < best - 1e-9;
            if (improved) {
              best = h.cost;
              local = h.path;
              result.cost = h.cost;
            }
            if (!improved || deadline.passed()) break;
            pool.push_back(h.path);
          }
          const auto t_shortcut = Clock::now();
          const ShortcutOutcome sc = shortcutPath(local, world, config.cprm.weights, cost,
                                                  ShortcutConfig{.min_stroke_m = config.cprm.min_stroke_m}, deadline);
          result.shortcut = {result.cost, sc.improvements, sc.candidates, sc.checks};
          if (sc.cost < result.cost) {
            local = sc.path;
            result.cost = sc.cost;
          }
          result.timings.push_back({"shortcut", msSince(t_shortcut)});
        }
        // The searches cannot see a stroke's whole length (it spans edges):
        // a plan with a stroke shorter than the user allows gives way to the
        // cheapest input without one, or is refused.
        const double min_stroke = config.cprm.min_stroke_m;
        if (!strokesAtLeast(local, min_stroke)) {
          const double shortest = computeMetrics(local).min_stroke_m;
          std::optional<std::pair<double, Path>> best;
          for (const Path& in : inputs) {
            if (!strokesAtLeast(in, min_stroke)) continue;
            const double c = pathCost(in, config.cprm.weights, cost);
            if (!best || c < best->first) best = std::pair{c, in};
          }
          if (best) {
            result.cost = best->first;
            local = best->second;
          } else {
            result.status = PlanStatus::NoPath;
            std::ostringstream o;
            o << "no maneuver found whose strokes are all at least --min-stroke-m " << min_stroke
              << " m (the best found has a stroke of " << shortest << " m)";
            result.reason = o.str();
            result.cost = 0.0;
            return true;
          }
        }
        const auto t_metrics = Clock::now();
        result.metrics = metricsOf(local);
        result.path = toProblemFrame(local, problem.start, ox, oy);
        if (config.k > 1)
          for (const Path& in : inputs) {
            result.input_paths.push_back(toProblemFrame(in, problem.start, ox, oy));
            result.input_metrics.push_back(metricsOf(in, 0.1));
            result.input_costs.push_back(pathCost(in, config.cprm.weights, cost));
          }
        result.timings.push_back({"metrics", msSince(t_metrics)});
      }
    }
    // A smaller margin may help when nothing was found, not when the clock stopped the attempt.
    return margin_blocked || result.status == PlanStatus::NoPath ||
           (result.status == PlanStatus::BudgetExhausted && !deadline.passed());
  };
  // A slot barely longer than the car (TPCAP Case 7) can need more room than
  // the margin leaves: when nothing is found (and the safety stop has not
  // been reached), plan once more
  // with the tight margin. The path is still checked with the full footprint,
  // grown by that smaller margin.
  const auto t_first = Clock::now();
  if (attempt(config.cprm.collision_margin_m) && config.cprm.tight_margin_m > 0.0 &&
      config.cprm.tight_margin_m < config.cprm.collision_margin_m && !deadline.passed()) {
    const double first_ms = msSince(t_first);
    attempt(config.cprm.tight_margin_m);
    result.timings.insert(result.timings.begin(), PhaseTiming{"first_margin_attempt", first_ms});
  }
  result.plan_ms = msSince(t0);
  return result;
}

}  // namespace hypark
