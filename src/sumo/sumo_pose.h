#pragma once

#include "core/car_model.h"
#include "core/pose2.h"
#include "scenario/sumo_pose.h"

namespace hypark {

/// Navigation degrees (0 = north, clockwise) to a math heading in radians
/// (counter-clockwise from +x, in (-π, π]): θ = 90° − angle.
double mathHeadingFromNavigation(double angle_deg);
/// The inverse, in [0, 360).
double navigationFromMathHeading(double theta_rad);

/// SUMO's front-bumper pose to the planner's rear-axle pose: the axle lies
/// wheelbase + front overhang behind the bumper along the heading.
Pose2 rearAxleFromSumo(const SumoPose& front, const CarModel& car);
/// The planner's rear-axle pose to SUMO's front-bumper pose.
SumoPose sumoFromRearAxle(const Pose2& rear_axle, const CarModel& car);

}  // namespace hypark
