#include "ompl_bench/ompl_planners.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathHybridization.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <memory>
#include <vector>

#include "ompl_bench/ompl_car_space.h"

namespace hypark::bench {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

ob::ProblemDefinitionPtr problemDefinition(const OmplCarSpace& space, const PlanProblem& problem) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(space.spaceInformation());
  pdef->setStartAndGoalStates(space.state(problem.start), space.state(problem.goal));
  return pdef;
}

// One RRTConnect query; the exact solution (RRTConnect joins its two trees
// exactly, so it never returns an approximate one that reaches the goal).
std::shared_ptr<og::PathGeometric> rrtConnect(const OmplCarSpace& space, const PlanProblem& problem,
                                              const ob::PlannerTerminationCondition& ptc, std::string& status) {
  og::RRTConnect planner(space.spaceInformation());
  auto pdef = problemDefinition(space, problem);
  planner.setProblemDefinition(pdef);
  planner.setup();
  const ob::PlannerStatus result = planner.solve(ptc);
  status = result.asString();
  if (result != ob::PlannerStatus::EXACT_SOLUTION) return nullptr;
  return std::make_shared<og::PathGeometric>(*pdef->getSolutionPath()->as<og::PathGeometric>());
}

// An asymptotically optimal planner run until `ptc`, minimising length with
// no "good enough" threshold, so it uses its whole budget.
template <class Planner>
std::shared_ptr<og::PathGeometric> optimise(const OmplCarSpace& space, const PlanProblem& problem,
                                            const ob::PlannerTerminationCondition& ptc, std::string& status) {
  Planner planner(space.spaceInformation());
  auto pdef = problemDefinition(space, problem);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(space.spaceInformation());
  objective->setCostThreshold(ob::Cost(0.0));
  pdef->setOptimizationObjective(objective);
  planner.setProblemDefinition(pdef);
  planner.setup();
  status = planner.solve(ptc).asString();
  if (!pdef->hasExactSolution()) return nullptr;
  return std::make_shared<og::PathGeometric>(*pdef->getSolutionPath()->as<og::PathGeometric>());
}

}  // namespace

PlannerRun runOmplPlanner(const PlanProblem& problem, OmplPlanner which, double budget_ms, std::uint32_t seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed);
  PlannerRun run;
  const auto t0 = Clock::now();
  OmplCarSpace space(problem);
  const auto deadline = ob::timedPlannerTerminationCondition(budget_ms / 1000.0);
  std::shared_ptr<og::PathGeometric> path;
  std::string status;  // OMPL's PlannerStatus of the (last) solve
  switch (which) {
    case OmplPlanner::RrtConnectSimplified:
      path = rrtConnect(space, problem, deadline, status);
      if (path) og::PathSimplifier(space.spaceInformation()).simplifyMax(*path);
      break;
    case OmplPlanner::RrtStar:
      path = optimise<og::RRTstar>(space, problem, deadline, status);
      break;
    case OmplPlanner::BitStar:
      path = optimise<og::BITstar>(space, problem, deadline, status);
      break;
    case OmplPlanner::RrtConnectHybridized: {
      og::PathHybridization hybridization(space.spaceInformation());
      og::PathSimplifier simplifier(space.spaceInformation());
      int inputs = 0;
      // The six runs share one budget, as hypark's k runs share its one.
      for (int i = 0; i < 6 && !deadline(); ++i) {
        auto input = rrtConnect(space, problem, deadline, status);
        if (!input) continue;
        simplifier.simplifyMax(*input);
        hybridization.recordPath(input, true);
        ++inputs;
      }
      if (inputs > 0) {
        hybridization.computeHybridPath();
        path = std::make_shared<og::PathGeometric>(*hybridization.getHybridPath());
      }
      run.note = std::to_string(inputs) + "/6 inputs";
      break;
    }
  }
  run.wall_ms = msSince(t0);
  if (path) {
    run.path = space.toPath(*path);
    run.solved = true;
  } else if (run.note.empty()) {
    run.note = "OMPL: " + status + " (budget " + std::to_string(static_cast<int>(budget_ms)) + " ms)";
  }
  return run;
}

}  // namespace hypark::bench
