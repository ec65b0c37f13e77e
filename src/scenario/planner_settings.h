#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "plan/planner_config.h"

namespace hypark {

/// The planner flags of `hypark plan` and `hypark run` (and a scenario's
/// `planner` block); unset values keep the planner's defaults. Every field is
/// described once, in planner_setting_fields.h: add a field there too.
struct PlannerSettings {
  std::optional<int> k;
  std::optional<std::string> objective;
  std::optional<double> time_budget_ms;
  std::optional<int> threads;
  std::optional<double> w_length, w_cusp, w_reverse, w_smooth, w_clearance, safe_distance_m;
  std::optional<double> w_time;
  std::optional<double> min_stroke_m;
  std::optional<double> w_live_lane;
};

/// The settings of `base` with every one that `top` sets taken from `top`:
/// how a scenario file's `planner` block (base) and the command-line flags
/// (top) combine. The objective's preset comes after both, in hybridConfigFrom.
PlannerSettings mergedPlannerSettings(const PlannerSettings& base, const PlannerSettings& top);

/// The planner configuration these settings ask for: the objective's preset
/// weights with the given ones on top; `limits` is the speed model of the
/// cost's time term (how the ego will drive). Throws std::invalid_argument
/// (from validate(CostWeights)) for unusable weights or a negative stroke.
HybridConfig hybridConfigFrom(const PlannerSettings& settings, std::uint64_t seed, const TrajectoryLimits& limits = {});

}  // namespace hypark
