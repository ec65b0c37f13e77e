#pragma once

#include <string>
#include <vector>

#include "scenario/run_outcome.h"

namespace hypark {

/// One maneuver hypark drove in a managed lot: a car parking in, or out.
struct LotManeuver {
  std::string vehicle;
  std::string kind;  ///< "park_in" or "park_out"
  RunOutcome outcome;

  friend bool operator==(const LotManeuver&, const LotManeuver&) = default;
};

/// What a whole-lot run reports: every maneuver, and what they cost the lot.
struct LotOutcome {
  RunStatus status{RunStatus::Error};  ///< of the run: parked when it ran to its end, else why it stopped
  std::string reason;
  std::vector<LotManeuver> maneuvers;  ///< in the order they ended
  int maneuvers_done{0};               ///< succeeded (parked in, or out and arrived)
  int maneuvers_failed{0};
  /// Cars whose stop was at a managed area that hypark could not take over
  /// (no free lot when they came): SUMO drove them on.
  int refused{0};
  double median_maneuver_s{0.0};  ///< take-over to parked / handed back, over the maneuvers done
  double max_maneuver_s{0.0};
  double aisle_blocked_s{0.0};  ///< time at least one maneuvering car covered a lane of the lot
  int max_queue{0};             ///< most vehicles standing on a lane at once (not parked, not driven by hypark)
  double through_delay_s{0.0};  ///< time lost by vehicles with no stop in the lot (SUMO's timeLoss)
  int collisions_hypark{0};     ///< over every maneuver (a collision between two hypark cars counts for both)
  int collisions_sumo{0};       ///< SUMO's reports with a SUMO driver in them
  /// SUMO's reports between two hypark cars: its lane model puts both on one
  /// lane interval however far apart across the aisle they are; hypark's
  /// exact check (collisions_hypark) decides whether they touched.
  int sumo_lane_overlaps{0};
  double longest_hold_s{0.0};  ///< longest time a car was held in a row by other vehicles
  int deadlocks{0};            ///< two cars waiting for each other, broken by a replan
  double simulated_s{0.0};     ///< simulation time the run covered
  double plan_ms{0.0};         ///< wall time of every plan

  friend bool operator==(const LotOutcome&, const LotOutcome&) = default;
};

}  // namespace hypark
