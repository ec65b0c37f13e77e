#include "core/polygon.h"

#include <gtest/gtest.h>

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
