#include "core/polygon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace hypark {
namespace {

TEST(Polygon, AreaSignFollowsOrientation) {
  const std::vector<Point2> sq{{0, 0}, {2, 0}, {2, 3}, {0, 3}};
  EXPECT_DOUBLE_EQ(signedArea(sq), 6.0);
  const std::vector<Point2> cw{{0, 0}, {0, 3}, {2, 3}, {2, 0}};
  EXPECT_DOUBLE_EQ(signedArea(cw), -6.0);
}

TEST(Polygon, SimpleConvexAndBowTie) {
  const std::vector<Point2> l{{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}};
  EXPECT_TRUE(isSimplePolygon(l));
  EXPECT_FALSE(isConvexPolygon(l));
  const std::vector<Point2> bow{{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  EXPECT_FALSE(isSimplePolygon(bow));
  const std::vector<Point2> tri{{0, 0}, {1, 0}, {0, 1}};
  EXPECT_TRUE(isConvexPolygon(tri));
  const std::vector<Point2> repeated{{0, 0}, {1, 0}, {1, 0}, {0, 1}};
  EXPECT_FALSE(isSimplePolygon(repeated));
}

TEST(Polygon, DropRepeatedVerticesCountsConsecutiveAndClosingRepeats) {
  std::vector<Point2> ring{{0, 0}, {0, 0}, {1, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}, {0, 0}};
  EXPECT_EQ(dropRepeatedVertices(ring, Closure::Closed), 5u);
  EXPECT_EQ(ring, (std::vector<Point2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  // Nothing to drop: unchanged, 0.
  std::vector<Point2> clean = ring;
  EXPECT_EQ(dropRepeatedVertices(clean, Closure::Closed), 0u);
  EXPECT_EQ(clean, ring);
  // An open polyline that returns to its start keeps its last side.
  std::vector<Point2> loop{{0, 0}, {4, 0}, {4, 0}, {4, 3}, {0, 0}};
  EXPECT_EQ(dropRepeatedVertices(loop, Closure::Open), 1u);
  EXPECT_EQ(loop, (std::vector<Point2>{{0, 0}, {4, 0}, {4, 3}, {0, 0}}));
  // All one point: one is left, for the caller to refuse by name.
  std::vector<Point2> dot{{2, 2}, {2, 2}, {2, 2}};
  EXPECT_EQ(dropRepeatedVertices(dot, Closure::Closed), 2u);
  EXPECT_EQ(dot.size(), 1u);
  std::vector<Point2> none;
  EXPECT_EQ(dropRepeatedVertices(none, Closure::Closed), 0u);
}

TEST(Polygon, SameVertexIsWithinANanometreOrAFewRoundingUnitsFarOut) {
  EXPECT_TRUE(sameVertex({1, 2}, {1, 2}));
  EXPECT_TRUE(sameVertex({1, 2}, {1 + 0.9e-9, 2 - 0.9e-9}));
  EXPECT_FALSE(sameVertex({1, 2}, {1 + 2e-9, 2}));
  EXPECT_FALSE(sameVertex({0, 0}, {1e-6, 0})) << "a micrometre is a real edge near the origin";
  // At 1e9 m a double steps by 1.2e-7 m: 1 nm cannot be told, 3 steps are the same point, 1 mm is not.
  const double far = 1e9;
  double three_steps = far;
  for (int i = 0; i < 3; ++i) three_steps = std::nextafter(three_steps, 2 * far);
  EXPECT_TRUE(sameVertex({far, far}, {three_steps, far}));
  EXPECT_FALSE(sameVertex({far, far}, {far + 1e-3, far}));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(sameVertex({nan, 0}, {nan, 0})) << "a NaN point must reach the check that names it";
  std::vector<Point2> with_nan{{0, 0}, {nan, 0}, {nan, 0}, {1, 1}};
  EXPECT_EQ(dropRepeatedVertices(with_nan, Closure::Closed), 0u);
}

TEST(Polygon, DroppedVerticesNoteIsOneLinePerSource) {
  DroppedVertices d;
  EXPECT_EQ(droppedVerticesNote("lot.csv", d), "") << "nothing dropped, nothing said";
  d.add(0);
  EXPECT_EQ(d.polygons, 0u);
  d.add(1);
  EXPECT_EQ(droppedVerticesNote("lot.csv", d), "lot.csv: 1 repeated vertex dropped in 1 polygon");
  d.add(3);
  EXPECT_EQ(droppedVerticesNote("lot.csv", d), "lot.csv: 4 repeated vertices dropped in 2 polygons");
}

TEST(Polygon, OutlineDropsRepeatsAndTheClosingPoint) {
  const std::vector<Point2> sumo{{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  const std::vector<Point2> expected{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_EQ(outlineOf(sumo), expected);
  EXPECT_EQ(outlineOf({{2, 2}, {2, 2}}).size(), 1u);
}

TEST(Polygon, ZeroAreaMeansAllOnOneLineNotASignedAreaOfZero) {
  EXPECT_TRUE(hasZeroArea({{0, 0}, {1, 1}}));
  EXPECT_TRUE(hasZeroArea({{0, 0}, {1, 1}, {3, 3}, {2, 2}}));
  EXPECT_FALSE(hasZeroArea({{0, 0}, {2, 2}, {2, 0}, {0, 2}})) << "a symmetric bow-tie: signed area 0, but no line";
  EXPECT_FALSE(hasZeroArea({{0, 0}, {1, 0}, {1, 1}}));
  // Judged relative to the first vertex: the same line 1e10 m away.
  EXPECT_TRUE(hasZeroArea({{1e10, 1e10}, {1e10 + 1, 1e10 + 1}, {1e10 + 3, 1e10 + 3}}));
  EXPECT_FALSE(hasZeroArea({{1e10, 1e10}, {1e10 + 1, 1e10}, {1e10 + 1, 1e10 + 1}}));
}

TEST(Polygon, ContainsPointInsideAndOnTheOutline) {
  const std::vector<Point2> l{{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}};
  EXPECT_TRUE(containsPoint(l, {0.5, 3}));
  EXPECT_TRUE(containsPoint(l, {4, 0.5}));  // on an edge
  EXPECT_TRUE(containsPoint(l, {0, 0}));    // a vertex
  EXPECT_FALSE(containsPoint(l, {2, 2}));   // in the notch
  EXPECT_FALSE(containsPoint(l, {-1, 0}));
}

}  // namespace
}  // namespace hypark
