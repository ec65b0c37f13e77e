#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/pose2.h"

namespace hypark {

/// Twice the signed area of the triangle (o, a, b): > 0 when a → b turns
/// counter-clockwise around o.
inline double orientation(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// The signed area (m²) of a closed polygon; > 0 when counter-clockwise.
double signedArea(const std::vector<Point2>& poly);

/// True when no two non-adjacent edges of the closed polygon touch or cross.
/// A repeated vertex (a zero-length edge) makes a polygon not simple: drop
/// repeats first (dropRepeatedVertices) where the input may have them.
bool isSimplePolygon(const std::vector<Point2>& poly);

/// True when the closed polygon is convex (collinear vertices allowed).
bool isConvexPolygon(const std::vector<Point2>& poly);

/// Whether two input vertices are one point: no coordinate differs by more
/// than 1e-9 m, or, far from the origin where a double cannot tell 1e-9 m
/// apart, by more than 4 units of rounding of the larger coordinate
/// (4·ε·|c|: ~0.9 µm at 1e9 m). Nothing a car can touch lies in between, and
/// an edge that short only upsets the crossing and convexity tests. A
/// non-finite coordinate is never the same as anything, so it still reaches
/// the check that names it.
bool sameVertex(const Point2& a, const Point2& b);

/// Whether the last vertex connects back to the first.
enum class Closure { Closed, Open };

/// Drops the repeats real data carries (exporters write a vertex twice, and
/// SUMO and many CSV writers close a ring by repeating its first vertex): a
/// vertex that is sameVertex as the one kept before it, and, for a Closed
/// outline, last vertices that are sameVertex as the first. An Open polyline
/// keeps a last vertex equal to its first: that is a wall returning to its
/// start, and dropping it would lose its last side. Returns how many
/// vertices were dropped. The one place inputs are cleaned: the TPCAP, plan
/// request and SUMO readers all call it before judging a shape.
std::size_t dropRepeatedVertices(std::vector<Point2>& points, Closure closure);

/// What dropRepeatedVertices removed from the polygons of one input, for
/// the one line a reader reports per file.
struct DroppedVertices {
  std::size_t vertices{0};  ///< vertices dropped in all
  std::size_t polygons{0};  ///< polygons (and polylines) that lost at least one
  /// Counts one polygon's `dropped` vertices (nothing when 0).
  void add(std::size_t dropped);
};

/// "SOURCE: N repeated vertices dropped in M polygons" (singular for 1), or
/// "" when nothing was dropped.
std::string droppedVerticesNote(const std::string& source, const DroppedVertices& dropped);

/// The closed outline of `points` as sources write it: repeats dropped as
/// by dropRepeatedVertices(·, Closure::Closed).
std::vector<Point2> outlineOf(const std::vector<Point2>& points);

/// `points` minus `origin`: the geometry tests above multiply coordinates,
/// and at ~1e9 m those products lose every digit that matters.
std::vector<Point2> relativeTo(const std::vector<Point2>& points, const Point2& origin);

/// True when the closed polygon encloses no area: fewer than 3 points, or all
/// on one line to rounding (a symmetric bow-tie, whose signed area is 0 too,
/// does enclose area). Judged relative to its first vertex so a shape
/// far from the origin is judged like the same one near 0.
bool hasZeroArea(const std::vector<Point2>& poly);

/// Whether `p` lies inside the closed simple polygon or on its outline.
bool containsPoint(const std::vector<Point2>& poly, const Point2& p);

/// Whether segments [a,b] and [c,d] intersect (touching counts).
bool segmentsIntersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

}  // namespace hypark
