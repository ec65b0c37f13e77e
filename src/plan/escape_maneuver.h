#pragma once

#include <vector>

#include "collision/collision_world.h"
#include "core/path.h"

namespace hypark {

/// Parameters of the escape search.
struct EscapeConfig {
  int max_moves{24};
  int max_expansions{1500};
  /// The search ends at the first pose at least this far from every obstacle.
  double open_clearance_m{0.6};
  /// A move is driven until the car would collide, at most this far.
  double max_move_m{2.0};
  double min_move_m{0.02};
  /// Turning away from the starting heading counts as this much room per radian.
  double turn_priority_per_rad{8};
};

/// A way out of a tight spot (DESIGN.md, "Tight slots"): a best-first search
/// over moves of full-left, straight or full-right steer in either gear, each
/// driven as far as the free space allows, expanding the pose with the most
/// clearance first, until a pose has `open_clearance_m` of room. In a parallel
/// slot this finds the familiar back-and-forth sequence whose moves each turn
/// the car a little further out. Returns the moves from `pose` to the open
/// pose, or an empty path when there is none within the limits (or `pose`
/// is already open).
///
/// Used backwards for a tight goal: plan the escape from the goal, then drive
/// it in reverse order and reversed gear (core `reversed(Path)`).
Path escapeManeuver(const CollisionWorld& world, const Pose2& pose, const EscapeConfig& config = {});

}  // namespace hypark
