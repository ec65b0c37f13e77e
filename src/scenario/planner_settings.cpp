#include "scenario/planner_settings.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "scenario/planner_setting_fields.h"

namespace hypark {

PlannerSettings mergedPlannerSettings(const PlannerSettings& base, const PlannerSettings& top) {
  PlannerSettings merged = base;
  forEachPlannerSetting([&](const auto& field) {
    if (top.*field.member) merged.*field.member = top.*field.member;
  });
  return merged;
}

HybridConfig hybridConfigFrom(const PlannerSettings& s, std::uint64_t seed, const TrajectoryLimits& limits) {
  HybridConfig cfg;
  cfg.cprm.seed = seed;
  cfg.cprm.weights = costPreset(kDefaultCostPreset);
  forEachPlannerSetting([&](const auto& field) {
    if (const auto& value = s.*field.member) field.apply(cfg, *value);
  });
  CostWeights& w = cfg.cprm.weights;
  w.limits = limits;
  validate(w);
  if (s.min_stroke_m) {
    if (!std::isfinite(*s.min_stroke_m) || *s.min_stroke_m < 0.0) {
      std::ostringstream o;
      o << "min-stroke-m must be a finite number >= 0, got " << *s.min_stroke_m;
      throw std::invalid_argument(o.str());
    }
  }
  return cfg;
}

}  // namespace hypark
