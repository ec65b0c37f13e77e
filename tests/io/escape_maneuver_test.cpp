#include "plan/escape_maneuver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "collision/collision_world.h"
#include "io/tpcap_reader.h"
#include "support/path_checker.h"
#include "support/planner_runs.h"
#include "support/tpcap_dir.h"

namespace hypark {
namespace {

/// A parallel slot between two parked cars with a kerb behind it, the car in
/// it with its rear axle at the origin heading +x and the road at y < 0.
/// `slack_m` is the slot's length minus the car's, `rear_gap_m` the part of it
/// behind the car; the kerb is `kerb_gap_m` from the car's left side.
struct Slot {
  double slack_m{0.5};
  double rear_gap_m{0.25};
  double kerb_gap_m{0.2};
};

PlanProblem slotProblem(const Slot& slot) {
  PlanProblem p;
  p.name = "tight parallel slot";
  const double back = -p.car.rear_overhang_m - slot.rear_gap_m;
  const double front = p.car.wheelbase_m + p.car.front_overhang_m + (slot.slack_m - slot.rear_gap_m);
  const double half = 0.5 * p.car.width_m;
  auto parked = [&](const std::string& id, double x0, double x1) {
    return Obstacle{.kind = ObstacleKind::Car, .id = id, .points = {{x0, -half}, {x1, -half}, {x1, half}, {x0, half}}};
  };
  const double kerb_y = half + slot.kerb_gap_m + 0.1;  // the wall's centre line, 0.2 m wide
  p.world.obstacles = {parked("behind", back - 4.6, back), parked("ahead", front, front + 4.6),
                       Obstacle{.kind = ObstacleKind::Wall,
                                .id = "kerb",
                                .points = {{back - 6.0, kerb_y}, {front + 6.0, kerb_y}},
                                .width_m = 0.2}};
  p.world.bounds = {-14, -9, 16, 9};
  p.start = {0, 0, 0};
  return p;
}

/// The lengths of the runs in one gear.
std::vector<double> strokes(const Path& path) {
  std::vector<double> out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Segment& s = path.segments()[i];
    if (i == 0 || s.gear != path.segments()[i - 1].gear) out.push_back(0.0);
    out.back() += s.length_m;
  }
  return out;
}

/// Everything an escape out of `problem.start` must be: it starts there and
/// joins up, keeps the car's curvature, is collision-free by the world's
/// check and by the independent checker, has no stroke shorter than the
/// minimum and ends in the open.
void expectValidEscape(const Path& path, const PlanProblem& problem, const CollisionWorld& world,
                       const EscapeConfig& config) {
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.start(), problem.start);
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Segment& s = path.segments()[i];
    EXPECT_GT(s.length_m, 0.0) << "segment " << i;
    EXPECT_LE(std::abs(s.curvature), problem.car.maxCurvature() * (1 + 1e-12)) << "segment " << i;
    EXPECT_FALSE(world.collides(s)) << "segment " << i;
    if (i > 0) {
      const Pose2 e = path.segments()[i - 1].end();
      EXPECT_NEAR(std::hypot(e.x - s.start.x, e.y - s.start.y), 0.0, 1e-9) << "segment " << i;
      EXPECT_NEAR(normalizeAngle(e.theta - s.start.theta), 0.0, 1e-9) << "segment " << i;
    }
  }
  PlanProblem out = problem;
  out.goal = path.end();
  const test::PathCheck check = test::checkPath(path, out, 0.005);
  EXPECT_TRUE(check.ok) << check.failure;
  for (const double s : strokes(path)) EXPECT_GE(s, config.min_move_m);
  EXPECT_GE(world.clearance(path.end()), config.open_clearance_m);
}

TEST(EscapeManeuver, LeavesASlotHalfAMetreLongerThanTheCarInFewStrokes) {
  const PlanProblem p = slotProblem({});
  const CollisionWorld world(p.world, p.car);  // the 2 cm margin
  const EscapeConfig config;
  EscapeStats stats;
  const std::vector<Path> escapes = escapeManeuvers(world, p.start, config, Clock::time_point::max(), &stats);
  ASSERT_FALSE(escapes.empty());
  EXPECT_LE(static_cast<int>(escapes.size()), config.max_results);
  EXPECT_EQ(stats.move_expansions, config.max_expansions) << "the move search finds no way out here";
  EXPECT_LE(stats.stroke_expansions, config.max_stroke_expansions);
  for (const Path& e : escapes) {
    expectValidEscape(e, p, world, config);
    // Measured: 20 strokes. The 4 cm lattice search this replaced needed 30
    // here (each move a multiple of 4 cm, so each stroke stopped short of contact).
    EXPECT_LE(strokes(e).size(), 22u);
  }
}

TEST(EscapeManeuver, NoStrokeIsShorterThanTheMinimum) {
  // Driven to contact, strokes here get as short as 7.6 cm (measured); with a
  // 10 cm minimum the search takes other profiles instead (12 strokes either way).
  const PlanProblem p = slotProblem({.slack_m = 0.6, .rear_gap_m = 0.3, .kerb_gap_m = 0.2});
  const CollisionWorld world(p.world, p.car);
  const EscapeConfig config{.min_move_m = 0.1};
  const std::vector<Path> escapes = escapeManeuvers(world, p.start, config);
  ASSERT_FALSE(escapes.empty());
  for (const Path& e : escapes) expectValidEscape(e, p, world, config);
}

