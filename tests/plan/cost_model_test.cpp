#include "plan/cost_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "plan/random.h"
#include "plan/trajectory.h"

namespace hypark {
namespace {

// A path of strokes with the given signed lengths (+ forward, − reverse),
// each stroke a straight line then an arc, so joints carry curvature jumps.
Path strokes(std::initializer_list<double> lengths) {
  Path p;
  Pose2 at{0, 0, 0};
  for (const double l : lengths) {
    const Gear g = l >= 0 ? Gear::Forward : Gear::Reverse;
    const double a = std::abs(l);
    p.append(Segment{.start = at, .length_m = 0.5 * a, .curvature = 0.0, .gear = g});
    p.append(Segment{.start = p.end(), .length_m = 0.5 * a, .curvature = 0.2, .gear = g});
    at = p.end();
  }
  return p;
}

CostWeights timeOnly() {
  return CostWeights{.time_per_s = 1.0,
                     .length_per_m = 0.0,
                     .cusp = 0.0,
                     .reverse_per_m = 0.0,
                     .smooth_per_inv_m = 0.0,
                     .clearance_per_m = 0.0};
}

TEST(CostModel, TimeTermIsTheDrivenDurationForStrokesThatReachTheSpeedLimit) {
  // With the default limits a stroke reaches its limit from v²/a on: 4 m forward, 1 m reverse.
  const CostWeights w = timeOnly();
  Rng rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    Path p;
    Pose2 at{0, 0, 0};
    Gear g = rng.uniform(0, 1) < 0.5 ? Gear::Forward : Gear::Reverse;
    const int n = 1 + static_cast<int>(rng.uniform(0, 6));
    for (int k = 0; k < n; ++k) {
      const double len = (g == Gear::Forward ? 4.0 : 1.0) + rng.uniform(0, 10);
      p.append(Segment{.start = at, .length_m = len, .curvature = rng.uniform(-0.2, 0.2), .gear = g});
      at = p.end();
      g = opposite(g);
    }
    EXPECT_NEAR(pathCost(p, w), maneuverDuration_s(p, w.limits), 1e-9) << "trial " << trial;
  }
}

TEST(CostModel, TimeTermBoundsShortStrokesFromAboveByAtMostVOverAEach) {
  const CostWeights w = timeOnly();
  const Path p = strokes({0.3, -0.08, 0.5, -0.2, 2.0});
  const double exact = maneuverDuration_s(p, w.limits);
  const double charged = pathCost(p, w);
  EXPECT_GT(charged, exact);
  // Per stroke at most v/a more than it takes (2 s forward, 1 s reverse).
  EXPECT_LE(charged - exact, 3 * 2.0 + 2 * 1.0);
}

TEST(CostModel, ACappedTurnIsChargedAtItsCappedSpeed) {
  // The front bumper, 3.76 m ahead of the rear axle, held to 2 m/s: in a
  // 0.3 1/m turn the rear axle may go 2/√(1 + 1.128²) = 1.327 m/s.
  CostWeights w = timeOnly();
  w.limits.tracked_point_m = 3.76;
  w.limits.tracked_speed_mps = 2.0;
  const double c = 2.0 / std::hypot(1.0, 0.3 * 3.76);
  EXPECT_NEAR(segmentCost(Segment{.length_m = 3.0, .curvature = 0.3}, w), 3.0 / c, 1e-12);
  EXPECT_NEAR(segmentCost(Segment{.length_m = 3.0, .curvature = 0.0}, w), 1.5, 1e-12);
  EXPECT_LE(costPerMetreLowerBound(w), segmentCost(Segment{.length_m = 1.0, .curvature = 0.3}, w));
  // Through it in a long stroke the time term is the duration but for
  // braking from 2 m/s to c before the turn and speeding up after it:
  // (2 − c)²/(2a·2) s each.
  Path p;
  p.append(Segment{.start = {0, 0, 0}, .length_m = 8.0, .curvature = 0.0});
  p.append(Segment{.start = p.end(), .length_m = 3.0, .curvature = 0.3});
  p.append(Segment{.start = p.end(), .length_m = 8.0, .curvature = 0.0});
  EXPECT_NEAR(maneuverDuration_s(p, w.limits) - pathCost(p, w), 2.0 * (2.0 - c) * (2.0 - c) / 4.0, 1e-9);
  // Without the cap the same path is the duration exactly, and faster.
  EXPECT_NEAR(maneuverDuration_s(p, timeOnly().limits), pathCost(p, timeOnly()), 1e-9);
  EXPECT_LT(pathCost(p, timeOnly()), pathCost(p, w));
}

TEST(CostModel, PathCostIsTheSumOfItsPiecesJointsAndEnds) {
  const CostWeights w;  // the default preset: every term on
  const Path p = strokes({3.0, -2.0, 5.0});
  const auto& segs = p.segments();
  double sum = endCost(segs.front().gear, w) + endCost(segs.back().gear, w);
  for (std::size_t i = 0; i < segs.size(); ++i) {
    sum += motionCost(Path({segs[i]}), w);
    if (i > 0) sum += jointCost(segs[i - 1], segs[i], w);
  }
  EXPECT_NEAR(pathCost(p, w), sum, 1e-12);
  // A cusp costs its weight and its standstill: braking, dwell and starting again.
  const TrajectoryLimits& l = w.limits;
  const double standstill_s =
      l.forward_speed_mps / (2 * l.accel_mps2) + l.cusp_dwell_s + l.reverse_speed_mps / (2 * l.accel_mps2);
  EXPECT_NEAR(cuspCost(Gear::Forward, Gear::Reverse, w), w.cusp + w.time_per_s * standstill_s, 1e-12);
  EXPECT_EQ(cuspCost(Gear::Reverse, Gear::Reverse, w), 0.0);
}

// A world whose clearance falls off along x (the car nears a wall), and
// counts how often it is asked.
struct CountedClearance {
  int queries{0};
  CostWorld world() {
    return CostWorld{.clearance =
                         [this](const Pose2& p) {
                           ++queries;
                           return std::max(0.0, 0.4 - 0.03 * p.x);
                         },
                     .body_radius_m = 3.0};
  }
};

TEST(CostModel, ABoundedCostIsTheCostBelowItsCapAndNothingFromTheCapOn) {
  const CostWeights w;
  const Path p = strokes({6.0, -4.0, 8.0});
  CountedClearance full;
  const double motion = motionCost(p, w, full.world());
  const double path = pathCost(p, w, full.world());
  ASSERT_GT(full.queries, 50);
  const double up = std::numeric_limits<double>::infinity();
  for (const double added : {0.0, 1.5}) {
    CountedClearance c;
    // Just above the cap it answers with the exact value, bit for bit ...
    EXPECT_EQ(motionCostBelow(p, w, c.world(), std::nextafter(motion + added, up), added), motion);
    // ... at the cap and below it nothing: the comparison a caller would make.
    EXPECT_FALSE(motionCostBelow(p, w, c.world(), motion + added, added).has_value());
  }
  EXPECT_EQ(pathCostBelow(p, w, full.world(), std::nextafter(path, up)), path);
  EXPECT_FALSE(pathCostBelow(p, w, full.world(), path).has_value());
  EXPECT_EQ(pathCostBelow(Path{}, w, full.world(), 1.0), 0.0);
}

TEST(CostModel, ABoundedCostStopsAskingForClearanceOnceTheCapIsReached) {
  const CostWeights w;
  const Path p = strokes({6.0, -4.0, 8.0});
  CountedClearance full, bounded;
  const double motion = motionCost(p, w, full.world());
  // A cap the driving terms alone nearly reach: a few close samples exceed it.
  const double driving = motionCost(p, w);
  ASSERT_LT(driving + 0.05, motion);
  EXPECT_FALSE(motionCostBelow(p, w, bounded.world(), driving + 0.05).has_value());
  EXPECT_LT(bounded.queries, full.queries / 2);
}

TEST(CostModel, TheHeuristicSlopeNeverExceedsTheCostOfAMetre) {
  for (const std::string& name : costPresetNames()) {
    const CostWeights w = costPreset(name);
    for (const Gear g : {Gear::Forward, Gear::Reverse})
      for (const double k : {0.0, 0.25})
        EXPECT_LE(costPerMetreLowerBound(w), segmentCost(Segment{.length_m = 1.0, .curvature = k, .gear = g}, w))
            << name;
  }
}

// What the presets are for (README, "The cost"): the default never buys off a
// cusp with a long reverse loop, yet still pays for a cusp with a detour a
// driver would take.
TEST(CostModel, TheDefaultPrefersOneCuspToALongReverseLoop) {
  const CostWeights w = costPreset(kDefaultCostPreset);
  const double loop = pathCost(strokes({-30.0}), w);           // 30 m all in reverse, no cusp
  const double one_cusp = pathCost(strokes({-6.0, 13.0}), w);  // out backwards, then forward
  EXPECT_LT(one_cusp, loop);
  // ...but a cusp is worth a few metres of forward driving.
  EXPECT_LT(pathCost(strokes({14.0}), w), pathCost(strokes({-2.0, 10.0}), w));
}

TEST(CostModel, TheShortestPresetIsLength) {
  const CostWeights w = costPreset("shortest");
  EXPECT_NEAR(pathCost(strokes({-3.0, 5.0}), w), 8.0 + w.cusp, 1e-12);
}

TEST(CostModel, BadWeightsAreRefusedNamingTheFlag) {
  auto message = [](const CostWeights& w) {
    try {
      validate(w);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CostWeights w;
  w.cusp = -1.0;
  EXPECT_NE(message(w).find("w-cusp"), std::string::npos) << message(w);
  w = CostWeights{};
  w.time_per_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(w).find("w-time"), std::string::npos) << message(w);
  w = CostWeights{};
  w.time_per_s = 0.0;
  w.length_per_m = 0.0;
  EXPECT_NE(message(w).find("both 0"), std::string::npos) << message(w);
  w = CostWeights{};
  w.limits.reverse_speed_mps = 0.0;
  EXPECT_NE(message(w).find("reverse speed"), std::string::npos) << message(w);
  for (const std::string& name : costPresetNames()) EXPECT_EQ(message(costPreset(name)), "") << name;
}

}  // namespace
}  // namespace hypark
