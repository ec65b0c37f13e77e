#include "io/lot_outcome_json.h"

#include <nlohmann/json.hpp>

#include "io/outcome_json.h"

namespace hypark {

std::string lotOutcomeJsonLine(const LotOutcome& lot, const std::string& scenario, std::uint64_t seed) {
  nlohmann::json j;
  j["scenario"] = scenario;
  j["seed"] = seed;
  j["status"] = toString(lot.status);
  j["reason"] = lot.reason;
  j["collisions"] = {
      {"hypark", lot.collisions_hypark}, {"sumo", lot.collisions_sumo}, {"sumo_lane_overlaps", lot.sumo_lane_overlaps}};
  j["lot"] = {{"maneuvers_done", lot.maneuvers_done},
              {"maneuvers_failed", lot.maneuvers_failed},
              {"refused", lot.refused},
              {"median_maneuver_s", lot.median_maneuver_s},
              {"max_maneuver_s", lot.max_maneuver_s},
              {"aisle_blocked_s", lot.aisle_blocked_s},
              {"max_queue", lot.max_queue},
              {"through_delay_s", lot.through_delay_s},
              {"longest_hold_s", lot.longest_hold_s},
              {"deadlocks", lot.deadlocks},
              {"simulated_s", lot.simulated_s},
              {"plan_ms", lot.plan_ms}};
  nlohmann::json maneuvers = nlohmann::json::array();
  for (const LotManeuver& m : lot.maneuvers) {
    nlohmann::json o = nlohmann::json::parse(outcomeJsonLine(m.outcome, scenario, seed));
    o.erase("scenario");
    o.erase("seed");
    maneuvers.push_back({{"vehicle", m.vehicle}, {"kind", m.kind}, {"outcome", o}});
  }
  j["maneuvers"] = maneuvers;
  return j.dump();
}

}  // namespace hypark
