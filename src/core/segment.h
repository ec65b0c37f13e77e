#pragma once

#include <cstdint>

#include "core/pose2.h"

namespace hypark {

/// Direction of travel of the rear axle along the heading.
enum class Gear : std::int8_t { Forward = 1, Reverse = -1 };

inline Gear opposite(Gear g) { return g == Gear::Forward ? Gear::Reverse : Gear::Forward; }
inline double sign(Gear g) { return static_cast<double>(static_cast<int>(g)); }

/// One piece of a car path: a straight line (curvature 0) or a circular arc.
///
/// `curvature` is the steering curvature tan(steer)/wheelbase, signed positive
/// for a left steer. It is a property of the wheels, not of the direction of
/// travel: with arc length s driven and gear g, dθ/ds = g·κ, so a left-steered
/// car turns counter-clockwise forward and clockwise in reverse. |κ| is then
/// bounded by 1/R_min in both gears.
struct Segment {
  Pose2 start;
  double length_m{0.0};   ///< distance driven, >= 0
  double curvature{0.0};  ///< 1/m, + = left steer
  Gear gear{Gear::Forward};

  /// Pose after driving `s_m` (0 <= s_m <= length_m) along the segment.
  Pose2 poseAt(double s_m) const;
  Pose2 end() const { return poseAt(length_m); }
  bool isLine() const { return curvature == 0.0; }

  friend bool operator==(const Segment&, const Segment&) = default;
};

/// The same motion driven backwards in time: starts at this segment's end,
/// same curvature (wheels unchanged), opposite gear, ends at this start.
Segment reversed(const Segment& s);

}  // namespace hypark
