#pragma once

#include <array>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "core/car_model.h"
#include "core/path.h"
#include "core/pose2.h"

namespace hypark {

/// A lane as the planner sees it: its centreline, in the direction of
/// travel, and half its width. The strip is the band within half_width_m of
/// the centreline, cut square at its two ends and, at every inner vertex,
/// along the bisector of the bend: a mitred band, whose pieces (one per
/// centreline segment) meet without a gap on the outer side of a bend and
/// without overlap on the inner side. Across the lane, a point's place is
/// its signed distance from the line of its piece (left positive), which is
/// continuous over the cuts.
struct LaneStrip {
  std::string id;  ///< e.g. the SUMO lane id, for messages
  std::vector<Point2> centreline;
  double half_width_m{0.0};

  friend bool operator==(const LaneStrip&, const LaneStrip&) = default;
};

/// Throws std::invalid_argument naming the lane ("lane \"ID\": ...") when
/// the half width is not finite and > 0, a centreline point is not finite,
/// or the centreline has fewer than 2 distinct points.
void validate(const LaneStrip& lane);

/// How a footprint lies to a lane strip.
struct LaneReach {
  /// The width, measured across the lane, of the part of the footprint over
  /// the strip: 0 when apart (or only touching), how far a corner reaches past
  /// the lane's edge for a corner that pokes in, the footprint's own width
  /// across for one lying wholly in the lane, the lane's width for one
  /// across it.
  double depth_m{0.0};
  /// How far apart the footprint and the strip are at least: 0 when they
  /// meet, +inf without a strip. It is the widest gap along a side of
  /// either shape (or between their bounding boxes): the distance itself
  /// where a side faces the other shape, less where two corners are nearest.
  /// No part of the footprint moving less than this can reach the strip.
  double gap_m{std::numeric_limits<double>::infinity()};
};

/// Lanes cut into the pieces of their strips once (directions, cuts,
/// corners, bounding boxes), for the many reach queries of a search. A
/// value; queries are const and thread-safe.
class LaneStripSet {
 public:
  LaneStripSet() = default;
  /// Lanes with fewer than 2 distinct centreline points add no strip.
  explicit LaneStripSet(const std::vector<LaneStrip>& lanes);

  bool empty() const { return pieces_.empty(); }
  /// The deepest reach of the convex polygon `footprint` (at most 12
  /// corners, either orientation) into any of the lanes, and the smallest
  /// gap to them. Throws std::invalid_argument for more corners.
  LaneReach deepestReach(std::span<const Point2> footprint) const;

 private:
  struct Piece {
    std::size_t lane{0};
    Point2 start;  // the centreline point the piece starts at; the rest is relative to it
    Point2 u, n;   // along and across (left) the piece
    double half_width_m{0.0};
    Point2 m0, m1;                  // normals of the start and end cuts (along u)
    double end_cut{0.0};            // m1 · (end − start)
    std::array<Point2, 4> corners;  // counter-clockwise, relative to start
    Point2 box_min, box_max;        // bounding box, absolute
  };
  std::vector<Piece> pieces_;  // the pieces of each lane one after another
};

/// How the convex polygon `footprint` (at most 12 corners, either
/// orientation) lies to `lane`. A lane with fewer than 2 distinct centreline
/// points is no strip (depth 0, gap +inf).
LaneReach laneReach(const LaneStrip& lane, std::span<const Point2> footprint);

/// The deepest reach into any of `lanes`, and the smallest gap to them
/// (LaneStripSet(lanes).deepestReach(footprint)).
LaneReach deepestReach(const std::vector<LaneStrip>& lanes, std::span<const Point2> footprint);

/// laneReach(lane, footprint).depth_m.
double laneIntrusion_m(const LaneStrip& lane, std::span<const Point2> footprint);

/// The deepest intrusion of `footprint` into any of `lanes` (0 for none).
double deepestIntrusion_m(const std::vector<LaneStrip>& lanes, std::span<const Point2> footprint);

/// The deepest intrusion of the car's exact footprint at `rear_axle`.
double deepestIntrusion_m(const std::vector<LaneStrip>& lanes, const CarModel& car, const Pose2& rear_axle);

/// The deepest intrusion of the car's exact footprint along `path`, at poses
/// every `spacing_m` or closer (Path::sample: both ends of every segment too).
double deepestIntrusionAlong_m(const std::vector<LaneStrip>& lanes, const CarModel& car, const Path& path,
                               double spacing_m = 0.05);

}  // namespace hypark
