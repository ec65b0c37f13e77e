#include "cli/planner_flags.h"

#include "plan/cost_model.h"

namespace hypark {

void addPlannerFlags(CLI::App* cmd, PlannerSettings& s) {
  cmd->add_option("--budget-ms", s.time_budget_ms,
                  "wall-clock safety stop of a plan in milliseconds (default 30000); what the planner tries is "
                  "counted in work, so the plan does not depend on the machine's load")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--k", s.k, "number of C-PRM paths to hybridize, 1 = plain C-PRM (default 6)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--threads", s.threads, "worker threads for the k C-PRM runs; the plan does not depend on it (default 2)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--objective", s.objective, "cost preset: shortest, fewest-reversals (default), smooth, safe")
      ->check(CLI::IsMember(costPresetNames()));
  cmd->add_option("--w-time", s.w_time, "cost per second the maneuver takes (the cost's unit)");
  cmd->add_option("--w-length", s.w_length, "cost per metre driven");
  cmd->add_option("--w-cusp", s.w_cusp, "cost per reverse motion (gear change), on top of its standstill time");
  cmd->add_option("--w-reverse", s.w_reverse, "extra cost per metre driven in reverse");
  cmd->add_option("--w-smooth", s.w_smooth, "cost per 1/m of curvature jump");
  cmd->add_option("--w-clearance", s.w_clearance, "cost per metre driven closer than the safe distance");
  cmd->add_option("--safe-distance", s.safe_distance_m, "safe distance to obstacles in metres");
  cmd->add_option("--min-stroke-m", s.min_stroke_m,
                  "shortest stroke (run in one gear) a plan may have, in metres (default 0: any)");
}

}  // namespace hypark
