#include "sumo/replay_compare.h"

#include <cmath>
#include <numbers>

#include "core/number_format.h"

namespace hypark {

namespace {

std::string differs(const std::string& field, double logged, double replayed) {
  return field + ": the log has " + shortestNumber(logged) + ", the replay " + shortestNumber(replayed);
}

}  // namespace

std::optional<std::string> numberDifference(const std::string& field, double logged, double replayed,
                                            double tolerance) {
  // A NaN on either side is a difference, not a pass.
  if (std::abs(logged - replayed) <= tolerance) return std::nullopt;
  return differs(field, logged, replayed);
}

std::optional<std::string> poseDifference(const std::string& field, const Pose2& logged, const Pose2& replayed,
                                          const ReplayTolerance& tolerance) {
  if (auto d = numberDifference(field + ".x", logged.x, replayed.x, tolerance.position_m)) return d;
  if (auto d = numberDifference(field + ".y", logged.y, replayed.y, tolerance.position_m)) return d;
  if (!(std::abs(std::remainder(logged.theta - replayed.theta, 2 * std::numbers::pi)) <= tolerance.angle_rad))
    return differs(field + ".theta", logged.theta, replayed.theta);
  return std::nullopt;
}

std::optional<std::string> poseDifference(const std::string& field, const SumoPose& logged, const SumoPose& replayed,
                                          const ReplayTolerance& tolerance) {
  if (auto d = numberDifference(field + ".x", logged.x, replayed.x, tolerance.position_m)) return d;
  if (auto d = numberDifference(field + ".y", logged.y, replayed.y, tolerance.position_m)) return d;
  const double tolerance_deg = tolerance.angle_rad * 180.0 / std::numbers::pi;
  if (!(std::abs(std::remainder(logged.angle_deg - replayed.angle_deg, 360.0)) <= tolerance_deg))
    return differs(field + ".angle_deg", logged.angle_deg, replayed.angle_deg);
  return std::nullopt;
}

}  // namespace hypark
