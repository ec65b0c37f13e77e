#include "core/segment.h"

#include <cmath>

namespace hypark {

Pose2 Segment::poseAt(double s_m) const {
  const double d = sign(gear) * s_m;  // signed travel along the heading
  const double c = std::cos(start.theta);
  const double s = std::sin(start.theta);
  if (curvature == 0.0) return {start.x + d * c, start.y + d * s, start.theta};
  const double dtheta = curvature * d;
  // For small turns the closed form loses digits to cancellation; a series in
  // dtheta keeps sub-nanometre accuracy so consecutive segments meet exactly.
  double fx;  // sin(dtheta)/κ
  double fy;  // (1 - cos(dtheta))/κ
  if (std::abs(dtheta) < 1e-4) {
    const double t2 = dtheta * dtheta;
    fx = d * (1.0 - t2 / 6.0);
    fy = d * dtheta * (0.5 - t2 / 24.0);
  } else {
    fx = std::sin(dtheta) / curvature;
    fy = (1.0 - std::cos(dtheta)) / curvature;
  }
  return {start.x + c * fx - s * fy, start.y + s * fx + c * fy, normalizeAngle(start.theta + dtheta)};
}

Segment reversed(const Segment& seg) {
  return Segment{.start = seg.end(), .length_m = seg.length_m, .curvature = seg.curvature, .gear = opposite(seg.gear)};
}

}  // namespace hypark
