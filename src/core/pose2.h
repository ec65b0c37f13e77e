#pragma once

#include <cmath>
#include <numbers>

namespace hypark {

/// Normalises an angle to (-pi, pi].
inline double normalizeAngle(double a_rad) {
  a_rad = std::remainder(a_rad, 2.0 * std::numbers::pi);
  // std::remainder gives [-pi, pi]; fold -pi onto pi so the range is half-open.
  if (a_rad <= -std::numbers::pi) a_rad += 2.0 * std::numbers::pi;
  return a_rad;
}

/// A point in the plane (metres).
struct Point2 {
  double x{0.0};
  double y{0.0};
  friend bool operator==(const Point2&, const Point2&) = default;
};

/// A planar pose of the car's reference point (rear-axle midpoint).
/// theta is counter-clockwise from +x, normalised to (-pi, pi].
struct Pose2 {
  double x{0.0};
  double y{0.0};
  double theta{0.0};

  friend bool operator==(const Pose2&, const Pose2&) = default;
};

inline double distance(const Pose2& a, const Pose2& b) { return std::hypot(b.x - a.x, b.y - a.y); }

/// Expresses `p` in the frame whose origin and x-axis are given by `frame`.
inline Pose2 toLocal(const Pose2& frame, const Pose2& p) {
  const double dx = p.x - frame.x;
  const double dy = p.y - frame.y;
  const double c = std::cos(frame.theta);
  const double s = std::sin(frame.theta);
  return {c * dx + s * dy, -s * dx + c * dy, normalizeAngle(p.theta - frame.theta)};
}

/// Inverse of toLocal.
inline Pose2 toGlobal(const Pose2& frame, const Pose2& p) {
  const double c = std::cos(frame.theta);
  const double s = std::sin(frame.theta);
  return {frame.x + c * p.x - s * p.y, frame.y + s * p.x + c * p.y, normalizeAngle(frame.theta + p.theta)};
}

}  // namespace hypark
