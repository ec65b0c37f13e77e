// libFuzzer target: the local planners (Reeds–Shepp and line–arc–line) on
// arbitrary poses and cars. Besides not crashing, every returned path must
// keep what the planners promise: it starts exactly at the requested start
// and ends at the requested goal, its segments join up, every number in it is
// finite, its curvature stays within the car's limit, a line–arc–line is one
// gear and never shorter than the Reeds–Shepp distance, and the Reeds–Shepp
// path is the shortest of its candidates.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/car_model.h"
#include "core/path.h"
#include "core/path_metrics.h"
#include "fuzz/expect_input_error.h"
#include "fuzz/fuzz_bytes.h"
#include "plan/line_arc_line.h"
#include "plan/reeds_shepp.h"

namespace {

using namespace hypark;

/// The planners promise 1e-9 m for inputs of size ~100 m; rounding grows
/// with the size of the numbers involved, so the tolerance is relative to it.
struct Tolerance {
  double pos_m;
  double angle_rad{1e-9};
};

Tolerance tolerance(const Pose2& a, const Pose2& b, double radius_m, double path_length_m) {
  const double size =
      std::max({100.0, std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y), radius_m, path_length_m});
  return {1e-11 * size};
}

/// Comparing Reeds–Shepp lengths is worse conditioned than reaching the goal:
/// the formulas work in radii, and for poses D apart an angle of a word is
/// only known to ~eps·r/D, i.e. ~eps·r²/D metres of length (0.1 m for a 1e9 m
/// radius and 100 m; 1e-12 m for a car). Floored at D = 1e-6·r.
double lengthCompareTolerance(const Tolerance& tol, const Pose2& a, const Pose2& b, double radius_m) {
  return tol.pos_m + 1e-12 * radius_m * std::min(1e6, radius_m / std::max(distance(a, b), 1e-300));
}

std::string str(const Pose2& p) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << p.x << ", " << p.y << ", " << p.theta << ")";
  return s.str();
}

std::string context(const char* planner, const Pose2& from, const Pose2& to, double radius_m) {
  std::ostringstream s;
  s.precision(17);
  s << planner << " from " << str(from) << " to " << str(to) << " radius " << radius_m << ": ";
  return s.str();
}

bool finite(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }

bool near(const Pose2& a, const Pose2& b, const Tolerance& tol) {
  return std::hypot(a.x - b.x, a.y - b.y) <= tol.pos_m && std::abs(normalizeAngle(a.theta - b.theta)) <= tol.angle_rad;
}

/// The properties every local-planner path has, whichever planner made it.
void checkPath(const Path& path, const Pose2& from, const Pose2& to, double radius_m, const std::string& ctx) {
  const Tolerance tol = tolerance(from, to, radius_m, path.length());
  if (path.empty()) {
    if (!near(from, to, tol)) fuzz::violated(ctx + "empty path between distinct poses");
    return;
  }
  if (!(path.start() == from)) fuzz::violated(ctx + "starts at " + str(path.start()) + ", not exactly at the start");
  const double max_curvature = 1.0 / radius_m;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Segment& s = path.segments()[i];
    const std::string seg = ctx + "segment " + std::to_string(i) + " ";
    if (!finite(s.start) || !std::isfinite(s.length_m) || !std::isfinite(s.curvature))
      fuzz::violated(seg + "is not finite");
    if (!(s.length_m > 0.0)) fuzz::violated(seg + "has length <= 0");
    if (s.gear != Gear::Forward && s.gear != Gear::Reverse) fuzz::violated(seg + "has no valid gear");
    if (std::abs(s.curvature) > max_curvature) fuzz::violated(seg + "turns tighter than the car can");
    if (!finite(s.end())) fuzz::violated(seg + "ends at a non-finite pose");
    if (i > 0 && !near(path.segments()[i - 1].end(), s.start, tol))
      fuzz::violated(seg + "does not start where the previous one ends");
  }
  if (!near(path.end(), to, tol))
    fuzz::violated(ctx + "ends at " + str(path.end()) + ", not at the goal (tolerance " + std::to_string(tol.pos_m) +
                   " m)");
  // Escapes are driven backwards: the reversed path must join the same poses.
  const Path back = reversed(path);
  if (!near(back.start(), path.end(), tol) || !near(back.end(), path.start(), tol))
    fuzz::violated(ctx + "the reversed path does not join the same poses");
}

void checkReedsShepp(const Pose2& from, const Pose2& to, double radius_m) {
  const std::string ctx = context("reedsSheppShortest", from, to, radius_m);
  const Path path = reedsSheppShortest(from, to, radius_m);
  checkPath(path, from, to, radius_m, ctx);
  const Tolerance tol = tolerance(from, to, radius_m, path.length());
  const double length = reedsSheppLength(from, to, radius_m);
  if (!std::isfinite(length)) fuzz::violated(ctx + "reedsSheppLength is not finite");
  if (std::abs(length - path.length()) > tol.pos_m + 5e-12 * radius_m)
    fuzz::violated(ctx + "reedsSheppLength " + std::to_string(length) + " differs from the path's length " +
                   std::to_string(path.length()));
  if (path.length() < distance(from, to) - tol.pos_m) fuzz::violated(ctx + "shorter than the straight line");
  if (countCusps(path) > 2) fuzz::violated(ctx + "a shortest Reeds–Shepp path has more than 2 cusps");
  const double compare_m = lengthCompareTolerance(tol, from, to, radius_m);
  // Driving a path backwards joins the same poses the other way round: the
  // distance is symmetric.
  const double back = reedsSheppLength(to, from, radius_m);
  if (std::abs(back - length) > compare_m)
    fuzz::violated(ctx + "not symmetric: back " + std::to_string(back) + " vs " + std::to_string(length));
  for (const Path& candidate : reedsSheppCandidates(from, to, radius_m)) {
    checkPath(candidate, from, to, radius_m, ctx + "candidate: ");
    if (candidate.length() < path.length() - compare_m)
      fuzz::violated(ctx + "a candidate is shorter than the shortest");
  }
}

