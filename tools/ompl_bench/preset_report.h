#pragma once

#include <string>
#include <vector>

#include "ompl_bench/bench_report.h"
#include "ompl_bench/bench_rows.h"

namespace hypark::bench {

/// The planners that are hypark's hybrid with each cost preset, the default first.
struct PresetPlanners {
  std::string default_preset{"hypark_hybrid_fr"};
  std::string shortest{"hypark_hybrid_short"};
  std::vector<std::string> all{"hypark_hybrid_fr", "hypark_hybrid_short", "hypark_hybrid_smooth", "hypark_hybrid_safe"};
};

/// The markdown section on the cost presets (issue 13's targets): per problem,
/// each preset's medians (length, cusps, reverse, duration), and whether the
/// default meets, seed by seed against `shortest`, length ≤ 1.25 ×, cusps ≤
/// and reverse ≤ max(8 m, 1.5 ×); whether its median duration is within 10 %
/// of the lowest median duration of any preset; and whether `shortest`'s
/// median length is at most the best length any other planner found there.
std::string presetReport(const std::vector<RunRow>& rows, const std::vector<PlannerLabel>& planners,
                         const PresetPlanners& presets = {});

/// One problem's trade-off picture: every successful run of every preset as
/// a dot at (length, duration), its colour the preset, its size the cusps.
std::string tradeoffSvg(const std::vector<RunRow>& rows, const std::string& problem,
                        const std::vector<PlannerLabel>& planners, const PresetPlanners& presets = {});

}  // namespace hypark::bench
