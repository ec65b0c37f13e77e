#pragma once

#include <string>
#include <vector>

#include "plan/plan_problem.h"

namespace hypark::bench {

/// A benchmark problem and where it comes from.
struct BenchProblem {
  std::string family;  ///< "tpcap", "scenario" or "generated"
  PlanProblem problem;
};

/// Every TPCAP case in `dir` (CaseN.csv, in the order of N; problem names
/// "CaseN"). Throws InputError naming the folder when it holds none.
std::vector<BenchProblem> tpcapProblems(const std::string& dir);

/// The static snapshot of a SUMO scenario: the scenario is run through
/// libsumo exactly as `hypark run` runs it, and its first planning query
/// (car, start, goal and the obstacles as extracted at take-over) is the
/// problem. `name` names it. Throws std::runtime_error when the scenario
/// does not reach a planning query.
BenchProblem scenarioSnapshot(const std::string& scenario_path, const std::string& name);

/// The snapshots of every scenario shipped in `scenarios_dir`
/// (sumo_scenarios/: each folder's scenario.pbtxt, and its other .pbtxt
/// variants, named FOLDER or FOLDER/VARIANT).
std::vector<BenchProblem> shippedScenarioSnapshots(const std::string& scenarios_dir);

/// Generated lots of rising difficulty (occupancy up, aisle and spaces
/// narrower; perpendicular, angled and parallel), written to `work_dir` by
/// the lot generator and snapshot like the shipped scenarios.
std::vector<BenchProblem> generatedLotSnapshots(const std::string& work_dir);

}  // namespace hypark::bench
