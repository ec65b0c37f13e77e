#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/path.h"
#include "ompl_bench/bench_rows.h"
#include "ompl_bench/best_paths.h"
#include "plan/plan_problem.h"

namespace hypark::bench {

/// A planner column of the report: the id used in the CSV and a label.
struct PlannerLabel {
  std::string id;
  std::string label;
};

/// Which planners the four targets of the benchmark compare.
struct TargetPlanners {
  std::string hybrid{"hypark_hybrid_fr"};
  std::string hybrid_shortest{"hypark_hybrid_short"};
  std::string rrt_connect{"ompl_rrtc_simplify"};
  std::string rrt_star_equal_time{"ompl_rrtstar_eqtime"};
  std::string reference{"ompl_bitstar_10s"};
  std::vector<std::string> ompl{"ompl_rrtc_simplify", "ompl_rrtstar_eqtime", "ompl_rrtc6_ph", "ompl_bitstar_10s"};
};

/// A table cell: `v` with `decimals` decimals (core's fixedNumber), "—" when
/// there is no value (not finite: nothing solved).
std::string tableNumber(double v, int decimals);

/// The report's markdown: `preamble` (machine, versions, command), the
/// targets per problem with how many problems meet each, and the full table
/// of every planner on every problem.
std::string markdownReport(const std::vector<PlannerSummary>& summaries, const std::vector<PlannerLabel>& planners,
                           const TargetPlanners& targets, const std::string& preamble);

/// SVG dot plot per problem and planner: median with the interquartile range
/// of `metric` ("length_ratio": length / Reeds–Shepp bound, or "cusps") over
/// the successful runs.
std::string metricPlotSvg(const std::vector<RunRow>& rows, const std::vector<PlannerLabel>& planners,
                          const std::string& metric);

/// One SVG for a problem: a panel per planner with its shortest successful
/// path drawn by gear, its length and cusps in the panel's title.
std::string problemPictureSvg(const PlanProblem& problem, const std::vector<PlannerLabel>& planners,
                              const std::map<std::string, BestPath>& best);

}  // namespace hypark::bench
