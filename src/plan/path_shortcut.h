#pragma once

#include "collision/collision_world.h"
#include "core/path.h"
#include "plan/cost_model.h"
#include "plan/plan_clock.h"

namespace hypark {

/// Limits of the shortcut pass; in-class values are the defaults.
struct ShortcutConfig {
  /// The path is cut into states at most this far apart; a shortcut joins two of them.
  double state_spacing_m{0.75};
  /// Work limit: local connections whose cost is compared (each is a
  /// line–arc–line or Reeds–Shepp curve, no collision check).
  int max_candidates{20000};
  /// Work limit: connections probed against the world (those that would
  /// lower the cost; pose probes first, the full check if they pass).
  /// Counted before the probes' verdict, so a pose that touches an obstacle
  /// to within a rounding error cannot move where the budget ends.
  int max_probed{4000};
  /// Strokes shorter than this are never created (CprmConfig::min_stroke_m).
  double min_stroke_m{0.0};
};

/// What the shortcut pass did.
struct ShortcutOutcome {
  Path path;
  double cost{0.0};
  int improvements{0};  ///< shortcuts taken (0: the input was kept)
  int candidates{0};    ///< connections costed
  int probed{0};        ///< connections probed (pose probes)
  int checks{0};        ///< connections that passed the probes and were checked in full
};

/// Local improvement of a finished path under the one cost: replace the
/// stretch between two of its states by a direct local connection
/// (line–arc–line in either gear, or the Reeds–Shepp curves whose cost is
/// lowest) when that lowers pathCost() and is collision-free, and repeat
/// until a sweep over all pairs finds nothing or a work limit is reached.
/// Pairs are tried in a fixed order (the farthest jump from the earliest
/// state first), so the result depends on the inputs only. The result never
/// costs more than `path`: a shortcut is taken only when it is cheaper.
///
/// `cost` is what the cost's world terms measure, as in pathCost() ({}: none).
ShortcutOutcome shortcutPath(const Path& path, const CollisionWorld& world, const CostWeights& weights,
                             const CostWorld& cost, const ShortcutConfig& config, Deadline deadline);

}  // namespace hypark
