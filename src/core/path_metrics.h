#pragma once

#include <functional>
#include <limits>
#include <vector>

#include "core/path.h"

namespace hypark {

/// Quality figures of a path.
///
/// Smoothness is the total curvature discontinuity, sum over segment joints of
/// |κ_next − κ_prev| (1/m): every such jump is a point where the driver must
/// turn the wheel at standstill or the car deviates, so a line–arc–line with
/// gentle arcs scores low and a zig-zag of full-lock arcs high. A cusp joint
/// counts too (the wheel is turned while stopped, which also wears tyres).
struct PathMetrics {
  double length_m{0.0};
  int cusps{0};
  double reverse_length_m{0.0};
  double max_abs_curvature{0.0};
  double smoothness{0.0};
  double min_clearance_m{std::numeric_limits<double>::infinity()};
  /// The shortest stroke (a run in one gear, the first and last included):
  /// a stroke of a few centimetres is a move no driver makes.
  double min_stroke_m{0.0};
  /// How long the maneuver takes when driven (the planner fills it in from
  /// its speed model: plan/trajectory.h, maneuverDuration_s).
  double duration_s{0.0};
  /// The deepest reach of the footprint into a live lane, across the lane
  /// (the planner fills it in: deepestIntrusionAlong_m every 5 cm; 0 without
  /// live lanes).
  double live_lane_intrusion_m{0.0};
};

/// Clearance of the car at a pose: distance from its footprint to the nearest
/// thing it must not touch, obstacles and the edges of the workspace bounds
/// alike (CollisionWorld::clearance), so a path's min_clearance_m is how
/// close the car really came.
using ClearanceFn = std::function<double(const Pose2&)>;

int countCusps(const Path& p);
/// Length of each stroke of `p` (runs in one gear), in driving order.
std::vector<double> strokeLengths(const Path& p);
/// Every stroke of `p` is at least `min_stroke_m` long (to 1e-9 m); true for min_stroke_m ≤ 0.
bool strokesAtLeast(const Path& p, double min_stroke_m);
double curvatureJumps(const Path& p);

/// Metrics of `p`; clearance is sampled every `clearance_spacing_m` when a
/// clearance function is given, otherwise left at +inf.
PathMetrics computeMetrics(const Path& p, const ClearanceFn& clearance = {}, double clearance_spacing_m = 0.05);

}  // namespace hypark
