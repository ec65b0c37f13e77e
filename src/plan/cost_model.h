#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/path.h"
#include "core/path_metrics.h"

namespace hypark {

/// Weights of the one path cost used by every search in hypark (C-PRM and
/// hybridization). The cost is additive over segments and joints:
///
///   cost = length_per_m · L + reverse_per_m · L_reverse + cusp · cusps
///        + smooth_per_inv_m · Σ|Δκ| + clearance_per_m · ∫ max(0, 1 − d(s)/safe_distance_m) ds
///
/// where d(s) is the footprint's distance to the nearest obstacle. All terms are
/// non-negative, so Dijkstra/A* apply. Defaults are the `fewest-reversals` preset.
struct CostWeights {
  double length_per_m{1.0};
  double cusp{100.0};  ///< a reverse motion costs as much as 100 m of driving
  double reverse_per_m{0.5};
  double smooth_per_inv_m{0.5};
  double clearance_per_m{1.0};
  double safe_distance_m{0.3};

  friend bool operator==(const CostWeights&, const CostWeights&) = default;
};

/// Named presets: shortest, fewest-reversals (default), smooth, safe.
/// Throws std::invalid_argument naming the value for an unknown name.
CostWeights costPreset(std::string_view name);
const std::vector<std::string>& costPresetNames();

/// Throws std::invalid_argument naming the field for negative or non-finite weights.
void validate(const CostWeights& w);

/// Length and reverse terms of one segment (what is known without the world).
double segmentCost(const Segment& s, const CostWeights& w);

/// Cost of the joint between two consecutive segments (cusp and curvature jump).
double jointCost(const Segment& before, const Segment& after, const CostWeights& w);

/// Clearance penalty of a segment by the midpoint rule on samples every
/// `spacing_m` or closer (0 when the weight is 0). When `body_radius_m` ≥ 0 is
/// the largest distance of a car point from the rear axle, the clearance can
/// change by at most (1 + |κ|·body_radius_m) per metre driven, so samples that
/// provably see no penalty are skipped: same value, far fewer queries.
double clearancePenalty(const Segment& s, const CostWeights& w, const ClearanceFn& clearance, double spacing_m = 0.1,
                        double body_radius_m = -1.0);

/// Full cost of a path: segments, joints and (when given) clearance.
double pathCost(const Path& p, const CostWeights& w, const ClearanceFn& clearance = {}, double body_radius_m = -1.0);

}  // namespace hypark
