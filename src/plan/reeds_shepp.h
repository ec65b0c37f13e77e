#pragma once

#include <vector>

#include "core/path.h"
#include "core/pose2.h"
#include "plan/local_planner_limits.h"

namespace hypark {

/// The farthest apart, in turning radii, two poses may be. The word formulas
/// square distances in radii; beyond ~1e154 those overflow, every word is
/// rejected and there would be no path at all (far below that a maneuver
/// makes no sense anyway).
inline constexpr double kReedsSheppMaxRadii = 1e150;
/// A bound on what the arcs of a word add to the distance, in turning radii
/// (at most five pieces, each arc under 2π): a path is shorter than
/// (distance + this) radii, and that must be finite in metres.
inline constexpr double kReedsSheppTurnsRadii = 32.0;

/// Shortest Reeds–Shepp path (J. A. Reeds and L. A. Shepp, "Optimal paths for a
/// car that goes both forwards and backwards", Pacific J. Math. 145(2), 1990)
/// from `from` to `to` for a car whose rear axle turns with radius >=
/// turning_radius_m. Segments have curvature 0 or ±1/turning_radius_m and a
/// gear each; zero-length pieces are dropped. The path ends at `to` (within
/// 1e-9 m / 1e-9 rad for inputs of size ~100 m). Always exists for finite
/// inputs. For from == to the path is empty, and an empty Path reports the
/// default Pose2 as its start() and end(), not `from`.
///
/// The 48 words of the paper are searched (C|C|C, C|CC, CC|C, CSC, CCu|CuC,
/// C|CuCu|C, C|C(π/2)SC, CSC(π/2)|C, C|C(π/2)SC(π/2)|C); among words of equal
/// length (within 1e-12 of the radius) the one with fewer cusps wins. Only the
/// returned Path allocates.
///
/// Segment convention: an "L" piece has curvature +1/r, "R" −1/r, whatever the
/// gear, so that dθ/ds = gear·κ as everywhere in hypark (the convention of the
/// paper too: L− is a left steer driven backwards, turning clockwise).
///
/// Throws std::invalid_argument for non-finite poses, a radius that is not
/// finite and > 0 (or so small that 1/r overflows, or so large that the
/// path's length in metres would), a coordinate beyond
/// kLocalPlannerMaxCoordinate_m, or poses more than kReedsSheppMaxRadii
/// turning radii apart.
Path reedsSheppShortest(const Pose2& from, const Pose2& to, double turning_radius_m);

/// Length of reedsSheppShortest(from, to, turning_radius_m) without building
/// the path (no allocation): the Reeds–Shepp distance, a lower bound on the
/// length of any path with turning radius >= turning_radius_m.
double reedsSheppLength(const Pose2& from, const Pose2& to, double turning_radius_m);

/// Every candidate of all families (CSC, CCC, CCCC, CCSC, CCSCC with timeflip
/// and reflection, and backwards where it gives new words), for tests. Words
/// whose formula precondition fails are absent; each present one ends at `to`.
std::vector<Path> reedsSheppCandidates(const Pose2& from, const Pose2& to, double turning_radius_m);

}  // namespace hypark
