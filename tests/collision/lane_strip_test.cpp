// LaneStrip: how deep a footprint reaches into a lane, measured across it,
// on hand-made cases with exact answers (straight lanes, a joint along a
// straight line, the outer side of a bend), and how far away it is when apart.
#include "collision/lane_strip.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace hypark {
namespace {

// The westbound lane of sumo_scenarios/street_parallel: 3.2 m wide, centred
// on y = 1.6, driven from x = 100 to x = 0; its near edge (seen from the
// eastbound lane) is y = 0.
LaneStrip westbound() { return LaneStrip{"westbound_0", {{100.0, 1.6}, {0.0, 1.6}}, 1.6}; }

std::array<Point2, 4> shiftedBy(std::array<Point2, 4> f, double dx, double dy) {
  for (Point2& p : f) p = {p.x + dx, p.y + dy};
  return f;
}

// The car's footprint at `theta`, moved so that its highest corner is at `top_y`.
std::array<Point2, 4> carWithTopAt(const CarModel& car, double x, double theta, double top_y) {
  const std::array<Point2, 4> f = car.footprint({x, 0.0, theta});
  double top = -1e300;
  for (const Point2& p : f) top = std::max(top, p.y);
  return shiftedBy(f, 0.0, top_y - top);
}

TEST(LaneStrip, ACornerPokingInReachesAsFarAsItIsPastTheEdge) {
  const CarModel car;
  // The ego's nose turned 40° at a cusp: its front-left corner 0.56 m into the lane.
  const auto f = carWithTopAt(car, 50.0, 0.7, 0.56);
  const LaneReach r = laneReach(westbound(), f);
  EXPECT_NEAR(r.depth_m, 0.56, 1e-12);
  EXPECT_EQ(r.gap_m, 0.0);
}

TEST(LaneStrip, ACarLyingInTheLaneReachesItsWidthAcross) {
  const CarModel car;
  EXPECT_NEAR(laneIntrusion_m(westbound(), car.footprint({50.0, 1.6, M_PI})), car.width_m, 1e-12);
  // Turned 0.1 rad, still wholly in the lane: its extent across it.
  const double theta = 0.1, offset = car.centerOffset_m();
  const auto f = car.footprint({50.0 - offset * std::cos(theta), 1.6 - offset * std::sin(theta), theta});
  EXPECT_NEAR(laneIntrusion_m(westbound(), f), car.length_m() * std::sin(theta) + car.width_m * std::cos(theta), 1e-12);
}

TEST(LaneStrip, ACarAcrossTheLaneReachesTheLaneWidth) {
  const CarModel car;
  // Heading north from y = -0.5: the body spans y = -1.429 .. 3.26, past both edges.
  EXPECT_NEAR(laneIntrusion_m(westbound(), car.footprint({50.0, -0.5, M_PI / 2})), 3.2, 1e-12);
}

TEST(LaneStrip, ACarApartReachesNothingAndIsItsGapAway) {
  const CarModel car;
  // In the parking strip of street_parallel (y = -4.4): its left side is at -3.429.
  const LaneReach r = laneReach(westbound(), car.footprint({50.0, -4.4, 0.0}));
  EXPECT_EQ(r.depth_m, 0.0);
  EXPECT_NEAR(r.gap_m, 4.4 - 0.5 * car.width_m, 1e-12);
  // Beyond the lane's end (x = 100), 2 m past it: the gap is along the lane.
  EXPECT_NEAR(laneReach(westbound(), car.footprint({102.0 + car.rear_overhang_m, 1.6, 0.0})).gap_m, 2.0, 1e-12);
  // Touching the edge is not being over the lane.
  const LaneReach touch = laneReach(westbound(), carWithTopAt(car, 50.0, 0.0, 0.0));
  EXPECT_EQ(touch.depth_m, 0.0);
  EXPECT_EQ(touch.gap_m, 0.0);
}

TEST(LaneStrip, AJointAlongAStraightLineChangesNothing) {
  const CarModel car;
  LaneStrip split = westbound();
  split.centreline = {{100.0, 1.6}, {50.0, 1.6}, {50.0, 1.6}, {0.0, 1.6}};  // with a repeated point
  // Turned 0.2 rad and centred on the joint: its highest corner lies on one
  // piece, its lowest on the other.
  const double theta = 0.2, offset = car.centerOffset_m();
  const auto f = car.footprint({50.0 - offset * std::cos(theta), 1.6 - offset * std::sin(theta), theta});
  const double across = car.length_m() * std::sin(theta) + car.width_m * std::cos(theta);
  EXPECT_NEAR(laneIntrusion_m(split, f), across, 1e-12);
  EXPECT_NEAR(laneIntrusion_m(westbound(), f), across, 1e-12);
}

TEST(LaneStrip, TheOuterSideOfABendIsCoveredUpToTheMitre) {
  // A 45° left bend at (10, 0): on its right (outer) side, between the two
  // pieces' square ends, lies a wedge that neither piece's rectangle holds.
  const double hw = 1.5, bend = M_PI / 4;
  const LaneStrip lane{"bend", {{0.0, 0.0}, {10.0, 0.0}, {10.0 + 10.0 * std::cos(bend), 10.0 * std::sin(bend)}}, hw};
  // The mitre line points out of the bend halfway between the two right
  // normals; a point s along it lies s·cos(22.5°) from both pieces' lines.
  const Point2 out{std::sin(bend / 2), -std::cos(bend / 2)};
  const double s = (hw - 0.3) / std::cos(bend / 2);
  // A triangle whose tip pokes 0.3 m into the lane there, symmetric about the mitre line.
  const Point2 tip{10.0 + s * out.x, s * out.y};
  const Point2 base{10.0 + (s + 3.0) * out.x, (s + 3.0) * out.y};
  const std::vector<Point2> triangle{tip, {base.x + out.y, base.y - out.x}, {base.x - out.y, base.y + out.x}};
  EXPECT_NEAR(laneIntrusion_m(lane, triangle), 0.3, 1e-12);
  // The tip is past the first piece's end and before the second's start.
  EXPECT_GT(tip.x, 10.0);
  EXPECT_LT((tip.x - 10.0) * std::cos(bend) + tip.y * std::sin(bend), 0.0);
}

TEST(LaneStrip, TheDeepestOfSeveralLanesAndTheNearestGap) {
  const CarModel car;
  const LaneStrip far_lane{"far", {{0.0, 4.8}, {100.0, 4.8}}, 1.6};  // y = 3.2 .. 6.4
  const std::vector<LaneStrip> lanes{westbound(), far_lane};
  // Heading north, front edge at y = 4.0: 0.8 m into the far lane, across the near one.
  const LaneReach across =
      deepestReach(lanes, car.footprint({50.0, 4.0 - car.wheelbase_m - car.front_overhang_m, M_PI / 2}));
  EXPECT_NEAR(across.depth_m, 3.2, 1e-12);
  EXPECT_NEAR(laneIntrusion_m(far_lane, car.footprint({50.0, 4.0 - car.wheelbase_m - car.front_overhang_m, M_PI / 2})),
              0.8, 1e-12);
  const LaneReach apart = deepestReach(lanes, car.footprint({50.0, -4.4, 0.0}));
  EXPECT_EQ(apart.depth_m, 0.0);
  EXPECT_NEAR(apart.gap_m, 4.4 - 0.5 * car.width_m, 1e-12);
  EXPECT_EQ(deepestReach({}, car.footprint({0, 0, 0})).gap_m, std::numeric_limits<double>::infinity());
}

TEST(LaneStrip, FarFromTheOriginTheSameAnswer) {
  const CarModel car;
  const double big = 1e9;
  LaneStrip lane = westbound();
  for (Point2& p : lane.centreline) p = {p.x + big, p.y + big};
  const auto f = shiftedBy(carWithTopAt(car, 50.0, 0.7, 0.56), big, big);
  EXPECT_NEAR(laneIntrusion_m(lane, f), 0.56, 1e-6);
}

TEST(LaneStrip, AlongAPathTheDeepestSample) {
  const CarModel car;
  // Straight north from y = -8 for 6 m: the front bumper ends 1.76 m past the edge.
  const Path path({Segment{.start = {50.0, -8.0, M_PI / 2}, .length_m = 6.0}});
  const double front_end = -8.0 + 6.0 + car.wheelbase_m + car.front_overhang_m;
  EXPECT_NEAR(deepestIntrusionAlong_m({westbound()}, car, path), front_end, 1e-12);
  EXPECT_EQ(deepestIntrusionAlong_m({}, car, path), 0.0);
  EXPECT_EQ(
      deepestIntrusionAlong_m({westbound()}, car, Path({Segment{.start = {50.0, -8.0, M_PI / 2}, .length_m = 4.0}})),
      0.0);
}

TEST(LaneStrip, ValidateNamesTheLaneAndTheDefect) {
  auto message = [](const LaneStrip& lane) {
    try {
      validate(lane);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message(westbound()), "");
  EXPECT_EQ(message(LaneStrip{"a", {{0, 0}, {1, 0}}, 0.0}),
            "lane \"a\": half_width_m must be a finite number > 0, got 0");
  EXPECT_EQ(message(LaneStrip{"b", {{0, 0}, {NAN, 0}}, 1.0}), "lane \"b\": centreline point 1 is not finite");
  EXPECT_EQ(message(LaneStrip{"c", {{2, 3}, {2, 3}}, 1.0}),
            "lane \"c\": the centreline needs at least 2 distinct points, got 1");
}

}  // namespace
}  // namespace hypark
