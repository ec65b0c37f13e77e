#include "plan/plan_result.h"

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

}  // namespace hypark
