#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "plan/cost_model.h"
#include "plan/planner_config.h"
#include "scenario/planner_settings.h"

namespace hypark {

/// What values a planner setting accepts.
struct PlannerSettingRange {
  enum class Kind {
    NonNegative,  ///< a finite number >= 0
    Positive,     ///< a finite number > 0
    WholeRange,   ///< a whole number in min..max
    CostPreset,   ///< the name of a cost preset (costPresets())
  };
  Kind kind{Kind::NonNegative};
  int min{0}, max{0};  ///< WholeRange only
};

/// What is wrong with `value` for `range`, "" when nothing: the text after the
/// field's name, e.g. "must be in 1..64, got 0" or "inf is not finite".
std::string settingDefect(const PlannerSettingRange& range, int value);
std::string settingDefect(const PlannerSettingRange& range, double value);
std::string settingDefect(const PlannerSettingRange& range, const std::string& value);

/// One field of PlannerSettings, described once: its name in a scenario's
/// `planner` block (and in proto message PlannerSettings, the same name), its
/// command-line flag, what it accepts and where it goes in the planner's
/// configuration.
template <typename T>
struct PlannerSettingField {
  std::string_view name;
  std::string_view flag;  ///< with its dashes
  std::optional<T> PlannerSettings::*member;
  std::string help;  ///< the flag's help text
  PlannerSettingRange range;
  void (*apply)(HybridConfig&, const T&);
};

/// Calls `visit(field)` for every field of PlannerSettings, in the order the
/// flags are listed in --help. This is the one list of the settings: the
/// flags, the merge of file and flags, the batch's child arguments, the
/// scenario check and the proto conversion all go through it, so a new
/// setting is one line here plus its proto field. `objective` comes before
/// the weights: applying it picks the preset that the weights then override.
template <typename Visit>
void forEachPlannerSetting(Visit&& visit) {
  using Range = PlannerSettingRange;
  using K = Range::Kind;
  using S = PlannerSettings;
  visit(PlannerSettingField<double>{
      "time_budget_ms",
      "--budget-ms",
      &S::time_budget_ms,
      "wall-clock safety stop of a plan in milliseconds (default 30000); what the planner tries is "
      "counted in work, so the plan does not depend on the machine's load",
      {K::Positive},
      [](HybridConfig& c, const double& v) { c.cprm.time_budget_ms = v; }});
  visit(PlannerSettingField<int>{"k",
                                 "--k",
                                 &S::k,
                                 "number of C-PRM paths to hybridize, 1 = plain C-PRM (default 6)",
                                 {K::WholeRange, 1, 64},
                                 [](HybridConfig& c, const int& v) { c.k = v; }});
  visit(PlannerSettingField<int>{"threads",
                                 "--threads",
                                 &S::threads,
                                 "worker threads for the k C-PRM runs; the plan does not depend on it (default 2)",
                                 {K::WholeRange, 1, 64},
                                 [](HybridConfig& c, const int& v) { c.threads = v; }});
  visit(
      PlannerSettingField<std::string>{"objective",
                                       "--objective",
                                       &S::objective,
                                       "cost preset: " + costPresetNameList(" (default)"),
                                       {K::CostPreset},
                                       [](HybridConfig& c, const std::string& v) { c.cprm.weights = costPreset(v); }});
  visit(PlannerSettingField<double>{"w_time",
                                    "--w-time",
                                    &S::w_time,
                                    "cost per second the maneuver takes (the cost's unit)",
                                    {K::NonNegative},
                                    [](HybridConfig& c, const double& v) { c.cprm.weights.time_per_s = v; }});
  visit(PlannerSettingField<double>{"w_length",
                                    "--w-length",
                                    &S::w_length,
                                    "cost per metre driven",
                                    {K::NonNegative},
                                    [](HybridConfig& c, const double& v) { c.cprm.weights.length_per_m = v; }});
  visit(PlannerSettingField<double>{"w_cusp",
                                    "--w-cusp",
                                    &S::w_cusp,
                                    "cost per reverse motion (gear change), on top of its standstill time",
                                    {K::NonNegative},
                                    [](HybridConfig& c, const double& v) { c.cprm.weights.cusp = v; }});
  visit(PlannerSettingField<double>{"w_reverse",
                                    "--w-reverse",
                                    &S::w_reverse,
                                    "extra cost per metre driven in reverse",
                                    {K::NonNegative},
                                    [](HybridConfig& c, const double& v) { c.cprm.weights.reverse_per_m = v; }});
  visit(PlannerSettingField<double>{"w_smooth",
                                    "--w-smooth",
                                    &S::w_smooth,
                                    "cost per 1/m of curvature jump",
                                    {K::NonNegative},
                                    [](HybridConfig& c, const double& v) { c.cprm.weights.smooth_per_inv_m = v; }});
  visit(PlannerSettingField<double>{"w_clearance",
                                    "--w-clearance",
                                    &S::w_clearance,
                                    "cost per metre driven closer than the safe distance",
                                    {K::NonNegative},
                                    [](HybridConfig& c, const double& v) { c.cprm.weights.clearance_per_m = v; }});
  visit(PlannerSettingField<double>{"safe_distance_m",
                                    "--safe-distance",
                                    &S::safe_distance_m,
                                    "safe distance to obstacles in metres",
                                    {K::NonNegative},
                                    [](HybridConfig& c, const double& v) { c.cprm.weights.safe_distance_m = v; }});
  visit(PlannerSettingField<double>{
      "w_live_lane",
      "--w-live-lane",
      &S::w_live_lane,
      "cost per metre driven with the car over a lane other vehicles use, more the deeper it reaches in "
      "(hypark run: the lanes near the ego but its own; 0: no such term)",
      {K::NonNegative},
      [](HybridConfig& c, const double& v) { c.cprm.weights.live_lane_per_m = v; }});
  visit(PlannerSettingField<double>{"min_stroke_m",
                                    "--min-stroke-m",
                                    &S::min_stroke_m,
                                    "shortest stroke (run in one gear) a plan may have, in metres (default 0: any)",
                                    {K::NonNegative},
                                    [](HybridConfig& c, const double& v) { c.cprm.min_stroke_m = v; }});
}

}  // namespace hypark
