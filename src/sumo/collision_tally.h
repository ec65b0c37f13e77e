#pragma once

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "collision/moving_vehicle.h"
#include "scenario/run_observer.h"
#include "scenario/run_outcome.h"

namespace hypark {

struct SumoCollision;

/// Counts the ego's collisions over a run, each once: hypark's own check
/// (the static world each time the ego enters it, each vehicle around once)
/// and SUMO's reports (each other vehicle once). Every new one is an event
/// of the step it happened in.
class CollisionTally {
 public:
  /// hypark's check of one reported pose: whether it hits the static world,
  /// and the ego's footprint against the vehicles around.
  void checkOwn(bool hits_static, const Footprint& ego, const std::vector<MovingVehicle>& around, RunOutcome& outcome,
                RunStep& step);
  /// SUMO's reports of the last step that involve `ego_id`. A report with
  /// another car hypark drives (`hypark_car`) is SUMO's lane model, not a
  /// contact: SUMO sees both as intervals of one lane however far apart they
  /// are across it, and hypark's own check decides; it is an event
  /// ("sumo_lane_overlap ID") and no collision.
  void countSumo(const std::vector<SumoCollision>& reported, const std::string& ego_id, RunOutcome& outcome,
                 RunStep& step, const std::function<bool(const std::string&)>& hypark_car = {});

 private:
  bool in_static_collision_{false};
  std::set<std::string> vehicles_hit_;
  std::set<std::string> sumo_hits_;
  std::set<std::string> lane_overlaps_;
};

}  // namespace hypark
