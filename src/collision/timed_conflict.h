#pragma once

#include <optional>
#include <string>
#include <vector>

#include "collision/moving_vehicle.h"

namespace hypark {

/// How far off a prediction of another driver may be, growing with how far
/// ahead it looks: a driver's front is anywhere within
///   nominal(t) ± (along_base_m + speed_share · v · t + ½ · accel_mps2 · t²)
/// along its route (never behind where it is, never past `max_travel_m`, and
/// at least as far ahead as speeding up to its allowed speed takes it), with
/// `lateral_m` grown around its footprint. The ego's own timing is off by up
/// to `ego_time_s` either way (it starts a step late, SUMO rounds).
struct PredictionMargins {
  double along_base_m{1.0};
  double speed_share{0.05};
  double accel_mps2{0.5};
  double lateral_m{0.5};
  double ego_time_s{0.5};

  friend bool operator==(const PredictionMargins&, const PredictionMargins&) = default;
};

/// A vehicle that may be where the ego will be, when it is.
struct TimedConflict {
  std::string id;
  double t_s{0.0};  ///< the ego's time of the first footprint it meets
};

/// Where `v` may be `t_s` seconds from now: its front's distance along its
/// route, [lower, upper].
std::pair<double, double> travelInterval(const MovingVehicle& v, double t_s, const PredictionMargins& m);

/// Compares the ego's timed footprints with every vehicle's predicted
/// position at the same times (within the margins): the conflict with the
/// earliest ego time, none when every vehicle passes before or after the ego
/// is there. Time matters on both sides: a car that will have passed by the
/// time the ego swings out is no conflict, however close it is now. A
/// vehicle with a `planned` timeline is where that says, give or take the
/// ego's time margin, and its own (it may start late: held, it stands where
/// it is now, its first footprint).
std::optional<TimedConflict> firstTimedConflict(const std::vector<TimedFootprint>& ego,
                                                const std::vector<MovingVehicle>& others,
                                                const PredictionMargins& margins);

}  // namespace hypark
