#pragma once

#include <optional>

#include "core/path.h"
#include "plan/local_planner_limits.h"

namespace hypark {

/// The C-PRM local planner ("reverse-engineered" C-PRM, Berger et al. 2010,
/// Fig. 2): drive straight from p1 along its heading, turn on one circular arc
/// tangent to both heading lines, drive straight into p2, all in one gear.
///
/// With p1 + a·u1 = p2 + b·u2 the intersection of the heading lines, forward
/// needs a > 0 and b < 0 (the corner lies ahead of p1 and behind p2), reverse
/// a < 0 and b > 0. With d = min(|a|, |b|) and Δ the heading change, the arc
/// radius is R = d·cot(|Δ|/2) (the largest arc that fits) and the length
/// ||a| − |b|| + R·|Δ|. Infeasible when R < min_radius_m, when the headings are
/// opposite, or when they are parallel and p2 is not straight ahead (behind,
/// for reverse) on p1's heading line; and for poses that are not finite or
/// have a coordinate beyond kLocalPlannerMaxCoordinate_m.
std::optional<Path> lineArcLine(const Pose2& p1, const Pose2& p2, Gear gear, double min_radius_m);

/// Length of lineArcLine(p1, p2, gear, r) without building it; nullopt when infeasible.
std::optional<double> lineArcLineLength(const Pose2& p1, const Pose2& p2, Gear gear, double min_radius_m);

}  // namespace hypark
