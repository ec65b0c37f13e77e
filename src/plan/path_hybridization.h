#pragma once

#include <vector>

#include "collision/collision_world.h"
#include "core/path.h"
#include "plan/cost_model.h"
#include "plan/plan_clock.h"
#include "plan/planner_config.h"

namespace hypark {

/// What hybridization produced.
struct HybridizationOutcome {
  Path path;
  double cost{0.0};
  int best_input{-1};  ///< index of the cheapest input path
  double best_input_cost{0.0};
  int states{0};  ///< H-graph vertices
  int edges{0};   ///< H-graph edges (input pieces and crossovers)
  int crossovers_checked{0};
  int crossovers_rejected{0};
  int lazy_iterations{0};
  double graph_ms{0.0};
  double search_ms{0.0};
  double check_ms{0.0};
};

/// Path hybridization (Raveh, Enosh & Halperin, T-RO 2011; applied to C-PRM
/// by Berger et al., RSS 2010 workshop) made gear-aware for car paths.
///
/// The H-graph holds the states of all input paths (every joint, plus states
/// every `state_spacing_m` along long segments so paths can cross over
/// mid-segment; the common start and goal are one vertex each). Its edges are
/// the input paths' own pieces, directed the way they were driven, and new
/// directed crossovers between nearby states (of other paths, or far apart
/// along the same path) through the local planner: line–arc–line in each
/// gear, Reeds–Shepp where both fail. Crossovers are collision-checked lazily:
/// only those on the cheapest route are checked, failures are dropped and the
/// search repeats.
///
/// The search state is the last edge driven, which fixes the last gear (the
/// gear-expanded graph of DESIGN.md) and also the last curvature, so every
/// term of the cost — including the cusp and the curvature jump between two
/// edges — is charged exactly and the route's cost is pathCost() of the
/// result. An undirected graph (OMPL's PathHybridization) would be wrong
/// twice: it lets the search drive an input piece backwards in the same gear,
/// which no car can, and it has no last gear to charge a cusp to.
///
/// The inputs themselves are routes of the graph, so the result never costs
/// more than the cheapest input. `cost` is what the cost's world terms
/// measure (costWorld(world, weights, ...)).
HybridizationOutcome hybridize(const std::vector<Path>& inputs, const CollisionWorld& world, const CostWeights& weights,
                               const CostWorld& cost, const HybridConfig& config, Deadline deadline);

}  // namespace hypark
