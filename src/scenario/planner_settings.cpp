#include "scenario/planner_settings.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hypark {

HybridConfig hybridConfigFrom(const PlannerSettings& s, std::uint64_t seed, const TrajectoryLimits& limits) {
  HybridConfig cfg;
  cfg.cprm.seed = seed;
  if (s.k) cfg.k = *s.k;
  if (s.threads) cfg.threads = *s.threads;
  if (s.time_budget_ms) cfg.cprm.time_budget_ms = *s.time_budget_ms;
  CostWeights& w = cfg.cprm.weights;
  w = costPreset(s.objective.value_or(std::string(kDefaultCostPreset)));
  w.limits = limits;
  if (s.w_time) w.time_per_s = *s.w_time;
  if (s.w_length) w.length_per_m = *s.w_length;
  if (s.w_cusp) w.cusp = *s.w_cusp;
  if (s.w_reverse) w.reverse_per_m = *s.w_reverse;
  if (s.w_smooth) w.smooth_per_inv_m = *s.w_smooth;
  if (s.w_clearance) w.clearance_per_m = *s.w_clearance;
  if (s.safe_distance_m) w.safe_distance_m = *s.safe_distance_m;
  validate(w);
  if (s.min_stroke_m) {
    if (!std::isfinite(*s.min_stroke_m) || *s.min_stroke_m < 0.0)
    {
      std::ostringstream o;
      o << "min-stroke-m must be a finite number >= 0, got " << *s.min_stroke_m;
      throw std::invalid_argument(o.str());
    }
    cfg.cprm.min_stroke_m = *s.min_stroke_m;
  }
  return cfg;
}

}  // namespace hypark
