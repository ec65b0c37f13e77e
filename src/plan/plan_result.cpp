#include "plan/plan_result.h"

#include <algorithm>

namespace hypark {

std::string toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::Solved:
      return "solved";
    case PlanStatus::StartInCollision:
      return "start_in_collision";
    case PlanStatus::GoalInCollision:
      return "goal_in_collision";
    case PlanStatus::NoPath:
      return "no_path";
    case PlanStatus::BudgetExhausted:
      return "budget_exhausted";
  }
  return "unknown";
}

void addTiming(std::vector<PhaseTiming>& timings, const std::string& phase, double ms) {
  auto it = std::find_if(timings.begin(), timings.end(), [&](const PhaseTiming& t) { return t.phase == phase; });
  if (it == timings.end())
    timings.push_back({phase, ms});
  else
    it->ms += ms;
}

}  // namespace hypark
