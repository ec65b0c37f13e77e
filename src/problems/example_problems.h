#pragma once

#include <string>
#include <vector>

#include "plan/plan_problem.h"

namespace hypark {

/// Names of the built-in example problems (`hypark plan --example NAME`).
const std::vector<std::string>& exampleNames();

/// A built-in example: "reverse-in" and "forward-in" (a perpendicular lot,
/// into the free space between two parked cars), "parallel" (a roadside slot
/// between two parked cars, against the kerb). Throws std::invalid_argument
/// naming the value for an unknown name.
PlanProblem exampleProblem(const std::string& name);

}  // namespace hypark
