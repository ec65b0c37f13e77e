#pragma once

#include <memory>
#include <string>
#include <vector>

#include "collision/clearance_grid.h"
#include "collision/obstacle.h"
#include "core/car_model.h"
#include "core/segment.h"

namespace hypark {

class Path;

/// Parameters of the collision world.
struct CollisionConfig {
  /// The checked footprint is the car's rectangle grown by this on every side.
  /// Segments are sampled so densely that the grown rectangles cover the
  /// whole swept area (see CollisionWorld::sampleStep_m), so the margin is
  /// both a safety distance and the guarantee that nothing slips between samples.
  double margin_m{0.02};
  /// Cell of the distance field behind the reduced-body (disc) queries.
  double reduced_body_cell_m{0.1};
};

/// The static obstacles of one planning problem, in FCL (Pan, Chitta &
/// Manocha 2012): every obstacle is split into convex pieces, extruded to a
/// prism and put into a dynamic AABB-tree broad phase; the car is a box
/// shared by all queries. Obstacles are stored relative to `origin` (pass the
/// same local frame the planner works in), the bounds are checked exactly.
///
/// All queries are const and thread-safe: each builds its own query object.
class CollisionWorld {
 public:
  CollisionWorld(const WorldSpec& world, const CarModel& car, const CollisionConfig& config = {});
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  const CarModel& car() const { return car_; }
  const Bounds& bounds() const { return bounds_; }
  double margin_m() const { return config_.margin_m; }
  std::size_t pieceCount() const;

  /// The grown footprint at `pose` overlaps an obstacle or leaves the bounds.
  bool collides(const Pose2& pose) const;
  /// Like collides() but with the exact (not grown) footprint.
  bool collidesExact(const Pose2& pose) const;
  /// What the footprint at `pose` (grown by the margin when `grown`) runs
  /// into, for messages: "the bounds", "obstacle \"ID\"" (or
  /// "obstacle obstacles[i]" for one without an id), "" when nothing. Slow:
  /// meant for a pose collides() already refused.
  std::string blockerOf(const Pose2& pose, bool grown) const;

  /// Largest step along a segment of curvature κ between two footprint checks.
  /// A body point at distance ρ from the rear axle moves at most
  /// ds·(1 + |κ|·ρ) when the axle drives ds. With ρ_max the farthest corner
  /// and step ds = 2·margin / (1 + |κ|·ρ_max), each point of the car stays
  /// within `margin` of its position at the nearer of two samples, so the union
  /// of the grown footprints at the samples covers the swept area and no
  /// obstacle corner, however thin, can pass between samples.
  double sampleStep_m(double curvature) const;

  /// How far every point of the car may move from `pose` before the grown
  /// footprint touches an obstacle or leaves the bounds (0 when it already
  /// does): clearance() less the margin.
  double freeDistance_m(const Pose2& pose) const;

  /// Any pose along the segment collides. Checked by conservative advancement:
  /// from a pose with free distance d the axle may drive d / (1 + |κ|·ρ_max)
  /// without any body point moving d, so long free stretches take few
  /// queries; where that step is shorter than sampleStep_m, poses are checked
  /// every sampleStep_m instead (both ends included).
  bool collides(const Segment& s) const;
  /// Length of the longest collision-free prefix of `s`, at most s.length_m.
  double freeLength_m(const Segment& s) const;
  bool collides(const Path& p) const;
  /// A quick test that can only prove a collision: whether any pose every
  /// `spacing_m` along `p` collides. Used to drop candidate motions before
  /// they cost a lazy search; a motion that passes still needs collides().
  bool probeCollides(const Path& p, double spacing_m) const;

  /// A disc of radius r at c overlaps an obstacle or leaves the bounds (the
  /// reduced body of C-PRM's control roadmap). Answered from a distance field
  /// (ClearanceGrid), conservatively: a disc within about 1.2 cells of an
  /// obstacle may be called colliding; a colliding one is never called free.
  bool discCollides(const Point2& c, double r) const { return grid_.discCollides(c, r); }
  /// A lower bound of the distance from point p to the nearest obstacle or
  /// bound (the distance field the disc queries use; ≤ 0 inside one).
  double fieldDistance_m(const Point2& p) const { return grid_.lowerBoundDistance(p); }
  /// How much earlier than exact the disc queries may report a collision.
  double reducedBodySlack_m() const { return grid_.slack_m(); }
  /// The disc swept along the straight segment a → b collides (same field).
  bool discSweepCollides(const Point2& a, const Point2& b, double r) const { return grid_.discSweepCollides(a, b, r); }
  /// False only when no collision-free motion of the car can lead from `a` to
  /// `b`: the disc of half the car's width around the body's centre lies
  /// inside the footprint, and no such disc can travel between the two
  /// centres (ClearanceGrid::discMayTravel). Proves a problem impossible.
  bool bodyMayTravel(const Pose2& a, const Pose2& b) const;

  /// Distance from the exact footprint at `pose` to everything the car must
  /// not touch: the nearest obstacle and the edges of the bounds, seen from
  /// inside (0 when it overlaps one or is not inside the bounds). The
  /// minimum of obstacleClearance and boundsClearance; what path metrics
  /// report as clearance, and what the cost and the escape search weigh.
  double clearance(const Pose2& pose) const;
  /// clearance() where it is below `cap`; elsewhere some value in
  /// [cap, clearance()]. Where the distance field alone shows that three
  /// discs covering the footprint are `cap` clear, no FCL query is made:
  /// the cost's clearance term is zero from its safe distance on, and most
  /// of a path lies that far from everything.
  double clearanceBelow(const Pose2& pose, double cap) const;
  /// Distance from the exact footprint to the nearest obstacle alone (0 when
  /// overlapping, +inf in a world without obstacles).
  double obstacleClearance(const Pose2& pose) const;
  /// Distance from the exact footprint to the edges of the bounds, from
  /// inside: the footprint is convex and the bounds a box, so it is the
  /// smallest distance of a corner to a side (0 when a corner is on or past one).
  double boundsClearance(const Pose2& pose) const;

 private:
  struct Fcl;
  CarModel car_;
  CollisionConfig config_;
  Bounds bounds_;
  ClearanceGrid grid_;
  std::unique_ptr<Fcl> fcl_;
  std::vector<std::string> obstacle_names_;  // for blockerOf, by obstacle index

  bool footprintInBounds(const Pose2& pose, double grow_m) const;
  bool boxCollides(const Pose2& pose, bool grown) const;
  /// A lower bound of clearance() from the distance field alone (may be negative).
  double coverBound_m(const Pose2& pose) const;
};

}  // namespace hypark
