#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/path.h"
#include "core/path_metrics.h"

namespace hypark {

/// How a planning query ended. Planning outcomes are values, not exceptions.
enum class PlanStatus {
  Solved,
  StartInCollision,
  GoalInCollision,
  NoPath,           ///< the roadmap holds no collision-free connection
  BudgetExhausted,  ///< the time budget ran out before a path was found
};

std::string toString(PlanStatus s);

/// Sizes of the roadmaps a C-PRM query used (for logs and benchmarks).
struct RoadmapStats {
  int control_nodes{0};
  int control_edges{0};
  int nodes{0};  ///< approximate-roadmap states
  int edges{0};  ///< directed line–arc–line edges (both gears)
  int lazy_iterations{0};
  long search_expansions{0};  ///< MotionGraph::SearchWork of the query's searches
  int edges_checked{0};
  int edges_rejected{0};
  /// Roadmaps built (of run 0 when hybridizing): more than one when the first
  /// held no route and the roadmap grew (CprmConfig::roadmap_rounds).
  int roadmaps{0};
};

/// Sizes and work of the hybridization graph (H-graph).
struct HybridStats {
  int states{0};
  int edges{0};
  int crossovers_checked{0};
  int crossovers_rejected{0};
  int lazy_iterations{0};
};

/// What the shortcut pass after hybridization did.
struct ShortcutStats {
  double cost_before{0.0};  ///< the hybrid's cost
  int improvements{0};      ///< shortcuts taken (0: the hybrid was kept)
  int candidates{0};
  int checks{0};
};

/// Wall time of one planning phase.
struct PhaseTiming {
  std::string phase;
  double ms{0.0};
};

/// Adds `ms` to the phase's entry in `timings` (appending it when new).
void addTiming(std::vector<PhaseTiming>& timings, const std::string& phase, double ms);

/// The result of a planning query: status, path and everything measured.
struct PlanResult {
  PlanStatus status{PlanStatus::NoPath};
  std::string reason;
  Path path;
  PathMetrics metrics;
  double cost{0.0};
  double plan_ms{0.0};
  double collision_margin_m{0.0};  ///< the margin the path was checked with
  std::vector<PhaseTiming> timings;
  RoadmapStats roadmap;
  /// Hybridization inputs (empty for plain C-PRM).
  std::vector<Path> input_paths;
  std::vector<PathMetrics> input_metrics;
  std::vector<double> input_costs;
  HybridStats hybrid;      ///< k > 1 only
  ShortcutStats shortcut;  ///< k > 1 only

  bool solved() const { return status == PlanStatus::Solved; }
};

}  // namespace hypark
