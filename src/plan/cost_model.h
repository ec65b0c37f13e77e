#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/path.h"
#include "core/path_metrics.h"
#include "plan/cost_world.h"
#include "plan/trajectory.h"

namespace hypark {

/// Weights of the one path cost used by every search in hypark (C-PRM,
/// hybridization and the shortcut pass). Its unit is the second: what a
/// driver (and the TPCAP ranking) values first is how long the maneuver takes.
///
///   cost = time_per_s · T + length_per_m · L + reverse_per_m · L_reverse
///        + cusp · cusps + smooth_per_inv_m · Σ|Δκ|
///        + clearance_per_m · ∫ max(0, 1 − d(s)/safe_distance_m) ds
///        + live_lane_per_m · ∫_{r(s) > 0} (1 + r(s)/kLiveLaneDepthScale_m) ds
///
/// T is the maneuver's time at `limits` (the trajectory's own speed model),
/// written additively: every metre takes 1/v of its segment (its gear's
/// limit, lower in a turn where `limits` caps the tracked point's speed),
/// every stroke (a run in one gear) adds v/(2a) for starting and v/(2a) for
/// stopping at the gear's limit, every cusp the dwell. That is
/// timeParameterize()'s duration exactly for every stroke of at least v²/a
/// (4 m forward, 1 m in reverse with the defaults) with one limit all along;
/// a shorter stroke, which never reaches the limit, is charged up to v/a more
/// than it takes, so a string of centimetre strokes costs what a driver
/// thinks of it. Where the limit changes within a stroke (a capped turn),
/// braking from v1 to v2 < v1 before it, and speeding up after it, each take
/// (v1 − v2)²/(2a·v1) more than charged.
/// d(s) is the footprint's distance to what the car must not touch, r(s) how
/// deep it reaches into a live lane (PlanProblem::live_lanes, measured across
/// the lane: deepestReach): every metre driven with any of the footprint
/// over a lane that traffic uses costs live_lane_per_m seconds, and as much
/// again for every kLiveLaneDepthScale_m of depth. Every
/// term is non-negative and charged per segment or per joint, so
/// Dijkstra/A* search it exactly. Defaults are the `fewest-reversals` preset.
struct CostWeights {
  double time_per_s{1.0};
  double length_per_m{0.1};
  double cusp{3.0};  ///< seconds on top of the cusp's own standstill (about 2 s)
  double reverse_per_m{0.1};
  double smooth_per_inv_m{0.5};
  double clearance_per_m{1.0};
  double safe_distance_m{0.3};
  /// Seconds per metre driven with the footprint over a live lane, times
  /// (1 + depth / kLiveLaneDepthScale_m): a corner 0.5 m into the lane for
  /// 3 m costs 9 s, about two cusps, so a maneuver that keeps out of the
  /// traffic's way wins over one more cusp; grazing it for a metre costs
  /// about 1 s. 0 turns the term off.
  double live_lane_per_m{1.0};
  /// The speed model of the time term: the limits the maneuver is driven with.
  TrajectoryLimits limits;

