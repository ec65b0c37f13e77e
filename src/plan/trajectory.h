#pragma once

#include <limits>
#include <vector>

#include "core/path.h"

namespace hypark {

/// Limits of the time parameterization; in-class values are the defaults.
/// The speeds are the rear axle's, except `tracked_speed_mps`.
struct TrajectoryLimits {
  double forward_speed_mps{2.0};
  double reverse_speed_mps{1.0};
  double accel_mps2{1.0};    ///< both speeding up and braking
  double cusp_dwell_s{0.5};  ///< standstill at every gear change
  /// A point on the car's axis this far ahead of the rear axle (behind when
  /// negative) whose own speed is capped at `tracked_speed_mps`: the point
  /// SUMO places with moveToXY (the front bumper), whose speed SUMO checks
  /// against the vType's maxSpeed. In a turn of curvature κ it moves at
  /// |v|·√(1 + (κ·d)²), faster than the rear axle. Infinity: no such cap.
  double tracked_point_m{0.0};
  double tracked_speed_mps{std::numeric_limits<double>::infinity()};

  double speed_mps(Gear g) const { return g == Gear::Forward ? forward_speed_mps : reverse_speed_mps; }
  /// The rear axle's speed limit on a segment of `curvature` driven in gear
  /// `g`: the gear's limit, lower where the tracked point would go faster
  /// than its own limit.
  double speed_mps(Gear g, double curvature) const;
  /// Throws std::invalid_argument naming the limit when one is not finite and
  /// > 0 (the dwell: >= 0; the tracked point: finite; its speed may be infinity).
  void validate() const;

  friend bool operator==(const TrajectoryLimits&, const TrajectoryLimits&) = default;
};

/// One sample of a trajectory: where the rear axle is at time t, how fast it
/// moves (≥ 0; the gear says which way) and how far along the path it is.
struct TrajectoryPoint {
  double t_s{0.0};
  Pose2 pose;
  double speed_mps{0.0};
  Gear gear{Gear::Forward};
  double s_m{0.0};
};

/// A time-parameterized path sampled every `dt_s` (the last sample is the
/// path's end, at the end time, even between two steps).
struct Trajectory {
  std::vector<TrajectoryPoint> points;
  double duration_s() const { return points.empty() ? 0.0 : points.back().t_s; }
};

/// Drives `path` within `limits`: each stretch between cusps is the fastest
/// speed profile from its start speed to a stop under the segments' speed
/// limits (speed_mps(gear, curvature)) and the acceleration limit, with a
/// dwell at every cusp. Where the limits are the same all along a stretch it
/// is a trapezoid (accelerate, cruise at the limit, brake to a stop); it
/// brakes ahead of a segment with a lower limit so it enters it at that
/// limit, and speeds up only once past it. The first stretch starts at
/// `initial_speed_mps` (the vehicle's speed at take-over) and, where that is
/// above the limit, brakes to it first (at the acceleration limit, so above
/// the limit until it gets there); no jump in speed or pose anywhere.
/// Throws std::invalid_argument for non-positive limits or step, or an
/// initial speed that cannot be braked to a stop within the first stretch.
Trajectory timeParameterize(const Path& path, const TrajectoryLimits& limits, double dt_s,
                            double initial_speed_mps = 0.0);

/// Brakes at `accel_mps2` from `speed_mps` to a standstill along `path` (what
/// is left of a maneuver), in its first gear: the car's answer to a conflict
/// ahead. Sampled every `dt_s` from t = 0 until the stop, which the last point
/// holds; never drives past the end of the first stretch (it stops there,
/// braking harder if it has to). From a state of a timeParameterize()
/// trajectory, braking at least as hard as it does keeps every speed at or
/// below that trajectory's at the same place, so within its limits (the
/// tracked point's too). Throws std::invalid_argument for a non-positive
/// step or acceleration or a negative speed.
Trajectory brakeAlong(const Path& path, double speed_mps, double accel_mps2, double dt_s);

/// How long `timeParameterize(path, limits, dt, initial_speed_mps)` takes to
/// drive the path (the same profiles, without sampling them).
double maneuverDuration_s(const Path& path, const TrajectoryLimits& limits, double initial_speed_mps = 0.0);

/// The pose `s_m` metres along the path (clamped to its ends).
Pose2 poseAlong(const Path& path, double s_m);

}  // namespace hypark
