#include "core/car_model.h"

#include <numbers>
#include <stdexcept>

namespace hypark {

double CarModel::maxCornerRadius_m() const {
  const double ahead = wheelbase_m + front_overhang_m;
  return std::hypot(std::max(ahead, rear_overhang_m), 0.5 * width_m);
}

std::array<Point2, 4> CarModel::footprint(const Pose2& pose) const {
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  const double back = -rear_overhang_m;
  const double front = wheelbase_m + front_overhang_m;
  const double half = 0.5 * width_m;
  auto at = [&](double lx, double ly) { return Point2{pose.x + c * lx - s * ly, pose.y + s * lx + c * ly}; };
  return {at(back, -half), at(front, -half), at(front, half), at(back, half)};
}

void CarModel::validate() const {
  auto positive = [](const char* name, double v) {
    if (!std::isfinite(v) || v <= 0.0)
      throw std::invalid_argument(std::string("vehicle.") + name + " must be a finite number > 0, got " +
                                  std::to_string(v));
  };
  positive("wheelbase_m", wheelbase_m);
  positive("width_m", width_m);
  if (!std::isfinite(front_overhang_m) || front_overhang_m < 0.0)
    throw std::invalid_argument("vehicle.front_overhang_m must be a finite number >= 0, got " +
                                std::to_string(front_overhang_m));
  if (!std::isfinite(rear_overhang_m) || rear_overhang_m < 0.0)
    throw std::invalid_argument("vehicle.rear_overhang_m must be a finite number >= 0, got " +
                                std::to_string(rear_overhang_m));
  if (!std::isfinite(max_steer_rad) || max_steer_rad <= 0.0 || max_steer_rad >= 0.5 * std::numbers::pi)
    throw std::invalid_argument("vehicle.max_steer_rad must lie in (0, pi/2), got " + std::to_string(max_steer_rad));
  // Each value can be fine on its own and still leave no usable turning
  // radius: a huge wheelbase over a tiny steering angle overflows, a tiny one
  // underflows to 0 or to a subnormal whose curvature 1/r is infinite. The
  // local planners refuse such a radius.
  const double radius = minTurningRadius_m();
  if (!std::isfinite(radius) || radius <= 0.0 || !std::isfinite(maxCurvature()) || !std::isfinite(1.0 / radius))
    throw std::invalid_argument("vehicle: the minimum turning radius wheelbase_m / tan(max_steer_rad) = " +
                                std::to_string(radius) + " m is not a finite number > 0 with a finite curvature");
}

}  // namespace hypark
