#pragma once

#include "collision/obstacle.h"

namespace hypark::test {

/// The exact distance from `p` to the nearest obstacle or edge of the bounds,
/// by brute force over every edge (nothing shared with collision/): 0 inside
/// a polygon or a wall's width, 0 on or outside the bounds. What the tests of
/// the distance field and of the control roadmap measure them against.
double distanceToWorld(const Point2& p, const WorldSpec& world);

}  // namespace hypark::test
