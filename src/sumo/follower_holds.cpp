#include "sumo/follower_holds.h"

#include <cmath>

#include "sumo/sumo_bridge.h"
#include "sumo/sumo_pose.h"
#include "sumo/traffic_view.h"

namespace hypark {

FollowerHolds::FollowerHolds(SumoBridge& sumo, const std::string& ego_id, const CarModel& car,
                             const ExecutionSettings& execution, const LaneStrips& lanes)
    : sumo_(&sumo), ego_id_(ego_id), car_(&car), execution_(&execution), lanes_(&lanes) {}

void FollowerHolds::update(std::vector<MovingVehicle>& around, bool needed, const Pose2& ego, const Path& rest,
                           RunStep& step) {
  SumoBridge& sumo = *sumo_;
  auto hold = [&](const std::string& id) {
    held_.insert(id);
    if (yielding_.count(id)) return;  // already stopped for the ego
    sumo.setSpeed(id, 0.0);
    step.events.push_back("hold_driver " + id);
  };
  // A car hypark drives itself (it has a plan) is never held here: it yields on its own.
  if (needed)
    for (const MovingVehicle& v : around)
      if (v.planned.empty() && !held_.count(v.id) && sumo.leader(v.id, kNearbyRadius_m).first == ego_id_) hold(v.id);
  const SumoPose front = sumoFromRearAxle(ego, *car_);
  // Backing out across a lane with its bumper off it, the ego is invisible to
  // SUMO's drivers although its body is in their way: a real driver coming
  // there would see it and stop, so one that can reach it is held.
  const Footprint body = car_->footprint(ego);
  if (!lanes_->contains({front.x, front.y}) && lanes_->covers(body))
    for (const MovingVehicle& v : around) {
      if (!v.planned.empty() || held_.count(v.id) ||
          !firstConflict({body}, {v}, execution_->yield_horizon_s, kPredictionSample_s, execution_->yield_margin_m))
        continue;
      hold(v.id);
      needed = true;
    }
  // Let go only once the ego is off the lanes, or visible with no reversing left.
  bool reversing_left = false;
  for (const Segment& seg : rest.segments()) reversing_left |= seg.gear == Gear::Reverse;
  if (!held_.empty() && !needed &&
      (!lanes_->covers(car_->footprint(ego)) || (lanes_->contains({front.x, front.y}) && !reversing_left))) {
    releaseAll(step.events);
    return;
  }
  // A held driver that hypark has since taken over (a lot's next car) moves
  // by its own plan, and may have left SUMO: its plan is its prediction.
  // Those without a plan came from SUMO's vehicle list this step.
  for (MovingVehicle& v : around)
    if ((held_.count(v.id) || yielding_.count(v.id)) && v.planned.empty()) predictBraking(v, sumo.decel(v.id));
}

void FollowerHolds::predictBraking(MovingVehicle& v, double decel_mps2) {
  v.accel_mps2 = 0.0;  // it only brakes now
  const double speed = std::hypot(v.vx_mps, v.vy_mps);
  v.max_travel_m = std::min(v.max_travel_m, speed * speed / (2 * decel_mps2));
}

void FollowerHolds::holdYielding(const std::string& id, std::vector<MovingVehicle>& around, RunStep& step) {
  if (!yielding_.insert(id).second) return;
  if (!sumo_->hasVehicle(id)) return;  // a car hypark drives that stands out of SUMO: nothing to hold
  if (!held_.count(id)) {
    sumo_->setSpeed(id, 0.0);
    step.events.push_back("hold_driver " + id);
  }
  for (MovingVehicle& v : around)
    if (v.id == id && v.planned.empty()) predictBraking(v, sumo_->decel(id));
}

void FollowerHolds::releaseYielding(const std::function<bool(const std::string&)>& clear,
                                    std::vector<std::string>& events) {
  for (auto it = yielding_.begin(); it != yielding_.end();) {
    const std::string id = *it;
    if (sumo_->hasVehicle(id) && !clear(id)) {
      ++it;
      continue;
    }
    it = yielding_.erase(it);
    if (held_.count(id) || !sumo_->hasVehicle(id)) continue;
    sumo_->setSpeed(id, -1);
    events.push_back("release_driver " + id);
  }
}

void FollowerHolds::releaseAll(std::vector<std::string>& events) {
  for (const std::string& id : held_) {
    if (!sumo_->hasVehicle(id) || yielding_.count(id)) continue;
    sumo_->setSpeed(id, -1);
    events.push_back("release_driver " + id);
  }
  held_.clear();
}

}  // namespace hypark
