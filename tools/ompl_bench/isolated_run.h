#pragma once

#include <functional>

#include "ompl_bench/planner_run.h"

namespace hypark::bench {

/// Runs `run` in a forked child process and returns what it returned. Each
/// OMPL run needs its own process: OMPL's seed is process-wide and takes
/// effect only before the first random number, so this is what makes the
/// same seed give the same OMPL path. A child that crashes, or outlives
/// `timeout_s` (it is then killed), gives an unsolved run whose note says so.
PlannerRun runIsolated(const std::function<PlannerRun()>& run, double timeout_s);

}  // namespace hypark::bench
