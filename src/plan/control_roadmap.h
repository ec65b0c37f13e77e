#pragma once

#include <vector>

#include "collision/collision_world.h"
#include "plan/planner_config.h"
#include "plan/random.h"

namespace hypark {

/// C-PRM's control roadmap (Song & Amato 2001): a PRM of positions that the
/// reduced body, a disc of the car's half-width, can occupy, joined by straight
/// edges the disc can sweep. It ignores the nonholonomic constraint; the
/// approximate roadmap turns it into drivable motions.
class ControlRoadmap {
 public:
  struct Edge {
    int u{0};
    int v{0};
  };

  /// Samples positions in the bounds (count from the density in `config`):
  /// uniformly, and the share `narrow_passage_share` near obstacles and
  /// between them (Gaussian sampling and the bridge test, whose step has a
  /// standard deviation of the car's width). Keeps the free ones
  /// and joins each to its nearest free neighbours within `connect_radius_m`.
  static ControlRoadmap build(const CollisionWorld& world, const CprmConfig& config, Rng& rng);

  /// A roadmap from its nodes and edges (as stored in a file): the incident
  /// lists come out as build() makes them. Throws std::invalid_argument when
  /// an edge names a node that is not there or a node is not finite.
  static ControlRoadmap fromParts(std::vector<Point2> nodes, std::vector<Edge> edges);

  const std::vector<Point2>& nodes() const { return nodes_; }
  const std::vector<Edge>& edges() const { return edges_; }
  /// Edges incident to node `n` (indices into edges()).
  const std::vector<int>& incident(int n) const { return incident_[static_cast<std::size_t>(n)]; }

 private:
  std::vector<Point2> nodes_;
  std::vector<Edge> edges_;
  std::vector<std::vector<int>> incident_;
};

}  // namespace hypark
