// The cost's live-lane term: what a metre over a lane that traffic uses
// costs, exactly, on straight drives beside and into a lane; that it is 0
// without lanes, adds up over segments, grows with the depth, and that
// skipping the samples a lane's gap proves outside changes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "collision/collision_world.h"
#include "plan/cost_model.h"

namespace hypark {
namespace {

// A lane north of y = 0 (3.2 m wide, centred on y = 1.6), long enough that
// its ends play no part.
const std::vector<LaneStrip> kLanes{LaneStrip{"north", {{-100.0, 1.6}, {100.0, 1.6}}, 1.6}};

LaneReachFn reachOf(const CarModel& car) {
  return [car](const Pose2& p) {
    const std::array<Point2, 4> f = car.footprint(p);
    return deepestReach(kLanes, f);
  };
}

// Driving east `length_m` with the car's left side `depth_m` into the lane.
Segment alongTheLane(const CarModel& car, double depth_m, double length_m) {
  return Segment{.start = {0.0, depth_m - 0.5 * car.width_m, 0.0}, .length_m = length_m};
}

TEST(LiveLaneCost, AMetreOverTheLaneCostsItsWeightMoreTheDeeperItReaches) {
  const CarModel car;
  const CostWeights w;
  for (const double depth : {0.1, 0.5, 1.0}) {
    // Constant depth: the midpoint rule is exact.
    EXPECT_NEAR(liveLanePenalty(alongTheLane(car, depth, 3.0), w, reachOf(car)),
                w.live_lane_per_m * 3.0 * (1.0 + depth / kLiveLaneDepthScale_m), 1e-12)
        << depth;
  }
  // Beside the lane (its left side 1 cm short of the edge), nothing.
  EXPECT_EQ(liveLanePenalty(alongTheLane(car, -0.01, 3.0), w, reachOf(car)), 0.0);
}

TEST(LiveLaneCost, HalfAMetreInForAFewMetresCostsMoreThanAnExtraCusp) {
  const CarModel car;
  const CostWeights w = costPreset(kDefaultCostPreset);
  const double in_lane = liveLanePenalty(alongTheLane(car, 0.5, 3.0), w, reachOf(car));
  EXPECT_GT(in_lane, 1.5 * cuspCost(Gear::Forward, Gear::Reverse, w));
  // Grazing it for a metre costs about a second.
  EXPECT_LT(liveLanePenalty(alongTheLane(car, 0.05, 1.0), w, reachOf(car)), 1.5);
}

TEST(LiveLaneCost, ZeroWithoutLanesOrWeight) {
  const CarModel car;
  const CostWeights w;
  const Segment s = alongTheLane(car, 0.5, 3.0);
  EXPECT_EQ(liveLanePenalty(s, w, {}), 0.0);
  CostWeights off = w;
  off.live_lane_per_m = 0.0;
  EXPECT_EQ(liveLanePenalty(s, off, reachOf(car)), 0.0);
  // The cost world of a problem without live lanes has no live-lane measure.
  const CollisionWorld world(WorldSpec{.obstacles = {}, .bounds = {-50, -50, 50, 50}}, car);
  EXPECT_FALSE(costWorld(world, w).live_lanes);
  EXPECT_FALSE(costWorld(world, off, kLanes).live_lanes);
  ASSERT_TRUE(costWorld(world, w, kLanes).live_lanes);
  const Path p({s});
  EXPECT_EQ(motionCost(p, w, costWorld(world, w)),
            motionCost(p, w, CostWorld{.clearance = costWorld(world, w).clearance}));
  EXPECT_NEAR(motionCost(p, w, costWorld(world, w, kLanes)) - motionCost(p, w, costWorld(world, w)),
              liveLanePenalty(s, w, reachOf(car)), 1e-12);
}

TEST(LiveLaneCost, AddsUpOverSegments) {
  const CarModel car;
  const CostWeights w;
  const CostWorld lanes{.live_lanes = reachOf(car)};
  // Out of the lane, into it on an arc, along it, and back out in reverse.
  Path p;
  p.append(Segment{.start = {0.0, -1.6, 0.0}, .length_m = 2.0});
  p.append(Segment{.start = p.end(), .length_m = 3.0, .curvature = 0.15});
  p.append(Segment{.start = p.end(), .length_m = 2.5});
  p.append(Segment{.start = p.end(), .length_m = 4.0, .curvature = 0.1, .gear = Gear::Reverse});
  double sum = 0.0;
  for (const Segment& s : p.segments()) sum += liveLanePenalty(s, w, lanes.live_lanes);
  EXPECT_GT(sum, 0.0);
  EXPECT_NEAR(motionCost(p, w, lanes) - motionCost(p, w), sum, 1e-12);
  EXPECT_NEAR(pathCost(p, w, lanes) - pathCost(p, w), sum, 1e-12);
  // A segment cut where its samples' intervals meet: the same samples, the same penalty.
  const Segment whole = alongTheLane(car, 0.3, 3.0);
  const Segment first{.start = whole.start, .length_m = 1.5};
  const Segment second{.start = first.end(), .length_m = 1.5};
  EXPECT_NEAR(liveLanePenalty(whole, w, lanes.live_lanes),
              liveLanePenalty(first, w, lanes.live_lanes) + liveLanePenalty(second, w, lanes.live_lanes), 1e-12);
}

TEST(LiveLaneCost, GrowsWithTheDepth) {
  const CarModel car;
  const CostWeights w;
  double before = 0.0;
  for (const double depth : {0.05, 0.2, 0.4, 0.8, 1.6}) {
    const double c = liveLanePenalty(alongTheLane(car, depth, 2.0), w, reachOf(car));
    EXPECT_GT(c, before) << depth;
    before = c;
  }
}

TEST(LiveLaneCost, SkippingSamplesTheGapProvesOutsideChangesNothing) {
  const CarModel car;
  const CostWeights w;
  const double body = car.maxCornerRadius_m();
  // From 6 m south of the lane, a wide arc that noses into it and out again.
  for (const double kappa : {0.0, 0.1, -0.2, 0.3}) {
    const Segment s{.start = {0.0, -7.0, 1.2}, .length_m = 14.0, .curvature = kappa};
    EXPECT_EQ(liveLanePenalty(s, w, reachOf(car), 0.1, body), liveLanePenalty(s, w, reachOf(car), 0.1, -1.0)) << kappa;
  }
}

TEST(LiveLaneCost, ANegativeWeightIsRefusedNamingTheFlag) {
  CostWeights w;
  w.live_lane_per_m = -1.0;
  try {
    validate(w);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "cost weight w-live-lane must be a finite number >= 0, got -1");
  }
}

}  // namespace
}  // namespace hypark
