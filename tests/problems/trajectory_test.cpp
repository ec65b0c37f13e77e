#include "plan/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "plan/maneuver_planner.h"
#include "problems/example_problems.h"
#include "support/planner_runs.h"
#include "support/trajectory_checks.h"

namespace hypark {
namespace {

Path twoStretches() {
  Path p;
  p.append(Segment{.start = {0, 0, 0}, .length_m = 6.0, .curvature = 0.0, .gear = Gear::Forward});
  p.append(Segment{.start = p.end(), .length_m = 2.0, .curvature = 0.2, .gear = Gear::Forward});
  p.append(Segment{.start = p.end(), .length_m = 3.0, .curvature = -0.3, .gear = Gear::Reverse});
  return p;
}

// Properties every trajectory must have: starts at the start, ends exactly at
// the path's end at rest, time steps of dt (the last may be shorter), speeds
// within the gear's limit, speed changes within a·dt, continuous poses.
void expectValid(const Trajectory& tr, const Path& path, const TrajectoryLimits& lim, double dt, double v0) {
  ASSERT_GE(tr.points.size(), 2u);
  EXPECT_EQ(tr.points.front().pose, path.start());
  EXPECT_NEAR(tr.points.front().speed_mps, v0, 1e-12);
  EXPECT_EQ(tr.points.back().pose, path.end());
  EXPECT_EQ(tr.points.back().speed_mps, 0.0);
  for (std::size_t i = 1; i < tr.points.size(); ++i) {
    const TrajectoryPoint& a = tr.points[i - 1];
    const TrajectoryPoint& b = tr.points[i];
    const double step = b.t_s - a.t_s;
    EXPECT_GT(step, 0.0);
    EXPECT_LE(step, dt + 1e-9);
    const double vmax = b.gear == Gear::Forward ? lim.forward_speed_mps : lim.reverse_speed_mps;
    EXPECT_LE(b.speed_mps, std::max(vmax, v0) + 1e-9);
    EXPECT_LE(std::abs(b.speed_mps - a.speed_mps), lim.accel_mps2 * step + 1e-9) << "at t = " << b.t_s;
    // Distance per step bounded by the speeds (no jumps); a peak between two
    // samples can be a·dt/2 above both.
    EXPECT_LE(std::abs(b.s_m - a.s_m),
              (std::max(a.speed_mps, b.speed_mps) + 0.5 * lim.accel_mps2 * step) * step + 1e-9);
  }
}

TEST(Trajectory, TrapezoidsWithAStopAndDwellAtTheCusp) {
  const Path p = twoStretches();
  const TrajectoryLimits lim;
  const Trajectory tr = timeParameterize(p, lim, 0.1);
  expectValid(tr, p, lim, 0.1, 0.0);
  // Forward 8 m at 2 m/s: 2 s up (2 m), 2 s cruise (4 m), 2 s down (2 m);
  // dwell 0.5 s; reverse 3 m at 1 m/s: 1 s up, 2 s cruise, 1 s down.
  EXPECT_NEAR(tr.duration_s(), 6.0 + 0.5 + 4.0, 1e-9);
  // At the cusp the car stands for the dwell.
  int standing_at_cusp = 0;
  for (const TrajectoryPoint& q : tr.points)
    if (std::abs(q.s_m - 8.0) < 1e-9 && q.speed_mps == 0.0) ++standing_at_cusp;
  EXPECT_GE(standing_at_cusp, 5);
  double vmax_fwd = 0, vmax_rev = 0;
  for (const TrajectoryPoint& q : tr.points)
    (q.gear == Gear::Forward ? vmax_fwd : vmax_rev) =
        std::max(q.gear == Gear::Forward ? vmax_fwd : vmax_rev, q.speed_mps);
  EXPECT_NEAR(vmax_fwd, 2.0, 1e-9);
  EXPECT_NEAR(vmax_rev, 1.0, 1e-9);
}

TEST(Trajectory, ShortStretchNeverReachesTheLimit) {
  Path p;
  p.append(Segment{.start = {0, 0, 0}, .length_m = 1.0, .curvature = 0.0, .gear = Gear::Forward});
  const Trajectory tr = timeParameterize(p, {}, 0.05);
  expectValid(tr, p, {}, 0.05, 0.0);
  double peak = 0;
  for (const TrajectoryPoint& q : tr.points) peak = std::max(peak, q.speed_mps);
  EXPECT_NEAR(peak, 1.0, 0.05);  // triangle: v = sqrt(a·L) = 1 m/s
  EXPECT_NEAR(tr.duration_s(), 2.0, 1e-9);
}

TEST(Trajectory, BrakesFirstWhenTakenOverFasterThanTheLimit) {
  const Path p = twoStretches();
  const Trajectory tr = timeParameterize(p, {}, 0.1, 3.0);
  expectValid(tr, p, {}, 0.1, 3.0);
  EXPECT_NEAR(tr.points[1].speed_mps, 2.9, 1e-9);
  EXPECT_THROW(timeParameterize(p, {}, 0.1, 5.0), std::invalid_argument);  // 12.5 m to stop > 8 m stretch
}

TEST(Trajectory, APlannedManeuverIsDrivable) {
  const PlanProblem prob = exampleProblem("reverse-in");
  HybridConfig cfg;
  cfg.k = 2;
  const PlanResult r = planManeuver(prob, cfg);
  ASSERT_TRUE(r.solved());
  const TrajectoryLimits lim;
  const Trajectory tr = timeParameterize(r.path, lim, 0.1);
  expectValid(tr, r.path, lim, 0.1, 0.0);
  for (std::size_t i = 1; i < tr.points.size(); ++i) {
    const Pose2& a = tr.points[i - 1].pose;
    const Pose2& b = tr.points[i].pose;
    EXPECT_LE(std::hypot(b.x - a.x, b.y - a.y), lim.forward_speed_mps * 0.1 + 1e-9);
  }
}

TEST(Trajectory, PlannedManeuversKeepTheFrontBumperWithinItsSpeedCap) {
  // As a SUMO run drives them: the front bumper (what moveToXY places) held
  // to the vType's maxSpeed, the plan's cost timed with the same limits, and
  // the executor's braking when it yields, from any state.
  for (const std::string& name : exampleNames()) {
    const PlanProblem prob = exampleProblem(name);
    for (const double max_speed : {2.0, 1.0}) {
      const TrajectoryLimits lim{.tracked_point_m = prob.car.wheelbase_m + prob.car.front_overhang_m,
                                 .tracked_speed_mps = max_speed};
      HybridConfig cfg = test::hybridRuns(1, 2);
      cfg.cprm.weights.limits = lim;
      const PlanResult r = planManeuver(prob, cfg);
      const std::string label = name + " at " + std::to_string(max_speed) + " m/s";
      ASSERT_TRUE(r.solved()) << label << ": " << r.reason;
      EXPECT_NEAR(r.metrics.duration_s, maneuverDuration_s(r.path, lim), 1e-9) << label;
      for (const double dt : {0.1, 0.05}) {
        const Trajectory tr = timeParameterize(r.path, lim, dt);
        expectValid(tr, r.path, lim, dt, 0.0);
        test::expectWithinLimits(tr, r.path, lim, label + ", dt " + std::to_string(dt));
        EXPECT_NEAR(tr.duration_s(), maneuverDuration_s(r.path, lim), 1e-9) << label;
      }
      const Trajectory tr = timeParameterize(r.path, lim, 0.1);
      TrajectoryLimits braking = lim;
      braking.accel_mps2 = 2.0 * lim.accel_mps2;
      for (std::size_t i = 0; i + 1 < tr.points.size(); i += 5) {
        const Trajectory brake =
            brakeAlong(pathFrom(r.path, tr.points[i].s_m), tr.points[i].speed_mps, braking.accel_mps2, 0.1);
        if (brake.points.size() >= 2)
          test::expectWithinLimits(brake, pathFrom(r.path, tr.points[i].s_m), braking,
                                   label + ", braking at t = " + std::to_string(tr.points[i].t_s));
      }
    }
  }
}

TEST(Trajectory, BadLimitsAreRefused) {
  const Path p = twoStretches();
  EXPECT_THROW(timeParameterize(p, {.forward_speed_mps = 0.0}, 0.1), std::invalid_argument);
  EXPECT_THROW(timeParameterize(p, {}, 0.0), std::invalid_argument);
  EXPECT_THROW(timeParameterize(p, {}, 0.1, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace hypark

namespace hypark {
namespace {

TEST(BrakeAlong, StopsWithinTheBrakingDistanceWithoutReversing) {
  const Path path({Segment{{0, 0, 0}, 20.0, 0.0, Gear::Forward}, Segment{{20, 0, 0}, 5.0, 0.0, Gear::Reverse}});
  const Trajectory t = brakeAlong(path, 2.0, 1.0, 0.1);
  ASSERT_GE(t.points.size(), 2u);
  EXPECT_EQ(t.points.back().speed_mps, 0.0);
  EXPECT_NEAR(t.points.back().s_m, 2.0, 1e-9);  // v²/2a
  for (std::size_t i = 1; i < t.points.size(); ++i) {
    EXPECT_LE(t.points[i].speed_mps, t.points[i - 1].speed_mps);
    EXPECT_GE(t.points[i].s_m, t.points[i - 1].s_m);
    EXPECT_EQ(t.points[i].gear, Gear::Forward);
  }
}

TEST(BrakeAlong, NeverDrivesPastTheEndOfTheStretch) {
  const Path path({Segment{{0, 0, 0}, 1.0, 0.0, Gear::Forward}, Segment{{1, 0, 0}, 5.0, 0.0, Gear::Reverse}});
  const Trajectory t = brakeAlong(path, 2.0, 1.0, 0.1);
  EXPECT_NEAR(t.points.back().s_m, 1.0, 1e-9);
  EXPECT_NEAR(t.points.back().pose.x, 1.0, 1e-9);
  EXPECT_THROW(brakeAlong(path, 2.0, 0.0, 0.1), std::invalid_argument);
}

TEST(PathFrom, CutsInsideASegmentAndKeepsTheEnd) {
  const Path path({Segment{{0, 0, 0}, 4.0, 0.25, Gear::Forward}, Segment{{0, 0, 0}, 3.0, 0.0, Gear::Reverse}});
  const Path fixed({path.segments()[0], Segment{path.segments()[0].end(), 3.0, 0.0, Gear::Reverse}});
  const Path rest = pathFrom(fixed, 2.5);
  EXPECT_NEAR(rest.length(), fixed.length() - 2.5, 1e-12);
  EXPECT_NEAR(rest.end().x, fixed.end().x, 1e-12);
  EXPECT_NEAR(rest.end().y, fixed.end().y, 1e-12);
  EXPECT_NEAR(rest.start().x, poseAlong(fixed, 2.5).x, 1e-12);
  EXPECT_EQ(rest.segments().front().gear, Gear::Forward);
  EXPECT_TRUE(pathFrom(fixed, 100.0).empty());
  EXPECT_EQ(pathFrom(fixed, 0.0).segments(), fixed.segments());
}

}  // namespace
}  // namespace hypark
