#pragma once

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/pose2.h"

namespace hypark {

/// A footprint rectangle, corners counter-clockwise (as CarModel::footprint gives them).
using Footprint = std::array<Point2, 4>;

/// The middle of a footprint (the mean of its corners).
inline Point2 footprintCentre(const Footprint& f) {
  return {0.25 * (f[0].x + f[1].x + f[2].x + f[3].x), 0.25 * (f[0].y + f[1].y + f[2].y + f[3].y)};
}

/// The two convex footprints come closer than `margin_m` along every axis of
/// either one (separating-axis test; with a margin it is the overlap of each
/// with the other grown by the margin along its own sides).
bool footprintsOverlap(const Footprint& a, const Footprint& b, double margin_m = 0.0);

/// Where a body will be `t_s` seconds from now.
struct TimedFootprint {
  double t_s{0.0};
  Footprint footprint;
};

/// Another road user as seen at one instant: its footprint and velocity.
/// Its future is predicted along its route (or its heading), at its speed or
/// speeding up to its limit: SUMO's drivers do not see an ego that is off
/// their lane, so they will not brake for it.
struct MovingVehicle {
  std::string id;
  Footprint footprint;
  double vx_mps{0.0};
  double vy_mps{0.0};
  /// The line its front bumper follows from where it is (its lane and the
  /// lanes its route continues on), straight on past the last point; empty:
  /// straight along its heading.
  std::vector<Point2> route{};
  /// It may speed up along its heading at this rate up to `max_speed_mps`
  /// (a driver that does not see the ego will); 0 keeps its velocity.
  double accel_mps2{0.0};
  double max_speed_mps{0.0};
  /// How far it can go at most (a driver that follows the ego stops behind it).
  double max_travel_m{std::numeric_limits<double>::infinity()};
  /// Another car hypark drives: where its own timed plan puts it (times from
  /// now, standing at the last one after). Non-empty, this replaces the
  /// prediction along `route`: its driver does not follow a lane.
  std::vector<TimedFootprint> planned{};

  /// How far it may have travelled after `t_s` seconds.
  double travel_m(double t_s) const;
};

/// The first vehicle whose footprint, predicted every `sample_s` over
/// [0, horizon_s], comes within `margin_m` of any of the ego's upcoming
/// footprints. Time is deliberately ignored on the ego's side: the ego may be
/// held or slowed, so any place it is about to occupy counts, whenever.
std::optional<std::string> firstConflict(const std::vector<Footprint>& ego_upcoming,
                                         const std::vector<MovingVehicle>& others, double horizon_s, double sample_s,
                                         double margin_m);

}  // namespace hypark
