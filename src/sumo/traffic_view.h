#pragma once

#include <set>
#include <string>
#include <vector>

#include "collision/moving_vehicle.h"
#include "scenario/run_observer.h"

namespace hypark {

class SumoBridge;

/// Vehicles farther than this from the ego cannot reach it within the yield
/// horizon at urban speeds; they are not looked at.
inline constexpr double kNearbyRadius_m = 60.0;
/// How often the other vehicles' predicted motion is sampled.
inline constexpr double kPredictionSample_s = 0.25;
/// The fastest other vehicle hypark expects near a parking maneuver (60 km/h).
inline constexpr double kFastestNearby_mps = 16.7;

/// How far away a vehicle may be that can reach the ego within `horizon_s`.
inline double predictionRadius_m(double horizon_s) { return kNearbyRadius_m + kFastestNearby_mps * horizon_s; }

/// The other vehicles within `radius_m` of `centre` (front-bumper distance),
/// except the ego and those of the static world (`static_ids`) still parked:
/// their footprints and velocities as SUMO reports them now, and how they
/// may move: along their lane and the lanes their route continues on, at
/// least `route_ahead_m` of it, speeding up to their allowed speed, or, for a
/// driver queued behind the ego when `trust_following` holds, no farther
/// than its gap to its leader plus how far that one can go (the ego's rear
/// bounds the queue).
std::vector<MovingVehicle> vehiclesNear(const SumoBridge& sumo, const Point2& centre, double radius_m,
                                        const std::string& ego_id, const std::set<std::string>& static_ids,
                                        bool trust_following = true, double route_ahead_m = 0.0);

/// The same vehicles as the log and the step records keep them.
std::vector<NearbyVehicle> asNearby(const std::vector<MovingVehicle>& vehicles);

/// The network's lanes (internal junction lanes included, since they are
/// driven too) as strips of their width, for telling when the ego stands in
/// the way of the traffic.
class LaneStrips {
 public:
  /// Reads every lane from the running simulation whose shape comes within
  /// `radius_m` of `centre`.
  LaneStrips(const SumoBridge& sumo, const Point2& centre, double radius_m);
  /// Whether the footprint overlaps any lane strip.
  bool covers(const Footprint& footprint) const;
  /// Whether the point lies on a lane (SUMO maps a vehicle whose front bumper
  /// is off every lane to no lane, and its drivers stop seeing it).
  bool contains(const Point2& p) const;

 private:
  struct Strip {
    std::vector<Point2> centreline;
    double half_width_m;
  };
  std::vector<Strip> strips_;
};

}  // namespace hypark
