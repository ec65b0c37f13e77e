#pragma once

#include <vector>

#include "collision/collision_world.h"
#include "core/path.h"
#include "plan/control_roadmap.h"

namespace hypark {

/// C-PRM's approximate roadmap (Song & Amato 2001, as reverse-engineered by
/// Berger et al. 2010). Its states are car poses: for every control edge
/// (u, v) the edge midpoint heading u → v and the same point heading v → u.
/// Its edges are line–arc–line motions through a control node V: from the
/// midpoint c1 of an incident edge j, heading toward V, to the midpoint c2 of
/// another incident edge k, heading away from V, with R = min(r1, r2)/tan(|Δ|/2)
/// ≥ R_min. Each such curve is driven forward (c1 → c2) and in reverse
/// (c2 → c1, same headings), so every edge is directed and has a gear.
///
/// Nothing here is checked with the full car except the states themselves:
/// edges are checked lazily at query time.
class ApproximateRoadmap {
 public:
  struct Edge {
    int from{0};
    int to{0};
    Gear gear{Gear::Forward};
    double length_m{0.0};
  };

  /// States whose grown footprint collides are dropped with their edges.
  static ApproximateRoadmap build(const ControlRoadmap& control, const CollisionWorld& world);

  /// A roadmap from its states and edges (as stored in a file) for a car of
  /// turning radius `min_radius_m`. Throws std::invalid_argument when an edge
  /// names a state that is not there or a value is not finite.
  static ApproximateRoadmap fromParts(std::vector<Pose2> states, std::vector<Edge> edges, double min_radius_m);

  const std::vector<Pose2>& states() const { return states_; }
  const std::vector<Edge>& edges() const { return edges_; }
  /// The motion of edge `e` (rebuilt on demand: storing every curve would cost
  /// far more memory than the few edges a query ever looks at).
  Path edgePath(int e) const;
  double minRadius_m() const { return min_radius_m_; }

 private:
  std::vector<Pose2> states_;
  std::vector<Edge> edges_;
  double min_radius_m_{0.0};
};

}  // namespace hypark
