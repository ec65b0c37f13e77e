#pragma once

#include <vector>

#include "collision/collision_world.h"
#include "core/path.h"
#include "plan/plan_clock.h"

namespace hypark {

/// Parameters of the escape search.
struct EscapeConfig {
  int max_moves{24};
  int max_expansions{300};
  int max_results{2};
  /// A pose is open when some move can be driven max_move_m from it and its
  /// footprint has this much clearance.
  double open_clearance_m{0.4};
  /// A move is driven until the car would collide, at most this far.
  double max_move_m{2.0};
  double min_move_m{0.02};
  /// Turning away from the starting heading counts as this much room per radian.
  double turn_priority_per_rad{2.0};

  // The fine lattice search, used when the move search finds no way out.
  int lattice_max_expansions{40000};
  double lattice_step_m{0.04};
  double lattice_cusp_cost_m{1.0};
};

/// Ways out of a tight spot (DESIGN.md, "Tight slots"): a best-first search
/// over moves of full-left, straight or full-right steer in either gear, each
/// driven as far as the free space allows (and stopped halfway, as a second
/// choice), expanding first the pose that allows the longest next move. In a
/// slot every move ends against something after centimetres, in the open one
/// drives max_move_m; clearance alone cannot lead the search, since each move
/// ends in contact. Returns up to max_results move sequences from `pose` to
/// distinct open poses (none when `pose` is open itself or the limits are hit).
///
/// When that search finds nothing (a slot barely longer than the car, where
/// the way out needs precise moves of a few centimetres), a Dijkstra search
/// on a fine lattice takes over: short moves of full-left, straight and
/// full-right steer in both gears, poses kept exact and deduplicated on a 2 cm / 1° grid, cost =
/// length + lattice_cusp_cost_m per gear change, until an open pose.
///
/// Used backwards for a tight goal: plan the escape from the goal, then drive
/// it in reverse order and reversed gear (core `reversed(Path)`).
///
/// Both searches stop at `deadline` (the query's time budget or cancel flag)
/// with what they found so far: a boxed-in pose with no way out would
/// otherwise run all lattice_max_expansions (seconds) whatever the budget.
std::vector<Path> escapeManeuvers(const CollisionWorld& world, const Pose2& pose, const EscapeConfig& config = {},
                                  Deadline deadline = Clock::time_point::max());

}  // namespace hypark
