#pragma once

#include <vector>

#include "collision/collision_world.h"
#include "core/path.h"

namespace hypark {

/// Ways out of a tight spot (DESIGN.md, "Tight slots"): from `pose`, drive
/// full-lock arcs of alternating gear and alternating steer, each as long as
/// the free space allows (at most a quarter turn), `depth` moves at most. The
/// alternation is what gets a car out of a parallel slot: forward steering
/// toward the aisle, reverse steering away, each move turning the car the same
/// way. Returns one path per (first gear, first steer) that moved at all.
///
/// Used backwards for a tight goal: plan the escape from the goal, then drive
/// it in reverse order and reversed gear (core `reversed(Path)`).
std::vector<Path> escapeManeuvers(const CollisionWorld& world, const Pose2& pose, int depth);

}  // namespace hypark
