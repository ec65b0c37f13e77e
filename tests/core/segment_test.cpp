#include "core/segment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/path.h"

namespace hypark {
namespace {

constexpr double kPi = std::numbers::pi;

// Euler integration of dx/ds = g cosθ, dy/ds = g sinθ, dθ/ds = g κ, as an
// independent reference for the closed form.
Pose2 integrate(const Segment& s, int steps = 200000) {
  Pose2 p = s.start;
  const double ds = s.length_m / steps;
  const double g = sign(s.gear);
  for (int i = 0; i < steps; ++i) {
    const double mid = p.theta + 0.5 * g * s.curvature * ds;
    p.x += g * std::cos(mid) * ds;
    p.y += g * std::sin(mid) * ds;
    p.theta += g * s.curvature * ds;
  }
  p.theta = normalizeAngle(p.theta);
  return p;
}

TEST(NormalizeAngle, RangeIsHalfOpen) {
  EXPECT_DOUBLE_EQ(normalizeAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(normalizeAngle(-kPi), kPi);
  EXPECT_NEAR(normalizeAngle(3 * kPi + 0.1), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(normalizeAngle(-7.0), -7.0 + 2 * kPi, 1e-12);
}

TEST(Segment, StraightLineForwardAndReverse) {
  const Segment f{.start = {1, 2, kPi / 2}, .length_m = 3, .curvature = 0, .gear = Gear::Forward};
  EXPECT_NEAR(f.end().x, 1, 1e-12);
  EXPECT_NEAR(f.end().y, 5, 1e-12);
  const Segment r{.start = {1, 2, kPi / 2}, .length_m = 3, .curvature = 0, .gear = Gear::Reverse};
  EXPECT_NEAR(r.end().y, -1, 1e-12);
  EXPECT_DOUBLE_EQ(r.end().theta, kPi / 2);
}

TEST(Segment, LeftSteerTurnsCounterClockwiseForwardAndClockwiseInReverse) {
  const double r = 3.0;
  const Segment f{.start = {0, 0, 0}, .length_m = r * kPi / 2, .curvature = 1 / r, .gear = Gear::Forward};
  EXPECT_NEAR(f.end().x, r, 1e-12);
  EXPECT_NEAR(f.end().y, r, 1e-12);
  EXPECT_NEAR(f.end().theta, kPi / 2, 1e-12);
  const Segment b{.start = {0, 0, 0}, .length_m = r * kPi / 2, .curvature = 1 / r, .gear = Gear::Reverse};
  EXPECT_NEAR(b.end().x, -r, 1e-12);
  EXPECT_NEAR(b.end().y, r, 1e-12);
  EXPECT_NEAR(b.end().theta, -kPi / 2, 1e-12);
}

TEST(Segment, ClosedFormMatchesIntegrationIncludingTinyTurns) {
  for (const double kappa : {0.3, -0.2, 1e-6, -3e-7, 0.33})
    for (const Gear g : {Gear::Forward, Gear::Reverse}) {
      const Segment s{.start = {-4, 7, 2.5}, .length_m = 6.0, .curvature = kappa, .gear = g};
      const Pose2 a = s.end();
      const Pose2 b = integrate(s);
      EXPECT_NEAR(a.x, b.x, 1e-8) << kappa;
      EXPECT_NEAR(a.y, b.y, 1e-8) << kappa;
      EXPECT_NEAR(normalizeAngle(a.theta - b.theta), 0, 1e-9) << kappa;
    }
}

TEST(Segment, ReversedDrivesBackToTheStart) {
  const Segment s{.start = {2, -1, 0.4}, .length_m = 2.5, .curvature = -0.25, .gear = Gear::Forward};
  const Segment r = reversed(s);
  EXPECT_EQ(r.gear, Gear::Reverse);
  EXPECT_EQ(r.curvature, s.curvature);
  EXPECT_NEAR(r.end().x, s.start.x, 1e-12);
  EXPECT_NEAR(r.end().y, s.start.y, 1e-12);
  EXPECT_NEAR(normalizeAngle(r.end().theta - s.start.theta), 0, 1e-12);
}

TEST(Path, SampleKeepsSpacingAndEveryJoint) {
  Path p;
  p.append(Segment{.start = {0, 0, 0}, .length_m = 1.0, .curvature = 0, .gear = Gear::Forward});
  p.append(Segment{.start = p.end(), .length_m = 0.35, .curvature = 0.3, .gear = Gear::Reverse});
  const auto smp = p.sample(0.1);
  ASSERT_FALSE(smp.empty());
  EXPECT_EQ(smp.front().pose, p.start());
  EXPECT_NEAR(smp.back().s_m, 1.35, 1e-12);
  for (std::size_t i = 1; i < smp.size(); ++i) EXPECT_LE(smp[i].s_m - smp[i - 1].s_m, 0.1 + 1e-12);
  // The joint pose appears with both gears: once as the end of the line, once as the start of the arc.
  int at_joint = 0;
  for (const PathSample& s : smp) at_joint += std::abs(s.s_m - 1.0) < 1e-12 ? 1 : 0;
  EXPECT_EQ(at_joint, 2);
  EXPECT_THROW(p.sample(0.0), std::invalid_argument);
}

TEST(Path, ReversedPathRunsBackwards) {
  Path p;
  p.append(Segment{.start = {0, 0, 0}, .length_m = 2.0, .curvature = 0.2, .gear = Gear::Forward});
  p.append(Segment{.start = p.end(), .length_m = 1.0, .curvature = 0, .gear = Gear::Reverse});
  const Path r = reversed(p);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r.start().x, p.end().x, 1e-12);
  EXPECT_NEAR(r.end().x, p.start().x, 1e-12);
  EXPECT_NEAR(r.end().y, p.start().y, 1e-12);
  EXPECT_EQ(r.segments()[0].gear, Gear::Forward);
  EXPECT_EQ(r.segments()[1].gear, Gear::Reverse);
  EXPECT_DOUBLE_EQ(r.length(), 3.0);
}

TEST(Path, MergeContinuationsFoldsPiecesOfOneSegment) {
  const Segment whole{.start = {1, 2, 0.3}, .length_m = 3.0, .curvature = 0.2, .gear = Gear::Forward};
  Path cut;
  cut.append(Segment{.start = whole.start, .length_m = 1.0, .curvature = 0.2, .gear = Gear::Forward});
  cut.append(Segment{.start = cut.end(), .length_m = 2.0, .curvature = 0.2, .gear = Gear::Forward});
  cut.append(Segment{.start = cut.end(), .length_m = 1.0, .curvature = 0.2, .gear = Gear::Reverse});
  const Path merged = mergeContinuations(cut);
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_DOUBLE_EQ(merged.segments()[0].length_m, 3.0);
  EXPECT_NEAR(merged.segments()[0].end().x, whole.end().x, 1e-12);
  EXPECT_EQ(merged.segments()[1].gear, Gear::Reverse);  // a gear change is never folded
  // Same gear and curvature but not touching: kept apart.
  Path gap;
  gap.append(Segment{.start = {0, 0, 0}, .length_m = 1.0, .curvature = 0.0, .gear = Gear::Forward});
  gap.append(Segment{.start = {5, 0, 0}, .length_m = 1.0, .curvature = 0.0, .gear = Gear::Forward});
  EXPECT_EQ(mergeContinuations(gap).size(), 2u);
}

TEST(Path, ZeroLengthSegmentsAreDroppedAndNegativeOnesRefused) {
  Path p;
  p.append(Segment{.start = {}, .length_m = 0.0});
  EXPECT_TRUE(p.empty());
  EXPECT_THROW(p.append(Segment{.start = {}, .length_m = -1.0}), std::invalid_argument);
  EXPECT_THROW(p.append(Segment{.start = {}, .length_m = std::nan("")}), std::invalid_argument);
}

}  // namespace
}  // namespace hypark
