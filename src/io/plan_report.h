#pragma once

#include <string>

#include "plan/plan_result.h"
#include "plan/planner_config.h"

namespace hypark {

/// How a plan is reported, the same from the command line and from Python.

/// The one JSON encoding of a plan: the line `hypark plan --json` prints and
/// what the Python module's Plan.json holds. One object: status and reason,
/// the path's metrics, the cost, seed and k, for k > 1 the hybridization's
/// inputs and work, the phase timings and the roadmap's sizes. A clearance
/// that was never measured (no path) is null.
std::string planJsonLine(const PlanResult& result, const HybridConfig& config);

/// The line `hypark plan` prints without --json: "NAME: solved, length L m,
/// C cusps, T ms", or "NAME: STATUS (REASON)" for a plan that failed (the
/// message of the Python module's NotSolvedError).
std::string planSummaryLine(const std::string& problem_name, const PlanResult& result);

}  // namespace hypark
