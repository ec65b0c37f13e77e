#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "plan/trajectory.h"

namespace hypark::test {

/// The tracked point's speed per metre the rear axle drives at arc length
/// `s_m`: √(1 + (κ·d)²) of the segment there, the larger of the two at a
/// joint (the speed there must suit both). Written from the kinematics, not
/// from TrajectoryLimits, so a test using it checks the cap independently.
inline double trackedSpeedFactor(const Path& path, double s_m, double d_m) {
  double factor = 1.0, s0 = 0.0;
  for (const Segment& seg : path.segments()) {
    if (s_m >= s0 - 1e-9 && s_m <= s0 + seg.length_m + 1e-9)
      factor = std::max(factor, std::hypot(1.0, seg.curvature * d_m));
    s0 += seg.length_m;
  }
  return factor;
}

/// Where the tracked point, `d_m` ahead of the rear axle on the car's axis, is.
inline Point2 trackedPoint(const Pose2& rear_axle, double d_m) {
  return {rear_axle.x + d_m * std::cos(rear_axle.theta), rear_axle.y + d_m * std::sin(rear_axle.theta)};
}

/// Every sample of `tr` (over `path`) keeps within `lim` from the start on:
/// the rear axle within its gear's limit, the tracked point within its own
/// (its speed at each sample, and the distance it moves from one sample to
/// the next, which is what SUMO measures), the speed changing by at most
/// a·dt per step. `from_speed_mps` > the limits allows a start above them
/// (a take-over at speed) while it brakes at the limit down to them.
inline void expectWithinLimits(const Trajectory& tr, const Path& path, const TrajectoryLimits& lim,
                               const std::string& label, double from_speed_mps = 0.0) {
  ASSERT_GE(tr.points.size(), 2u) << label;
  const double d = lim.tracked_point_m, cap = lim.tracked_speed_mps;
  bool above = from_speed_mps > 0.0;  // the previous sample is above the limits
  for (std::size_t i = 1; i < tr.points.size(); ++i) {
    const TrajectoryPoint& a = tr.points[i - 1];
    const TrajectoryPoint& b = tr.points[i];
    const double step = b.t_s - a.t_s;
    ASSERT_GT(step, 0.0) << label;
    EXPECT_LE(std::abs(b.speed_mps - a.speed_mps), lim.accel_mps2 * step + 1e-9) << label << ", t = " << b.t_s;
    const double bumper = b.speed_mps * trackedSpeedFactor(path, b.s_m, d);
    const bool b_above = bumper > cap + 1e-9 || b.speed_mps > lim.speed_mps(b.gear) + 1e-9;
    if (above && b_above) {
      // Above the limits only while braking as hard as allowed.
      EXPECT_NEAR(a.speed_mps - b.speed_mps, lim.accel_mps2 * step, 1e-9) << label << ", t = " << b.t_s;
      continue;
    }
    EXPECT_LE(b.speed_mps, lim.speed_mps(b.gear) + 1e-9) << label << ", t = " << b.t_s;
    EXPECT_LE(bumper, cap + 1e-9) << label << ", t = " << b.t_s << ", s = " << b.s_m;
    if (!above) {
      const Point2 fa = trackedPoint(a.pose, d), fb = trackedPoint(b.pose, d);
      EXPECT_LE(std::hypot(fb.x - fa.x, fb.y - fa.y), cap * step + 1e-9)
          << label << ", t = " << b.t_s << ", s = " << b.s_m;
    }
    above = false;
  }
}

}  // namespace hypark::test
