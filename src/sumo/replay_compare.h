#pragma once

#include <optional>
#include <string>

#include "core/pose2.h"
#include "scenario/sumo_pose.h"

namespace hypark {

/// How closely a replay must follow its log.
struct ReplayTolerance {
  double position_m{1e-6};
  double angle_rad{1e-6};
};

/// The first coordinate in which a logged pose and the replay's value of it
/// differ beyond the tolerance, as "FIELD.x: the log has A, the replay B"
/// (`field` names the pose, e.g. "reported"); nullopt when they agree.
/// Angles are compared modulo a full turn.
std::optional<std::string> poseDifference(const std::string& field, const Pose2& logged, const Pose2& replayed,
                                          const ReplayTolerance& tolerance);
/// The same for SUMO's front-bumper pose (x, y, angle_deg).
std::optional<std::string> poseDifference(const std::string& field, const SumoPose& logged, const SumoPose& replayed,
                                          const ReplayTolerance& tolerance);
/// A number of the outcome: "FIELD: the log has A, the replay B" when
/// |logged - replayed| > tolerance.
std::optional<std::string> numberDifference(const std::string& field, double logged, double replayed, double tolerance);

}  // namespace hypark
