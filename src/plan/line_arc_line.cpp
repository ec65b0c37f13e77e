#include "plan/line_arc_line.h"

#include <cmath>

namespace hypark {

namespace {

// Headings closer than this to parallel are treated as parallel: the corner
// of the heading lines would lie more than ~1e9 times the pose distance away.
constexpr double kParallelSin = 1e-9;
// Lateral offset below which parallel poses count as collinear.
constexpr double kCollinear_m = 1e-9;

struct Geometry {
  double a{0};  // signed distance from p1 to the corner along u1
  double b{0};  // signed distance from p2 to the corner along u2
  double delta{0};
  double radius{0};
  bool straight{false};
  double length{0};
  double line_m{0};        // the straight part, ||a| − |b||
  bool line_first{false};  // |a| > |b|: the straight part comes before the arc
};

std::optional<Geometry> solve(const Pose2& p1, const Pose2& p2, Gear gear, double min_radius_m) {
  // Also refuses NaN and infinities.
  for (const double v : {p1.x, p1.y, p2.x, p2.y})
    if (!(std::abs(v) <= kLocalPlannerMaxCoordinate_m)) return std::nullopt;
  if (!std::isfinite(p1.theta) || !std::isfinite(p2.theta)) return std::nullopt;
  const double g = sign(gear);
  const double c1 = std::cos(p1.theta), s1 = std::sin(p1.theta);
  const double c2 = std::cos(p2.theta), s2 = std::sin(p2.theta);
  const double dx = p2.x - p1.x, dy = p2.y - p1.y;
  const double delta = normalizeAngle(p2.theta - p1.theta);
  const double det = c1 * s2 - s1 * c2;  // sin(Δ)
  if (std::abs(det) < kParallelSin) {
    if (std::abs(delta) > 1.0) return std::nullopt;  // opposite headings: no single turn joins them
    const double along = dx * c1 + dy * s1;
    const double lateral = -dx * s1 + dy * c1;
    if (std::abs(lateral) > kCollinear_m || g * along <= 0.0) return std::nullopt;
    return Geometry{.straight = true, .length = std::abs(along)};
  }
  // Solve a·u1 − b·u2 = p2 − p1, through a + b and a − b rather than by
  // Cramer's rule: for nearly opposite headings a and b are huge (the corner
  // is far away) and the straight part ||a| − |b|| = |a + b| would be lost to
  // cancellation (a U-turn then missed p2 by ~1e-7 m). With θ1,2 = m ∓ Δ/2
  // the factor cos(Δ/2) of sin(Δ) cancels exactly:
  //   a + b = (dx·sin m − dy·cos m) / sin(Δ/2),  a − b = (dx·cos m + dy·sin m) / cos(Δ/2).
  const double half = 0.5 * delta;
  const double m = p1.theta + half;
  const double cm = std::cos(m), sm = std::sin(m);
  const double sum = (dx * sm - dy * cm) / std::sin(half);
  const double diff = (dx * cm + dy * sm) / std::cos(half);
  const double a = 0.5 * (sum + diff);
  const double b = 0.5 * (sum - diff);
  if (g * a <= 0.0 || g * b >= 0.0) return std::nullopt;
  const double d = std::min(std::abs(a), std::abs(b));
  const double radius = d / std::tan(0.5 * std::abs(delta));
  if (radius < min_radius_m) return std::nullopt;
  // a and b have opposite signs here, so ||a| − |b|| = |a + b|, and |a| > |b|
  // iff a + b has the sign of a (g): decided on the sum, since a and b can be
  // so large that the sum is below their rounding.
  const double line = std::abs(sum);
  return Geometry{a, b, delta, radius, false, line + radius * std::abs(delta), line, g * sum > 0.0};
}

}  // namespace

std::optional<double> lineArcLineLength(const Pose2& p1, const Pose2& p2, Gear gear, double min_radius_m) {
  const auto geo = solve(p1, p2, gear, min_radius_m);
  if (!geo) return std::nullopt;
  return geo->length;
}

std::optional<Path> lineArcLine(const Pose2& p1, const Pose2& p2, Gear gear, double min_radius_m) {
  const auto geo = solve(p1, p2, gear, min_radius_m);
  if (!geo) return std::nullopt;
  Path path;
  if (geo->straight) {
    path.append(Segment{.start = p1, .length_m = geo->length, .curvature = 0.0, .gear = gear});
    return path;
  }
  // dθ/ds = g·κ and the arc turns by Δ over R·|Δ|, so κ = g·sign(Δ)/R.
  const double kappa = sign(gear) * (geo->delta > 0 ? 1.0 : -1.0) / geo->radius;
  const double arc = geo->radius * std::abs(geo->delta);
  const double straight = geo->line_m;
  if (geo->line_first) {
    path.append(Segment{.start = p1, .length_m = straight, .curvature = 0.0, .gear = gear});
    path.append(Segment{.start = path.empty() ? p1 : path.end(), .length_m = arc, .curvature = kappa, .gear = gear});
  } else {
    path.append(Segment{.start = p1, .length_m = arc, .curvature = kappa, .gear = gear});
    path.append(Segment{.start = path.end(), .length_m = straight, .curvature = 0.0, .gear = gear});
  }
  return path;
}

}  // namespace hypark
