#pragma once

#include <CLI/CLI.hpp>

#include "scenario/planner_settings.h"

namespace hypark {

/// The planner flags shared by `hypark plan` and `hypark run`: --budget-ms,
/// --k, --threads, --objective and the cost weights. Unset flags stay unset,
/// so a scenario file's values (or the planner's defaults) apply.
void addPlannerFlags(CLI::App* command, PlannerSettings& settings);

}  // namespace hypark
