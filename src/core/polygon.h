#pragma once

#include <vector>

#include "core/pose2.h"

namespace hypark {

/// The signed area (m²) of a closed polygon; > 0 when counter-clockwise.
double signedArea(const std::vector<Point2>& poly);

/// True when no two non-adjacent edges of the closed polygon touch or cross.
bool isSimplePolygon(const std::vector<Point2>& poly);

/// True when the closed polygon is convex (collinear vertices allowed).
bool isConvexPolygon(const std::vector<Point2>& poly);

/// Whether segments [a,b] and [c,d] intersect (touching counts).
bool segmentsIntersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

}  // namespace hypark
