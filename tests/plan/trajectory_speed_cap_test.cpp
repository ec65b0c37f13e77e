// The time parameterization's cap on the tracked point (SUMO's front bumper):
// in a turn it moves faster than the rear axle, and the trajectory keeps it
// within its own limit as well as the rear axle within the gear's.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "plan/random.h"
#include "plan/reeds_shepp.h"
#include "plan/trajectory.h"
#include "support/trajectory_checks.h"

namespace hypark {
namespace {

// The TPCAP car's front bumper: wheelbase 2.8 m + front overhang 0.96 m.
constexpr double kBumper_m = 3.76;

TrajectoryLimits bumperAt(double speed_mps) {
  return TrajectoryLimits{.tracked_point_m = kBumper_m, .tracked_speed_mps = speed_mps};
}

// Straight, a tight left arc, straight: the arc's limit is the lowest.
Path straightArcStraight(Gear g = Gear::Forward) {
  Path p;
  p.append(Segment{.start = {0, 0, 0}, .length_m = 8.0, .curvature = 0.0, .gear = g});
  p.append(Segment{.start = p.end(), .length_m = 3.0, .curvature = 0.3, .gear = g});
  p.append(Segment{.start = p.end(), .length_m = 8.0, .curvature = 0.0, .gear = g});
  return p;
}

TEST(TrajectorySpeedCap, TheRearAxleLimitInATurnPutsTheTrackedPointAtItsCap) {
  const TrajectoryLimits lim = bumperAt(2.0);
  // v·√(1 + (κd)²) = 2 m/s at the bumper.
  EXPECT_NEAR(lim.speed_mps(Gear::Forward, 0.3), 2.0 / std::sqrt(1.0 + 1.128 * 1.128), 1e-12);
  EXPECT_NEAR(lim.speed_mps(Gear::Forward, -0.3), lim.speed_mps(Gear::Forward, 0.3), 1e-15);
  EXPECT_EQ(lim.speed_mps(Gear::Forward, 0.0), 2.0);
  // Reverse keeps its own lower limit where the cap does not bind.
  EXPECT_EQ(lim.speed_mps(Gear::Reverse, 0.1), 1.0);
  EXPECT_NEAR(bumperAt(0.8).speed_mps(Gear::Reverse, 0.3), 0.8 / std::sqrt(1.0 + 1.128 * 1.128), 1e-12);
  // No cap (the default): the gear's limit whatever the curvature.
  EXPECT_EQ(TrajectoryLimits{}.speed_mps(Gear::Forward, 0.3), 2.0);
  EXPECT_EQ(TrajectoryLimits{}.speed_mps(Gear::Reverse, 0.3), 1.0);
}

TEST(TrajectorySpeedCap, BrakesBeforeACappedTurnAndSpeedsUpOnlyPastIt) {
  const Path p = straightArcStraight();
  const TrajectoryLimits lim = bumperAt(2.0);
  const Trajectory tr = timeParameterize(p, lim, 0.1);
  test::expectWithinLimits(tr, p, lim, "straight-arc-straight");
  const double c = lim.speed_mps(Gear::Forward, 0.3);  // 1.327 m/s
  // Up to 2 m/s (2 m), cruise, brake to c by the arc, the arc at c, up to 2
  // again, cruise, brake to a stop (2 m); at a = 1 m/s² each change of
  // speed takes |Δv| s over (v1² − v2²)/2 m.
  const double change_m = (4.0 - c * c) / 2.0;
  const double cruise_m = 8.0 - 2.0 - change_m;
  EXPECT_NEAR(tr.duration_s(), 2.0 + cruise_m / 2.0 + (2.0 - c) + 3.0 / c + (2.0 - c) + cruise_m / 2.0 + 2.0, 1e-9);
  EXPECT_NEAR(maneuverDuration_s(p, lim), tr.duration_s(), 1e-12);
  double fastest_in_arc = 0.0, fastest = 0.0;
  for (const TrajectoryPoint& q : tr.points) {
    if (q.s_m > 8.0 && q.s_m < 11.0) fastest_in_arc = std::max(fastest_in_arc, q.speed_mps);
    fastest = std::max(fastest, q.speed_mps);
  }
  EXPECT_NEAR(fastest_in_arc, c, 1e-9);
  EXPECT_NEAR(fastest, 2.0, 1e-9);
}

TEST(TrajectorySpeedCap, ACapThatNeverBindsChangesNothing) {
  const Path p = straightArcStraight();
  Path with_cusp = p;
  with_cusp.append(Segment{.start = p.end(), .length_m = 4.0, .curvature = -0.3, .gear = Gear::Reverse});
  for (const double v0 : {0.0, 1.5}) {
    const Trajectory plain = timeParameterize(with_cusp, {}, 0.1, v0);
    const Trajectory loose = timeParameterize(with_cusp, bumperAt(100.0), 0.1, v0);
    ASSERT_EQ(plain.points.size(), loose.points.size());
    for (std::size_t i = 0; i < plain.points.size(); ++i) {
      EXPECT_EQ(plain.points[i].t_s, loose.points[i].t_s);
      EXPECT_EQ(plain.points[i].pose, loose.points[i].pose);
      EXPECT_EQ(plain.points[i].speed_mps, loose.points[i].speed_mps);
      EXPECT_EQ(plain.points[i].s_m, loose.points[i].s_m);
    }
  }
}

TEST(TrajectorySpeedCap, ReverseStrokesAreCappedToo) {
  const Path p = straightArcStraight(Gear::Reverse);
  const TrajectoryLimits lim = bumperAt(0.8);
  const Trajectory tr = timeParameterize(p, lim, 0.05);
  test::expectWithinLimits(tr, p, lim, "reverse");
  double fastest = 0.0, fastest_in_arc = 0.0;
  for (const TrajectoryPoint& q : tr.points) {
    EXPECT_EQ(q.gear, Gear::Reverse);
    fastest = std::max(fastest, q.speed_mps);
    if (q.s_m > 8.0 && q.s_m < 11.0) fastest_in_arc = std::max(fastest_in_arc, q.speed_mps);
  }
  EXPECT_NEAR(fastest, 0.8, 1e-9);  // the cap, below the reverse limit, on the straights
  EXPECT_NEAR(fastest_in_arc, lim.speed_mps(Gear::Reverse, 0.3), 1e-9);
}

TEST(TrajectorySpeedCap, ShortRunsBetweenCapsNeverJumpAboveThem) {
  // Alternating arcs and short straights: the straights are too short to
  // reach the gear's limit, so the speed rises and falls within each.
  Path p;
  Pose2 at{0, 0, 0};
  for (int k = 0; k < 6; ++k) {
    p.append(Segment{.start = at, .length_m = 0.7, .curvature = k % 2 ? 0.0 : (k % 4 ? -0.3 : 0.25)});
    at = p.end();
  }
  for (const double cap : {2.0, 1.2, 0.5}) {
    const TrajectoryLimits lim = bumperAt(cap);
    for (const double dt : {0.1, 0.05, 0.3}) {
      const Trajectory tr = timeParameterize(p, lim, dt);
      test::expectWithinLimits(tr, p, lim, "cap " + std::to_string(cap) + ", dt " + std::to_string(dt));
      EXPECT_EQ(tr.points.back().pose, p.end());
      EXPECT_EQ(tr.points.back().speed_mps, 0.0);
    }
  }
}

TEST(TrajectorySpeedCap, ReedsSheppPathsKeepTheBumperWithinItsCapAtEverySample) {
  Rng rng(11);
  int capped = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Pose2 to{rng.uniform(-12, 12), rng.uniform(-12, 12), rng.uniform(-3.1, 3.1)};
    const Path p = reedsSheppShortest({0, 0, 0}, to, 3.0);
    if (p.empty()) continue;
    for (const double cap : {2.0, 1.2}) {
      const TrajectoryLimits lim = bumperAt(cap);
      const Trajectory tr = timeParameterize(p, lim, 0.1);
      test::expectWithinLimits(tr, p, lim, "trial " + std::to_string(trial) + ", cap " + std::to_string(cap));
      EXPECT_NEAR(maneuverDuration_s(p, lim), tr.duration_s(), 1e-9);
      EXPECT_GE(tr.duration_s(), maneuverDuration_s(p, {}) - 1e-9);  // a cap never makes it faster
      capped += tr.duration_s() > maneuverDuration_s(p, {}) + 1e-6 ? 1 : 0;
    }
  }
  EXPECT_GT(capped, 60);  // the 3 m turns bind the cap in most of them
}

TEST(TrajectorySpeedCap, ATakeOverAboveTheCapBrakesAtTheLimitUntilUnderIt) {
  // 3 m/s on a 6 m straight into a capped arc: 4.5 m to stop, so it brakes
  // from the start, and is at the arc's limit on entering it.
  Path p;
  p.append(Segment{.start = {0, 0, 0}, .length_m = 6.0, .curvature = 0.0});
  p.append(Segment{.start = p.end(), .length_m = 4.0, .curvature = 0.3});
  const TrajectoryLimits lim = bumperAt(2.0);
  const Trajectory tr = timeParameterize(p, lim, 0.1, 3.0);
  test::expectWithinLimits(tr, p, lim, "take-over at 3 m/s", 3.0);
  EXPECT_NEAR(tr.points[1].speed_mps, 2.9, 1e-9);
  // At 1 m/s² it is down to 2 m/s after 2.5 m, cruises, and brakes again to
  // be at the arc's 1.327 m/s where the arc starts.
  for (const TrajectoryPoint& q : tr.points) {
    if (q.s_m >= 6.0) {
      EXPECT_LE(q.speed_mps, lim.speed_mps(Gear::Forward, 0.3) + 1e-9) << "t = " << q.t_s;
    }
  }
  EXPECT_THROW(timeParameterize(p, lim, 0.1, 9.0), std::invalid_argument);  // 40.5 m to stop > 10 m
}

TEST(TrajectorySpeedCap, BrakingFromACappedTrajectoryStaysWithinTheCap) {
  // What the executor does when it yields: brakeAlong (twice the
  // acceleration) from any state of the timed trajectory.
  const Path p = straightArcStraight();
  const TrajectoryLimits lim = bumperAt(1.5);
  const Trajectory tr = timeParameterize(p, lim, 0.1);
  for (std::size_t i = 0; i + 1 < tr.points.size(); i += 3) {
    const Path rest = pathFrom(p, tr.points[i].s_m);
    const Trajectory brake = brakeAlong(rest, tr.points[i].speed_mps, 2.0 * lim.accel_mps2, 0.1);
    if (brake.points.size() < 2) continue;
    TrajectoryLimits braking = lim;
    braking.accel_mps2 = 2.0 * lim.accel_mps2;
    test::expectWithinLimits(brake, rest, braking, "braking from t = " + std::to_string(tr.points[i].t_s));
  }
}

TEST(TrajectorySpeedCap, BadCapsAreRefusedNamingThem) {
  const Path p = straightArcStraight();
  auto message = [&](const TrajectoryLimits& lim) {
    try {
      timeParameterize(p, lim, 0.1);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(bumperAt(0.0)).find("tracked point speed limit"), std::string::npos);
  EXPECT_NE(message(bumperAt(-1.0)).find("tracked point speed limit"), std::string::npos);
  EXPECT_NE(message(bumperAt(std::nan(""))).find("tracked point speed limit"), std::string::npos);
  EXPECT_NE(message({.tracked_point_m = std::nan(""), .tracked_speed_mps = 2.0}).find("tracked point distance"),
            std::string::npos);
  EXPECT_EQ(message(bumperAt(std::numeric_limits<double>::infinity())), "");
}

}  // namespace
}  // namespace hypark
