// Plans hypark's built-in reverse-in example with the installed planner, as
// `hypark plan --example reverse-in` does, and prints the path's length.
#include <hypark/plan/cost_model.h>
#include <hypark/plan/maneuver_planner.h>
#include <hypark/problems/example_problems.h>

#include <iomanip>
#include <iostream>

int main() {
  const hypark::PlanProblem problem = hypark::exampleProblem("reverse-in");
  hypark::HybridConfig config;  // k = 6 C-PRM runs, hybridized
  config.cprm.seed = 1;
  config.cprm.weights = hypark::costPreset(hypark::kDefaultCostPreset);  // the command line's default
  const hypark::PlanResult result = hypark::planManeuver(problem, config);
  if (!result.solved()) {
    std::cout << problem.name << ": " << hypark::toString(result.status) << " (" << result.reason << ")\n";
    return 2;
  }
  std::cout << problem.name << ": solved, length " << std::setprecision(17) << result.metrics.length_m << " m, "
            << result.metrics.cusps << " cusps\n";
  return 0;
}
