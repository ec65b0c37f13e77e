#include "core/car_model.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/path_metrics.h"

namespace hypark {
namespace {

TEST(CarModel, TpcapCarTurningRadius) {
  const CarModel car;
  EXPECT_NEAR(car.minTurningRadius_m(), 2.8 / std::tan(0.75), 1e-12);
  EXPECT_NEAR(car.minTurningRadius_m(), 3.006, 1e-3);
  EXPECT_NEAR(car.maxCurvature() * car.minTurningRadius_m(), 1.0, 1e-12);
  EXPECT_NEAR(car.length_m(), 4.689, 1e-12);
}

TEST(CarModel, FootprintCornersAtARotatedPose) {
  const CarModel car;
  const auto fp = car.footprint({10, 20, std::numbers::pi / 2});
  // Heading +y: the rear-right corner is behind the axle and to the +x side.
  EXPECT_NEAR(fp[0].x, 10 + 0.971, 1e-12);
  EXPECT_NEAR(fp[0].y, 20 - 0.929, 1e-12);
  EXPECT_NEAR(fp[2].x, 10 - 0.971, 1e-12);
  EXPECT_NEAR(fp[2].y, 20 + 3.76, 1e-12);
}

TEST(CarModel, ValidateNamesTheField) {
  CarModel car;
  car.max_steer_rad = 0.0;
  try {
    car.validate();
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_steer_rad"), std::string::npos);
  }
  car = CarModel{};
  car.max_steer_rad = std::numbers::pi / 2;
  EXPECT_THROW(car.validate(), std::invalid_argument);
  car = CarModel{};
  car.width_m = -1;
  EXPECT_THROW(car.validate(), std::invalid_argument);
  car = CarModel{};
  car.wheelbase_m = std::nan("");
  EXPECT_THROW(car.validate(), std::invalid_argument);
  EXPECT_NO_THROW(CarModel{}.validate());
}

TEST(CarModel, ValidateRefusesATurningRadiusThatOverflowsOrUnderflows) {
  // Every field is in range, yet wheelbase / tan(steer) is inf, or a subnormal
  // whose curvature 1/r is inf (found by the local-planner fuzz target).
  CarModel car;
  car.wheelbase_m = 1e308;
  car.max_steer_rad = 1e-10;
  EXPECT_THROW(car.validate(), std::invalid_argument);
  car = CarModel{};
  car.wheelbase_m = 1e-310;
  EXPECT_THROW(car.validate(), std::invalid_argument);
}

TEST(PathMetrics, CountsCuspsReverseLengthAndCurvatureJumps) {
  Path p;
  p.append(Segment{.start = {0, 0, 0}, .length_m = 2.0, .curvature = 0.0, .gear = Gear::Forward});
  p.append(Segment{.start = p.end(), .length_m = 1.5, .curvature = 0.3, .gear = Gear::Forward});
  p.append(Segment{.start = p.end(), .length_m = 1.0, .curvature = -0.2, .gear = Gear::Reverse});
  p.append(Segment{.start = p.end(), .length_m = 0.5, .curvature = 0.0, .gear = Gear::Forward});
  const PathMetrics m = computeMetrics(
      p, [](const Pose2& q) { return 1.0 + q.x; }, 0.01);
  EXPECT_DOUBLE_EQ(m.length_m, 5.0);
  EXPECT_EQ(m.cusps, 2);
  EXPECT_DOUBLE_EQ(m.reverse_length_m, 1.0);
  EXPECT_DOUBLE_EQ(m.max_abs_curvature, 0.3);
  EXPECT_NEAR(m.smoothness, 0.3 + 0.5 + 0.2, 1e-12);
  EXPECT_NEAR(m.min_clearance_m, 1.0, 1e-12);  // the smallest x along the path is the start
}

}  // namespace
}  // namespace hypark