  friend bool operator==(const CostWeights&, const CostWeights&) = default;
};

/// The depth into a live lane that doubles the live-lane term's price per
/// metre: a metre driven a quarter of a metre deep into the traffic's lane
/// costs twice one that merely grazes it.
inline constexpr double kLiveLaneDepthScale_m = 0.25;

/// Sample spacing of the live-lane term: the price of being in the traffic's
/// way needs no finer integral, and a search prices every roadmap edge.
inline constexpr double kLiveLaneSpacing_m = 0.25;

/// A named set of weights: what `--objective` and a scenario's
/// `planner.objective` choose.
struct CostPreset {
  std::string_view name;
  CostWeights weights;
};

/// The one table of presets (shortest, fewest-reversals, smooth, safe), in
/// the order they are listed to users; every name, help text and message
/// comes from it.
const std::vector<CostPreset>& costPresets();
inline constexpr std::string_view kDefaultCostPreset = "fewest-reversals";

/// The weights of the preset `name`. Throws std::invalid_argument naming the
/// value and the valid names for an unknown name.
CostWeights costPreset(std::string_view name);
/// The presets' names, in table order.
const std::vector<std::string>& costPresetNames();
/// "shortest, fewest-reversals, smooth, safe", with `default_mark` (e.g.
/// " (default)") after the default preset's name.
std::string costPresetNameList(std::string_view default_mark = "");

/// Throws std::invalid_argument naming the flag for negative or non-finite
/// weights, and when no term grows with distance (w-time and w-length both 0).
void validate(const CostWeights& w);

/// The least cost of one metre in any gear (the A* heuristic's slope).
double costPerMetreLowerBound(const CostWeights& w);

/// Time, length and reverse terms of one segment (what is known without the world).
double segmentCost(const Segment& s, const CostWeights& w);

/// Cost of a gear change between two segments: the cusp weight and its time
/// (stopping, the dwell, starting again), without the curvature jump.
double cuspCost(Gear before, Gear after, const CostWeights& w);

/// Cost of the joint between two consecutive segments (cusp and curvature jump).
double jointCost(const Segment& before, const Segment& after, const CostWeights& w);

/// Time to start the maneuver from rest in `first` gear, or to stop it at its
/// end in the `last` gear (v/(2a) each).
double endCost(Gear g, const CostWeights& w);

/// Clearance penalty of a segment by the midpoint rule on samples every
/// `spacing_m` or closer (0 when the weight is 0). When `body_radius_m` ≥ 0 is
/// the largest distance of a car point from the rear axle, the clearance can
/// change by at most (1 + |κ|·body_radius_m) per metre driven, so samples that
/// provably see no penalty are skipped: same value, far fewer queries.
double clearancePenalty(const Segment& s, const CostWeights& w, const ClearanceFn& clearance, double spacing_m = 0.1,
                        double body_radius_m = -1.0);

/// Live-lane penalty of a segment, live_lane_per_m · ∫_{r > 0} (1 + r /
/// kLiveLaneDepthScale_m) ds, by the midpoint rule on samples every
/// `spacing_m` or closer (0 when the weight is 0 or there is no `reach`).
/// With `body_radius_m` >= 0 (as in clearancePenalty) the footprint comes at
/// most (1 + |κ|·body_radius_m) closer to a lane per metre driven, so the
/// samples a lane's gap proves outside it are skipped: same value, fewer queries.
double liveLanePenalty(const Segment& s, const CostWeights& w, const LaneReachFn& reach,
                       double spacing_m = kLiveLaneSpacing_m, double body_radius_m = -1.0);

/// The world terms of a segment (clearance and live lanes) for `world`.
double worldPenalty(const Segment& s, const CostWeights& w, const CostWorld& world);

/// Cost of `p`'s segments and internal joints (and the world terms `world`
/// measures), without the start and end terms: the cost of `p` as one edge
/// of a route.
double motionCost(const Path& p, const CostWeights& w, const CostWorld& world = {});

/// Full cost of a path as a maneuver: motionCost plus starting and stopping.
double pathCost(const Path& p, const CostWeights& w, const CostWorld& world = {});

/// motionCost(p, w, world) when it plus `added` is below `cap`, nullopt when
/// it is not: the same value and the same decision as computing it and then
/// comparing, but the clearance sampling stops as soon as the sum so far
/// shows the cap reached. A search that only wants to know whether a
/// candidate is cheaper saves most queries of a costlier one.
std::optional<double> motionCostBelow(const Path& p, const CostWeights& w, const CostWorld& world, double cap,
                                      double added = 0.0);

/// pathCost when it is below `cap`, nullopt when it is not (as motionCostBelow).
std::optional<double> pathCostBelow(const Path& p, const CostWeights& w, const CostWorld& world, double cap);

}  // namespace hypark
