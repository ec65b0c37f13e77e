#pragma once

#include "scenario/lot_outcome.h"

namespace hypark::test {

/// A lot run that reached its end with every figure away from its default,
/// the doubles ones that need all their digits: what the batch's results.csv
/// and results.pb must carry exactly. No maneuvers and no collisions: the
/// tests add those.
inline LotOutcome lotFiguresNeedingAllDigits() {
  LotOutcome lot;
  lot.status = RunStatus::Parked;
  lot.maneuvers_done = 6;
  lot.maneuvers_failed = 1;
  lot.refused = 2;
  lot.median_maneuver_s = 23.249999999999986;
  lot.max_maneuver_s = 50.80000000000001;
  lot.aisle_blocked_s = 100.69999999999855;
  lot.max_queue = 3;
  lot.through_delay_s = 1e-300;
  lot.longest_hold_s = 11.099999999999977;
  lot.deadlocks = 4;
  lot.simulated_s = 360;
  lot.sumo_lane_overlaps = 9;
  lot.plan_ms = 3895.932053;
  return lot;
}

}  // namespace hypark::test
