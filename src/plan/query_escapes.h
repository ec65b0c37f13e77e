#pragma once

#include <mutex>
#include <vector>

#include "collision/collision_world.h"
#include "plan/escape_maneuver.h"

namespace hypark {

/// The escape maneuvers out of one query's start and goal, searched at most
/// once and shared by every C-PRM run of the query: they depend on the world
/// and the pose only, not on a run's seed. Thread-safe. The searches stop at
/// the query's `deadline`.
class QueryEscapes {
 public:
  QueryEscapes(const CollisionWorld& world, const Pose2& start, const Pose2& goal, const EscapeConfig& config,
               Deadline deadline = Clock::time_point::max())
      : world_(world), start_(start), goal_(goal), config_(config), deadline_(deadline) {}

  const std::vector<Path>& fromStart() const {
    std::call_once(start_once_, [this] { start_paths_ = escapeManeuvers(world_, start_, config_, deadline_); });
    return start_paths_;
  }
  /// Escapes out of the goal, as found (drive them reversed to reach the goal).
  const std::vector<Path>& fromGoal() const {
    std::call_once(goal_once_, [this] { goal_paths_ = escapeManeuvers(world_, goal_, config_, deadline_); });
    return goal_paths_;
  }

 private:
  const CollisionWorld& world_;
  Pose2 start_;
  Pose2 goal_;
  EscapeConfig config_;
  Deadline deadline_;
  mutable std::once_flag start_once_, goal_once_;
  mutable std::vector<Path> start_paths_, goal_paths_;
};

}  // namespace hypark
