#include "collision/timed_conflict.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/car_model.h"
#include "support/footprint_box.h"

namespace hypark {
namespace {

using test::box;

// A 4.5 m car in the lane y = 3.2, heading +x, its front at x.
MovingVehicle carInLane(const std::string& id, double front_x, double speed) {
  return {id, box(front_x - 2.25, 3.2, 2.25, 0.9), speed, 0.0};
}

// The ego standing with its nose reaching into that lane (y up to 2.6) for
// [from, to] seconds, off it (y up to 1.0) before and after.
std::vector<TimedFootprint> egoIntruding(double from_s, double to_s, double horizon_s) {
  std::vector<TimedFootprint> out;
  for (double t = 0; t <= horizon_s + 1e-9; t += 0.25)
    out.push_back({t, t >= from_s && t <= to_s ? box(0, 1.6, 2.4, 1.0) : box(0, 0, 2.4, 1.0)});
  return out;
}

TEST(TravelInterval, GrowsWithTheHorizonAndStaysAhead) {
  const MovingVehicle v = carInLane("v", 0, 10.0);
  const PredictionMargins m;
  const auto [lo0, hi0] = travelInterval(v, 0.0, m);
  EXPECT_DOUBLE_EQ(lo0, 0.0);
  EXPECT_DOUBLE_EQ(hi0, m.along_base_m);
  const auto [lo2, hi2] = travelInterval(v, 2.0, m);
  const auto [lo4, hi4] = travelInterval(v, 4.0, m);
  EXPECT_NEAR(0.5 * (lo2 + hi2), 20.0, 1e-9);
  EXPECT_GT(hi4 - lo4, hi2 - lo2);
  EXPECT_NEAR(hi2 - lo2, 2 * (m.along_base_m + m.speed_share * 10 * 2 + 0.5 * m.accel_mps2 * 4), 1e-9);
  MovingVehicle follower = v;
  follower.max_travel_m = 3.0;  // stops behind the ego
  EXPECT_DOUBLE_EQ(travelInterval(follower, 4.0, m).second, 3.0);
}

TEST(FirstTimedConflict, ACarThatPassesBeforeTheEgoSwingsOutIsNoConflict) {
  // 40 m before the ego, at 14 m/s: past it (rear beyond x = 2.4) after ~3.5 s.
  const MovingVehicle v = carInLane("v", -40, 14.0);
  EXPECT_FALSE(firstTimedConflict(egoIntruding(6.0, 8.0, 10.0), {v}, {}));
  // The same car meets the nose when the ego swings out at 2.5-4 s.
  const std::optional<TimedConflict> c = firstTimedConflict(egoIntruding(2.5, 4.0, 10.0), {v}, {});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->id, "v");
  EXPECT_GE(c->t_s, 2.5);
  // Time-blind, the old check calls both a conflict.
  std::vector<Footprint> places;
  for (const TimedFootprint& f : egoIntruding(6.0, 8.0, 10.0)) places.push_back(f.footprint);
  EXPECT_TRUE(firstConflict(places, {v}, 5.0, 0.25, 0.5));
}

TEST(FirstTimedConflict, ACarThatArrivesAfterTheEgoIsBackIsNoConflict) {
  const MovingVehicle late = carInLane("late", -120, 14.0);  // reaches x = 0 after ~8.6 s
  EXPECT_FALSE(firstTimedConflict(egoIntruding(1.0, 3.0, 12.0), {late}, {}));
  EXPECT_TRUE(firstTimedConflict(egoIntruding(7.5, 9.5, 12.0), {late}, {}));
}

TEST(FirstTimedConflict, TheMarginsGrowWithTheHorizon) {
  // Arriving about a second after the ego is back in: clear with tight
  // margins, a conflict when its speed 5 s ahead may be 20 % off.
  const MovingVehicle v = carInLane("v", -65, 10.0);
  PredictionMargins tight;
  tight.speed_share = 0.0;
  tight.accel_mps2 = 0.0;
  EXPECT_FALSE(firstTimedConflict(egoIntruding(1.0, 5.0, 10.0), {v}, tight));
  PredictionMargins loose = tight;
  loose.speed_share = 0.2;
  EXPECT_TRUE(firstTimedConflict(egoIntruding(1.0, 5.0, 10.0), {v}, loose));
}

TEST(FirstTimedConflict, FollowsTheRouteRoundABend) {
  // Driving +x, then the route turns north at x = 0: it never reaches the
  // ego standing at x = 10 on the straight line, but meets one north of the bend.
  MovingVehicle v{"v", box(-22.25, 0, 2.25, 0.9), 8.0, 0.0};
  v.route = {Point2{-20, 0}, {0, 0}, {0, 60}};
  std::vector<TimedFootprint> east, north;
  for (double t = 0; t <= 8.0; t += 0.25) {
    east.push_back({t, box(10, 0, 2.4, 1.0)});
    north.push_back({t, box(0, 20, 1.0, 2.4)});
  }
  EXPECT_FALSE(firstTimedConflict(east, {v}, {}));
  EXPECT_TRUE(firstTimedConflict(north, {v}, {}));
  v.route.clear();  // straight on along its heading
  EXPECT_TRUE(firstTimedConflict(east, {v}, {}));
}

TEST(FirstTimedConflict, NamesTheEarliestOfSeveral) {
  const std::vector<TimedFootprint> ego = egoIntruding(0.0, 10.0, 10.0);
  const std::optional<TimedConflict> c =
      firstTimedConflict(ego, {carInLane("far", -100, 14.0), carInLane("near", -20, 14.0)}, {});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->id, "near");
}

// Another car hypark drives crosses the ego's way on its own timed plan:
// where it will be decides, not a prediction along a lane. The ego there at
// the same time conflicts; there well after it has gone does not; a standing
// one blocks only by its footprint, whenever.
TEST(FirstTimedConflict, AHyparkCarIsWhereItsPlanPutsIt) {
  PredictionMargins m;
  MovingVehicle other{"other", box(-10, 5, 2.25, 0.9), 0.0, 0.0};
  for (double t = 0; t <= 8.0 + 1e-9; t += 0.25) other.planned.push_back({t, box(-10 + 2.5 * t, 5, 2.25, 0.9)});
  // The other passes x = 0 at t = 4 s.
  const std::vector<TimedFootprint> ego_now{{4.0, box(0, 5, 2.25, 0.9)}};
  const std::vector<TimedFootprint> ego_later{{7.5, box(0, 5, 2.25, 0.9)}};
  ASSERT_TRUE(firstTimedConflict(ego_now, {other}, m));
  EXPECT_EQ(firstTimedConflict(ego_now, {other}, m)->id, "other");
  EXPECT_FALSE(firstTimedConflict(ego_later, {other}, m));
  // Standing: beside it with 0.2 m to spare is free, on it is not.
  MovingVehicle standing{"standing", box(0, 0, 2.25, 0.9), 0.0, 0.0};
  standing.planned = {{0.0, standing.footprint}};
  EXPECT_FALSE(firstTimedConflict({{3.0, box(0, 2.0, 2.25, 0.9)}}, {standing}, m));
  EXPECT_TRUE(firstTimedConflict({{3.0, box(1.0, 0.5, 2.25, 0.9)}}, {standing}, m));
}

}  // namespace
}  // namespace hypark
