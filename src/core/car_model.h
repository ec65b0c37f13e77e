#pragma once

#include <array>
#include <cmath>
#include <string>

#include "core/pose2.h"

namespace hypark {

/// Car geometry. Defaults are the mid-size car of the TPCAP benchmark.
struct CarModel {
  double wheelbase_m{2.8};
  double front_overhang_m{0.96};  ///< front axle to front bumper
  double rear_overhang_m{0.929};  ///< rear axle to rear bumper
  double width_m{1.942};
  double max_steer_rad{0.75};

  double length_m() const { return rear_overhang_m + wheelbase_m + front_overhang_m; }
  /// Minimum turning radius of the rear-axle midpoint.
  double minTurningRadius_m() const { return wheelbase_m / std::tan(max_steer_rad); }
  double maxCurvature() const { return std::tan(max_steer_rad) / wheelbase_m; }
  /// Distance from the rear axle to the centre of the body rectangle, along the heading.
  double centerOffset_m() const { return 0.5 * length_m() - rear_overhang_m; }
  /// Largest distance from the rear axle to a body corner.
  double maxCornerRadius_m() const;

  /// Corners of the footprint at `pose`, counter-clockwise from rear-right.
  std::array<Point2, 4> footprint(const Pose2& pose) const;

  /// Throws std::invalid_argument naming the field when a value is not
  /// finite, not positive, or the steering angle is not in (0, 90°), and when
  /// the minimum turning radius they give or its curvature is not finite and > 0.
  void validate() const;
};

}  // namespace hypark
