#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hypark {

/// What a whole-lot schedule is made from (lot_generator's whole_lot
/// maneuver). Times in seconds of simulation time.
struct LotScheduleParams {
  int spaces{40};
  int parked_at_start{0};  ///< cars standing in their spaces from t = 0
  double arrivals_per_hour{120.0};
  double simulated_s{1200.0};
  double mean_stay_s{600.0};
  /// Arrivals begin here (after the cars parked at the start are in) and
  /// end approach_s before simulated_s, so every arrival is parked in time.
  double first_arrival_s{5.0};
  /// A space counts as taken from a car's departure at the entrance until
  /// approach_s + its stay + leave_s later (parked at the start: from t = 0
  /// until its stay + leave_s): generous for driving in (queueing, the
  /// maneuver) and out, so the cars in the lot never outnumber its spaces.
  double approach_s{120.0};
  double leave_s{60.0};
};

/// One car of the schedule.
struct ScheduledCar {
  std::string id;  ///< park_000... (parked at the start), arr_000... (arriving)
  bool parked_at_start{false};
  long depart_ds{0};   ///< departure (parked at the start: insertion into its space), tenths of a second
  double stay_s{0.0};  ///< the stay drawn, on the 0.1 s grid (the stop's duration when it leaves)
  bool leaves{false};  ///< its reserved time ends by simulated_s: it drives out to the exit in the run
  double reserved_from_s{0.0};
  double reserved_until_s{0.0};  ///< infinity when it stays to the end
};

/// A whole lot's cars over the simulated time (seeded, SplitMix64):
/// - arrivals: a Poisson process of arrivals_per_hour over
///   [first_arrival_s, simulated_s - approach_s], on the 0.1 s grid; each
///   stays uniform on [0.5, 1.5) x mean_stay_s;
/// - parked at the start: the rest of their stay is uniform on
///   [0.05, 1.5) x mean_stay_s (not 0, so none leaves while the others are
///   still being put into their spaces);
/// - an arrival that would find every space taken or reserved is dropped
///   (the stays of the others are never shortened);
/// - a car whose reserved time would end after simulated_s stays to the end
///   (its stop is lengthened past it and it is not a departure).
struct LotSchedule {
  std::vector<ScheduledCar> cars;  ///< parked at the start, then the arrivals in time order
  int arrivals{0};                 ///< kept arrivals
  int arrivals_dropped{0};
  int departures{0};      ///< cars (of both kinds) that leave during the run
  int peak_occupancy{0};  ///< most spaces taken or reserved at one time
  double peak_at_s{0.0};  ///< when that was first reached

  /// Spaces taken or reserved at time `t_s`.
  int occupancyAt(double t_s) const;
};

/// The schedule of `p` from the seeded draws of `seed`. Throws
/// std::invalid_argument when parked_at_start is not in 0..spaces.
LotSchedule scheduleWholeLot(const LotScheduleParams& p, std::uint64_t seed);

/// "park_007", "arr_012": a car's id from its kind and number.
std::string scheduledCarId(bool parked_at_start, int number);

}  // namespace hypark
