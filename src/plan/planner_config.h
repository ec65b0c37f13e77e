#pragma once

#include <cstdint>

#include "plan/cost_model.h"

namespace hypark {

/// Parameters of one C-PRM query (Song & Amato 2001). In-class values are the
/// defaults; readers of config files and flags only override.
struct CprmConfig {
  std::uint64_t seed{1};
  /// Wall-clock safety stop. What the planner tries is counted in work (the
  /// budgets below), so the same inputs and seed give the same plan on an
  /// idle and on a loaded machine; this only ends a query that would run far
  /// too long, and says so (status budget_exhausted, "wall-clock safety stop").
  double time_budget_ms{30000.0};
  /// Control-roadmap positions sampled per 100 m² of free area (see ControlRoadmap).
  double control_nodes_per_100m2{50.0};
  /// Cap on the first roadmap's positions; each further roadmap doubles it.
  int max_control_nodes{1200};
  /// Most roadmaps built, each twice as dense as the last, while none holds a route.
  int roadmap_rounds{6};
  /// Share of a roadmap's samples aimed at narrow passages (see
  /// ControlRoadmap: Gaussian sampling and the bridge test), which uniform
  /// sampling rarely hits. 0 for the first roadmap: uniform samples find most
  /// routes.
  double narrow_passage_share{0.0};
  /// narrow_passage_share of every further roadmap, built because the one
  /// before held no route: the search needs the narrow passages then.
  double grown_narrow_passage_share{0.5};
  /// Work budget of a run: a further roadmap is built only while the
  /// directed motions of all roadmaps built so far are fewer than this.
  int roadmap_motion_budget{800000};
  /// Work budget of one roadmap's query: lazy search rounds.
  int max_lazy_iterations{2000};
  /// Work budget of one roadmap's query: search vertices expanded by its
  /// searches and cost-to-go passes together (about 2 million a second
  /// here). In a big lot among standing cars each search can expand a large
  /// part of a dense roadmap, and 2,000 of them outlast the wall-clock safety
  /// stop, which would then decide the plan (a whole-lot run did not replay
  /// for that): this ends such a query by its work, the same on any machine.
  /// The benchmarks' queries need at most ~120,000.
  long max_search_expansions{4'000'000};
  /// When a roadmap's query finds no route (after the escapes and fans),
  /// this many rounds of bridge poses between the part of the roadmap the
  /// start reaches and the part that reaches the goal (componentBridgePoses:
  /// a passage the curves miss), each of up to component_bridge_poses
  /// poses with straight strokes through them, before a denser roadmap is
  /// built. 0 in logs from before them: none.
  int component_bridge_rounds{3};
  int component_bridge_poses{16};
  /// Control edges join positions closer than this; line–arc–line needs long
  /// edges (R = min(r1, r2)/tan(|Δ|/2) ≥ R_min), so this is several turning radii.
  double connect_radius_m{9.0};
  int max_neighbours{18};
  /// Start and goal connect to roadmap states within this distance.
  double start_goal_radius_m{12.0};
  int start_goal_candidates{40};
  /// Footprint grown by this on every side during collision checks; the
  /// sampling step along segments is bounded by it (see CollisionWorld).
  double collision_margin_m{0.02};
  /// When nothing is found with collision_margin_m, one more attempt with
  /// this margin (0 = none): for slots barely longer than the car.
  double tight_margin_m{0.005};
  /// A start or goal with less clearance than this is tight: its escape
  /// maneuvers are searched at once rather than only when the roadmap fails.
  double tight_clearance_m{0.5};
  /// Most moves of the escape search out of a tight start or goal.
  int escape_depth{24};
  /// Query diversity on a shared roadmap: each edge's cost in the search is
  /// scaled by 1 + noise · u, u uniform in [0, 1) drawn per edge from
  /// `query_seed`, so runs that share one roadmap find different routes
  /// (0: the plain cheapest route). Reported costs are never scaled.
  double query_cost_noise{0.0};
  std::uint64_t query_seed{0};
  /// Strokes (runs in one gear) shorter than this are not driven (0: any);
  /// a plan that cannot avoid one is refused, saying so.
  double min_stroke_m{0.0};
  CostWeights weights;
};

/// Parameters of hybridization over k C-PRM runs (Raveh, Enosh & Halperin 2011).
struct HybridConfig {
  /// C-PRM runs whose paths are merged; 1 is plain C-PRM.
  int k{6};
  /// Worker threads for the k runs; the result does not depend on it.
  int threads{2};
  /// Input paths are cut into states at most this far apart, so that paths
  /// can cross over in the middle of a long segment.
  double state_spacing_m{1.0};
  /// States of different paths closer than this get crossover edges.
  double crossover_radius_m{10.0};
  /// Crossovers tried from a state to each other path (nearest first).
  int crossovers_per_path{3};
  /// Hybridization rounds: each adds the last hybrid to the inputs.
  int hybrid_rounds{1};
  /// true: the k runs query one roadmap (built once), each but run 0 with
  /// edge-cost noise run_cost_noise (CprmConfig::query_cost_noise). Off by
  /// default: measured on TPCAP 1-10 and the large lots (3 seeds), the
  /// hybrid of k roadmaps of their own (Berger et al.) cost 2-6 % less on a
  /// third of the problems, the shared one saving a third of the time.
  bool shared_roadmap{false};
  double run_cost_noise{0.5};
  CprmConfig cprm;
};

}  // namespace hypark
