#include "sumo/collision_tally.h"

#include "sumo/sumo_bridge.h"

namespace hypark {

void CollisionTally::checkOwn(bool hits_static, const Footprint& ego, const std::vector<MovingVehicle>& around,
                              RunOutcome& outcome, RunStep& step) {
  if (hits_static && !in_static_collision_) {
    ++outcome.collisions_hypark;
    step.events.push_back("collision static");
  }
  in_static_collision_ = hits_static;
  for (const MovingVehicle& v : around)
    if (footprintsOverlap(ego, v.footprint) && vehicles_hit_.insert(v.id).second) {
      ++outcome.collisions_hypark;
      step.events.push_back("collision " + v.id);
    }
}

void CollisionTally::countSumo(const std::vector<SumoCollision>& reported, const std::string& ego_id,
                               RunOutcome& outcome, RunStep& step,
                               const std::function<bool(const std::string&)>& hypark_car) {
  for (const SumoCollision& c : reported) {
    if (c.collider != ego_id && c.victim != ego_id) continue;
    const std::string other = c.collider == ego_id ? c.victim : c.collider;
    if (hypark_car && hypark_car(other)) {
      if (lane_overlaps_.insert(other).second) step.events.push_back("sumo_lane_overlap " + other);
      continue;
    }
    if (sumo_hits_.insert(other).second) {
      ++outcome.collisions_sumo;
      step.events.push_back("sumo_collision " + other);
    }
  }
}

}  // namespace hypark
