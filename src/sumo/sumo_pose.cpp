#include "sumo/sumo_pose.h"

#include <cmath>
#include <numbers>

namespace hypark {

namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
}

double mathHeadingFromNavigation(double angle_deg) { return normalizeAngle((90.0 - angle_deg) / kDegPerRad); }

double navigationFromMathHeading(double theta_rad) {
  double a = std::fmod(90.0 - theta_rad * kDegPerRad, 360.0);
  if (a < 0.0) a += 360.0;
  return a;
}

Pose2 rearAxleFromSumo(const SumoPose& front, const CarModel& car) {
  const double theta = mathHeadingFromNavigation(front.angle_deg);
  const double back = car.wheelbase_m + car.front_overhang_m;
  return {front.x - back * std::cos(theta), front.y - back * std::sin(theta), theta};
}

SumoPose sumoFromRearAxle(const Pose2& rear_axle, const CarModel& car) {
  const double ahead = car.wheelbase_m + car.front_overhang_m;
  return {rear_axle.x + ahead * std::cos(rear_axle.theta), rear_axle.y + ahead * std::sin(rear_axle.theta),
          navigationFromMathHeading(rear_axle.theta)};
}

}  // namespace hypark
