#include "plan/line_arc_line.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hypark {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRmin = 3.0;

void expectReaches(const Path& p, const Pose2& from, const Pose2& to) {
  EXPECT_NEAR(p.start().x, from.x, 1e-12);
  EXPECT_NEAR(p.end().x, to.x, 1e-9);
  EXPECT_NEAR(p.end().y, to.y, 1e-9);
  EXPECT_NEAR(normalizeAngle(p.end().theta - to.theta), 0.0, 1e-9);
}

TEST(LineArcLine, QuarterTurnMatchesTheFormula) {
  // Corner of the heading lines at (10, 0): a = 10, b = -6 (p2 is 6 past the corner).
  const Pose2 p1{0, 0, 0}, p2{10, 6, kPi / 2};
  const auto path = lineArcLine(p1, p2, Gear::Forward, kRmin);
  ASSERT_TRUE(path);
  // d = 6, R = 6·cot(45°) = 6, length = |10 − 6| + 6·π/2.
  EXPECT_NEAR(path->length(), 4.0 + 6.0 * kPi / 2, 1e-12);
  ASSERT_EQ(path->size(), 2u);
  EXPECT_TRUE(path->segments()[0].isLine());
  EXPECT_NEAR(path->segments()[1].curvature, 1.0 / 6.0, 1e-12);
  expectReaches(*path, p1, p2);
  EXPECT_EQ(lineArcLineLength(p1, p2, Gear::Forward, kRmin).value(), path->length());
}

TEST(LineArcLine, ReverseNeedsTheCornerBehind) {
  const Pose2 p1{0, 0, 0}, p2{10, 6, kPi / 2};
  EXPECT_FALSE(lineArcLine(p1, p2, Gear::Reverse, kRmin));
  // Reverse: the corner (−10, 0) is behind p1 and ahead of p2.
  const Pose2 q2{-10, -6, kPi / 2};
  const auto path = lineArcLine(p1, q2, Gear::Reverse, kRmin);
  ASSERT_TRUE(path);
  for (const Segment& s : path->segments()) EXPECT_EQ(s.gear, Gear::Reverse);
  expectReaches(*path, p1, q2);
  EXPECT_NEAR(path->length(), 4.0 + 6.0 * kPi / 2, 1e-12);
}

TEST(LineArcLine, ArcFirstWhenTheStartIsCloserToTheCorner) {
  const Pose2 p1{0, 0, 0}, p2{4, 9, kPi / 2};  // a = 4, b = −9
  const auto path = lineArcLine(p1, p2, Gear::Forward, kRmin);
  ASSERT_TRUE(path);
  EXPECT_FALSE(path->segments()[0].isLine());
  EXPECT_TRUE(path->segments()[1].isLine());
  EXPECT_NEAR(path->length(), 5.0 + 4.0 * kPi / 2, 1e-12);
  expectReaches(*path, p1, p2);
}

TEST(LineArcLine, RadiusJustUnderAndOverTheMinimum) {
  // A quarter turn has R = d: d just below and above R_min.
  const Pose2 p1{0, 0, 0};
  EXPECT_FALSE(lineArcLine(p1, {kRmin - 1e-6, kRmin - 1e-6, kPi / 2}, Gear::Forward, kRmin));
  const auto ok = lineArcLine(p1, {kRmin + 1e-6, kRmin + 1e-6, kPi / 2}, Gear::Forward, kRmin);
  ASSERT_TRUE(ok);
  EXPECT_LE(std::abs(ok->segments().back().curvature), 1.0 / kRmin);
}

TEST(LineArcLine, ParallelAndCollinearCases) {
  const Pose2 p1{0, 0, 0.3};
  const Pose2 ahead{5 * std::cos(0.3), 5 * std::sin(0.3), 0.3};
  const auto f = lineArcLine(p1, ahead, Gear::Forward, kRmin);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->size(), 1u);
  EXPECT_NEAR(f->length(), 5.0, 1e-12);
  EXPECT_FALSE(lineArcLine(p1, ahead, Gear::Reverse, kRmin));  // it is not behind
  EXPECT_TRUE(lineArcLine(ahead, p1, Gear::Reverse, kRmin));
  // Parallel but offset sideways: no single arc joins them.
  EXPECT_FALSE(
      lineArcLine(p1, {ahead.x - 0.5 * std::sin(0.3), ahead.y + 0.5 * std::cos(0.3), 0.3}, Gear::Forward, kRmin));
  // Opposite headings never.
  EXPECT_FALSE(lineArcLine({0, 0, 0}, {0, 10, kPi}, Gear::Forward, kRmin));
  EXPECT_FALSE(lineArcLine({0, 0, 0}, {0, 10, kPi}, Gear::Reverse, kRmin));
}

TEST(LineArcLine, CornerBehindTheStartIsInfeasibleForward) {
  // Heading lines meet behind p1 (a < 0).
  EXPECT_FALSE(lineArcLine({0, 0, 0}, {-10, 6, kPi / 2}, Gear::Forward, kRmin));
  // Meets ahead of p1 but p2 is before the corner (b > 0).
  EXPECT_FALSE(lineArcLine({0, 0, 0}, {10, -6, kPi / 2}, Gear::Forward, kRmin));
}

TEST(LineArcLine, UTurnWithNearlyOppositeHeadingsEndsAtTheGoal) {
  // The corner of the heading lines is ~1e9 m away, so a and b are huge and
  // nearly cancel: computed as ||a| − |b|| the straight part was 1.7e-7 m off
  // (found by the local-planner fuzz target).
  const Pose2 p1{0, 0, 0}, p2{3, 10, kPi - 1e-8};
  const auto path = lineArcLine(p1, p2, Gear::Forward, kRmin);
  ASSERT_TRUE(path);
  expectReaches(*path, p1, p2);
  // The arc is a half circle of radius ~5 and the line the 3 m in between.
  EXPECT_NEAR(path->length(), 3.0 + 5.0 * kPi, 1e-6);
}

TEST(LineArcLine, UTurnWithAStraightPartBelowTheRoundingOfAAndB) {
  // a and b are ~5e9 m, the straight part 5e-9 m: the order of line and arc
  // must come from a + b, not from comparing |a| and |b| (found by fuzzing).
  const Pose2 p1{0, 0, 0}, p2{1.5e-8, 10, kPi - 2e-9};
  const auto path = lineArcLine(p1, p2, Gear::Forward, kRmin);
  ASSERT_TRUE(path);
  ASSERT_EQ(path->size(), 2u);
  EXPECT_TRUE(path->segments()[0].isLine());
  expectReaches(*path, p1, p2);
}

TEST(LineArcLine, PosesNearTheLargestDoubleAreInfeasible) {
  // The straight part ran past -1.8e308 and the path held -inf (found by fuzzing).
  const Pose2 p1{0.26, -1.07e308, 0.074}, p2{0.23, -20, -3.11};
  EXPECT_FALSE(lineArcLine(p1, p2, Gear::Forward, kRmin));
  EXPECT_FALSE(lineArcLineLength(p1, p2, Gear::Forward, kRmin));
  EXPECT_FALSE(lineArcLine({std::nan(""), 0, 0}, p2, Gear::Forward, kRmin));
}

}  // namespace
}  // namespace hypark