TEST(EscapeManeuver, FromTheFrontOfTheSlotCloseToTheKerbToo) {
  // Measured: 30 strokes (a kerb 10 cm away leaves the rear little room to
  // swing); the lattice search found no way out.
  const PlanProblem p = slotProblem({.slack_m = 0.5, .rear_gap_m = 0.45, .kerb_gap_m = 0.1});
  const CollisionWorld world(p.world, p.car);
  const EscapeConfig config;
  const std::vector<Path> escapes = escapeManeuvers(world, p.start, config);
  ASSERT_FALSE(escapes.empty());
  for (const Path& e : escapes) expectValidEscape(e, p, world, config);
}

TEST(EscapeManeuver, AWayOutOfManyMovesGivesWayToOneOfFewerStrokes) {
  // A slot with the kerb 30 cm away: the move search finds a way out (17
  // strokes, measured), the stroke search one of 13.
  const PlanProblem p = slotProblem({.slack_m = 0.5, .rear_gap_m = 0.05, .kerb_gap_m = 0.3});
  const CollisionWorld world(p.world, p.car);
  const EscapeConfig config;
  const std::vector<Path> moves = escapeManeuvers(world, p.start, EscapeConfig{.stroke_search_above = 1000});
  const std::vector<Path> escapes = escapeManeuvers(world, p.start, config);
  ASSERT_FALSE(moves.empty());
  ASSERT_FALSE(escapes.empty());
  for (const Path& e : escapes) {
    expectValidEscape(e, p, world, config);
    EXPECT_LT(strokes(e).size(), strokes(moves.front()).size());
  }
}

TEST(EscapeManeuver, AnOpenPoseNeedsNoEscape) {
  PlanProblem p;
  p.world.bounds = {-20, -20, 20, 20};
  const CollisionWorld world(p.world, p.car);
  EscapeStats stats;
  EXPECT_TRUE(escapeManeuvers(world, p.start, {}, Clock::time_point::max(), &stats).empty());
  EXPECT_EQ(stats.move_expansions, 0);
  EXPECT_EQ(stats.stroke_expansions, 0);
}

TEST(EscapeManeuver, ACarBoxedInWithoutRoomToMoveHasNoEscapeAtOnce) {
  // 3 cm of room ahead and behind (1 cm beyond the margin): no stroke as long
  // as the minimum fits, so only the two roots are expanded.
  PlanProblem p = slotProblem({.slack_m = 0.06, .rear_gap_m = 0.03, .kerb_gap_m = 0.2});
  const CollisionWorld world(p.world, p.car);
  EscapeStats stats;
  EXPECT_TRUE(escapeManeuvers(world, p.start, {}, Clock::time_point::max(), &stats).empty());
  EXPECT_EQ(stats.stroke_expansions, 2);
}

TEST(EscapeManeuver, ACarInAClosedPocketStopsAtTheExpansionLimit) {
  // The slot closed on the road side too, half a metre from the car: room to
  // shuffle, no way out. No deadline: the expansion limit alone ends it.
  PlanProblem p = slotProblem({});
  const double half = 0.5 * p.car.width_m;
  p.world.obstacles.push_back(Obstacle{
      .kind = ObstacleKind::Wall, .id = "fence", .points = {{-8, -half - 0.6}, {11, -half - 0.6}}, .width_m = 0.2});
  const CollisionWorld world(p.world, p.car);
  const EscapeConfig config{.max_stroke_expansions = 200};
  EscapeStats stats;
  EXPECT_TRUE(escapeManeuvers(world, p.start, config, Clock::time_point::max(), &stats).empty());
  EXPECT_EQ(stats.stroke_expansions, config.max_stroke_expansions);
}

TEST(EscapeManeuver, LeavesTpcapCase7InFewerThan20Strokes) {
  // A 5.19 m slot for a 4.69 m car (issue 13): 18 strokes measured at the 2 cm
  // margin (14 at 5 mm); the 4 cm lattice search needed 36 in this frame (28
  // in the planner's, which puts the origin at the start).
  PlanProblem p = readTpcapFile(test::tpcapCase(7));
  p.start = p.goal;  // out of the goal, as the planner searches it
  const CollisionWorld world(p.world, p.car);
  const EscapeConfig config;
  const std::vector<Path> escapes = escapeManeuvers(world, p.start, config);
  ASSERT_FALSE(escapes.empty());
  for (const Path& e : escapes) {
    expectValidEscape(e, p, world, config);
    EXPECT_LT(strokes(e).size(), 20u);
  }
}

TEST(EscapeManeuver, ThreadsSharingAStrokeCountFindTheSameWayOut) {
  // Case 7's stroke search expands ~1,500 poses over 18 stroke counts; split
  // among threads, each count's children are joined in order.
  PlanProblem p = readTpcapFile(test::tpcapCase(7));
  const CollisionWorld world(p.world, p.car);
  EscapeStats one_stats, three_stats;
  EscapeConfig one, three;
  three.threads = 3;
  const std::vector<Path> a = escapeManeuvers(world, p.goal, one, Clock::time_point::max(), &one_stats);
  const std::vector<Path> b = escapeManeuvers(world, p.goal, three, Clock::time_point::max(), &three_stats);
  ASSERT_FALSE(a.empty());
  EXPECT_GT(one_stats.stroke_expansions, 100);
  EXPECT_EQ(one_stats.stroke_expansions, three_stats.stroke_expansions);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) test::expectSamePathBits(a[i], b[i], "escape " + std::to_string(i));
}

}  // namespace
}  // namespace hypark
