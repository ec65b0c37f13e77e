#pragma once

#include <vector>

#include "core/pose2.h"

namespace hypark {

/// Splits a simple polygon (either orientation) into convex pieces whose union
/// is the polygon: the polygon itself when it is convex, else the triangles of
/// an ear-clipping triangulation. FCL's narrow phase (GJK) needs convex shapes.
std::vector<std::vector<Point2>> convexPieces(const std::vector<Point2>& polygon);

}  // namespace hypark
