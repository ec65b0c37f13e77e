#pragma once

#include <string>

#include "plan/plan_problem.h"
#include "plan/plan_result.h"

namespace hypark {

/// Options of the maneuver picture.
struct SvgOptions {
  double pixels_per_m{24.0};
  double footprint_spacing_m{1.0};  ///< a car outline every this many metres
  std::string title;
};

/// An SVG picture of a planned maneuver: bounds, obstacles, start and goal
/// footprints, the hybridization inputs thin in distinct colours, the path
/// thick and coloured by gear (forward blue, reverse orange), car outlines
/// along it, cusps marked, and a legend with the metrics.
std::string renderManeuverSvg(const PlanProblem& problem, const PlanResult& result, const SvgOptions& options = {});

}  // namespace hypark