/// `compare_reeds_shepp`: whether Reeds–Shepp is defined for these inputs.
void checkLineArcLine(const Pose2& p1, const Pose2& p2, Gear gear, double radius_m, bool compare_reeds_shepp) {
  const std::string ctx =
      context(gear == Gear::Forward ? "lineArcLine(forward)" : "lineArcLine(reverse)", p1, p2, radius_m);
  const std::optional<Path> path = lineArcLine(p1, p2, gear, radius_m);
  const std::optional<double> length = lineArcLineLength(p1, p2, gear, radius_m);
  if (path.has_value() != length.has_value()) fuzz::violated(ctx + "lineArcLine and lineArcLineLength disagree");
  if (!path) return;
  checkPath(*path, p1, p2, radius_m, ctx);
  const Tolerance tol = tolerance(p1, p2, radius_m, path->length());
  if (path->size() > 2) fuzz::violated(ctx + "more than a line and an arc");
  for (const Segment& s : path->segments())
    if (s.gear != gear) fuzz::violated(ctx + "a segment is driven in the other gear");
  if (std::abs(*length - path->length()) > tol.pos_m) fuzz::violated(ctx + "lineArcLineLength differs from the path");
  // Reeds–Shepp is the shortest of all paths with this turning radius. To
  // where the path really ends: near-collinear poses (1e-9 m apart sideways)
  // are joined by a straight line, and the Reeds–Shepp distance to a pose a
  // hair to the side is much longer (it grows like the square root).
  // The end pose is rounded too (~tol.pos_m / 100 sideways), and a sideways
  // offset ε costs a Reeds–Shepp path ~sqrt(r·ε) of S-curve: allow for that.
  const double rounding_m = 2.0 * std::sqrt(radius_m * tol.pos_m / 100.0);
  if (compare_reeds_shepp && path->length() < reedsSheppLength(p1, path->end(), radius_m) -
                                                  lengthCompareTolerance(tol, p1, path->end(), radius_m) - rounding_m)
    fuzz::violated(ctx + "shorter than the Reeds–Shepp distance");
  // The same curve driven the other way: same length.
  if (const auto back = lineArcLineLength(p2, p1, opposite(gear), radius_m))
    if (std::abs(*back - *length) > tol.pos_m) fuzz::violated(ctx + "the curve driven backwards has another length");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::FuzzBytes in(data, size);
  CarModel car;
  car.wheelbase_m = in.length(3.0);
  car.max_steer_rad = in.angle();
  Pose2 from{in.length(10.0), in.length(10.0), 0.0};
  from.theta = normalizeAngle(in.angle());
  Pose2 to{in.length(10.0), in.length(10.0), 0.0};
  to.theta = normalizeAngle(in.angle());
  try {
    car.validate();
  } catch (const std::invalid_argument&) {
    return 0;  // not a car: the planners are not meant for it
  }
  const double radius = car.minTurningRadius_m();
  // Where Reeds–Shepp must refuse the input, and where it may (documented in
  // reeds_shepp.h); everything else must give a path.
  const double radii = std::hypot(to.x - from.x, to.y - from.y) / radius;
  const bool in_range =
      std::max({std::abs(from.x), std::abs(from.y), std::abs(to.x), std::abs(to.y)}) <= kLocalPlannerMaxCoordinate_m;
  const bool must_refuse = !finite(from) || !finite(to) || !in_range || !(radii <= kReedsSheppMaxRadii);
  const bool may_refuse = must_refuse || !std::isfinite((radii + kReedsSheppTurnsRadii) * radius);
  if (!finite(from) || !finite(to) || !in_range)
    for (const Gear gear : {Gear::Forward, Gear::Reverse})
      if (lineArcLine(from, to, gear, radius) || lineArcLineLength(from, to, gear, radius))
        fuzz::violated(context("lineArcLine", from, to, radius) + "accepted out-of-range poses");
  if (must_refuse) {
    try {
      (void)reedsSheppShortest(from, to, radius);
    } catch (const std::invalid_argument&) {
      return 0;
    }
    fuzz::violated(context("reedsSheppShortest", from, to, radius) + "accepted out-of-range poses");
  }
  bool reeds_shepp_refused = false;
  try {
    checkReedsShepp(from, to, radius);
  } catch (const std::invalid_argument& e) {
    if (!may_refuse) fuzz::violated(context("reedsShepp", from, to, radius) + "refused: " + e.what());
    reeds_shepp_refused = true;
  }
  checkLineArcLine(from, to, Gear::Forward, radius, !reeds_shepp_refused);
  checkLineArcLine(from, to, Gear::Reverse, radius, !reeds_shepp_refused);
  return 0;
}
