#include "sumo/traffic_cost.h"

#include <algorithm>
#include <cmath>

#include "sumo/sumo_bridge.h"

namespace hypark {

namespace {

/// Slower than this a vehicle stands (SUMO's own halting speed).
constexpr double kHaltingSpeed_mps = 0.1;
/// A standing vehicle queues behind the ego when the ego lies within this
/// angle of its heading.
constexpr double kQueueCone_rad = 0.7854;

}  // namespace

void TrafficCostTally::afterStep(const SumoBridge& sumo, const Point2& ego, const std::vector<MovingVehicle>& around) {
  ++step_;
  int queue = 0;
  for (const MovingVehicle& v : around) {
    const double loss = sumo.timeLoss(v.id);
    // Only time lost in sight of the ego counts: a vehicle that went out of
    // sight and came back is picked up from where it is now.
    Seen& seen = last_seen_[v.id];
    if (seen.step == step_ - 1) delay_s_[v.id] += std::max(0.0, loss - seen.loss_s);
    seen = {loss, step_};

    if (std::hypot(v.vx_mps, v.vy_mps) >= kHaltingSpeed_mps) continue;
    const Footprint& f = v.footprint;
    const Point2 front{0.5 * (f[1].x + f[2].x), 0.5 * (f[1].y + f[2].y)};
    const double heading = std::atan2(f[1].y - f[0].y, f[1].x - f[0].x);
    const double to_ego = std::atan2(ego.y - front.y, ego.x - front.x);
    if (std::abs(std::remainder(to_ego - heading, 2 * M_PI)) <= kQueueCone_rad) ++queue;
  }
  max_queue_ = std::max(max_queue_, queue);
}

void TrafficCostTally::writeTo(RunOutcome& outcome) const {
  outcome.traffic_delay_s = 0.0;
  outcome.vehicles_delayed = 0;
  for (const auto& [id, d] : delay_s_) {
    outcome.traffic_delay_s += d;
    outcome.vehicles_delayed += d >= kDelayedVehicle_s;
  }
  outcome.max_queue = max_queue_;
}

}  // namespace hypark
