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

}  // namespace
}  // namespace hypark
