#pragma once

#include <vector>

#include "collision/collision_world.h"
#include "core/pose2.h"
#include "plan/random.h"

namespace hypark {

/// How many bridge poses one call looks for, and where.
struct ComponentBridgeConfig {
  /// Pairs (one pose of each side) drawn at random; most are discarded.
  int pair_draws{20000};
  /// Bridge poses returned at most.
  int max_poses{16};
  /// Pairs farther apart than this are not tried: a bridge stands for the
  /// short straight a passage is driven along.
  double max_span_m{12.0};
};

/// Car poses where a query's roadmap has a gap: between the poses the start
/// reaches (`from_side`) and those that reach the goal (`to_side`), when no
/// motion joins the two sides yet (Song & Amato's C-PRM grows such sampling
/// "between components"; here for a car).
///
/// A pair of poses, one of each side, whose straight line a disc a little
/// under half the car's width can travel, marks a way between the sides that
/// the roadmap's curves miss. The way is narrowest where the disc has least
/// room; the car standing there, moved to the middle of the passage and
/// lined up with its axis (where the free space opens ahead and behind;
/// else with the line), is the pose a passage is driven through. Wide open
/// ways give poses too: the car
/// then lacks turning room rather than width, and a pose between the sides
/// gives the search new curves there as well.
///
/// Returned poses are collision-free (CollisionWorld::collides), at least
/// 0.5 m or 0.2 rad from one another, in the order found. The same inputs and
/// random state give the same poses.
std::vector<Pose2> componentBridgePoses(const std::vector<Pose2>& from_side, const std::vector<Pose2>& to_side,
                                        const CollisionWorld& world, const ComponentBridgeConfig& config, Rng& rng);

}  // namespace hypark
