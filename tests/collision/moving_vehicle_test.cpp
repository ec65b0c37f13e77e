#include "collision/moving_vehicle.h"

#include <gtest/gtest.h>

#include "core/car_model.h"
#include "support/footprint_box.h"

namespace hypark {
namespace {

using test::box;

TEST(FootprintOverlap, SeparatedBoxesTouchOnlyWithinTheMargin) {
  const Footprint a = box(0, 0, 1, 1), b = box(3, 0, 1, 1);  // 1 m apart
  EXPECT_FALSE(footprintsOverlap(a, b));
  EXPECT_FALSE(footprintsOverlap(a, b, 0.9));
  EXPECT_TRUE(footprintsOverlap(a, b, 1.1));
  EXPECT_TRUE(footprintsOverlap(a, box(1.5, 0.5, 1, 1)));
}

TEST(FootprintOverlap, RotatedRectanglesUseTheirOwnAxes) {
  const CarModel car;
  // Two cars side by side, both turned 45°: their bounding boxes overlap, they do not.
  const Footprint a = car.footprint({0, 0, 0.785398}), b = car.footprint({1.6, -1.6, 0.785398});
  EXPECT_FALSE(footprintsOverlap(a, b));
  EXPECT_TRUE(footprintsOverlap(a, car.footprint({0.5, 0.5, 0.0})));
}

MovingVehicle carAt(double x, double vx) {
  // Heading +x: corners 0 -> 1 point along the motion, as vehicleFootprint gives them.
  return {"other", box(x, 0, 2.25, 0.9), vx, 0.0};
}

TEST(FirstConflict, AnApproachingCarConflictsWithinItsReach) {
  const std::vector<Footprint> ego{box(0, 0, 2.4, 1.0)};
  const MovingVehicle v = carAt(-20, 5.0);  // its front 17.75 m behind the ego's rear... at 5 m/s
  EXPECT_EQ(firstConflict(ego, {v}, 5.0, 0.25, 0.0), std::optional<std::string>("other"));
  EXPECT_EQ(firstConflict(ego, {v}, 2.0, 0.25, 0.0), std::nullopt);
  MovingVehicle following = v;
  following.max_travel_m = 5.0;  // a driver that follows the ego stops behind it
  EXPECT_EQ(firstConflict(ego, {following}, 5.0, 0.25, 0.0), std::nullopt);
}

TEST(FirstConflict, AStandingCarThatMaySpeedUpIsPredictedToMove) {
  const std::vector<Footprint> ego{box(0, 0, 2.4, 1.0)};
  MovingVehicle v = carAt(-15, 0.0);
  EXPECT_EQ(firstConflict(ego, {v}, 3.0, 0.25, 0.0), std::nullopt);  // standing, no acceleration: stays
  v.accel_mps2 = 2.6;
  v.max_speed_mps = 13.9;
  EXPECT_NEAR(v.travel_m(3.0), 0.5 * 2.6 * 9.0, 1e-12);
  EXPECT_EQ(firstConflict(ego, {v}, 3.0, 0.25, 0.0), std::optional<std::string>("other"));
  EXPECT_NEAR(v.travel_m(10.0), 13.9 * 10.0 - 13.9 * 13.9 / (2 * 2.6), 1e-9);  // capped at its speed
}

TEST(FirstConflict, AVehicleDrivingAwayIsNoConflict) {
  const std::vector<Footprint> ego{box(0, 0, 2.4, 1.0)};
  EXPECT_EQ(firstConflict(ego, {carAt(8, 5.0)}, 5.0, 0.25, 0.5), std::nullopt);
}

}  // namespace
}  // namespace hypark
