#include "plan/approximate_roadmap.h"

#include <cmath>

#include "plan/line_arc_line.h"

namespace hypark {

ApproximateRoadmap ApproximateRoadmap::build(const ControlRoadmap& control, const CollisionWorld& world) {
  ApproximateRoadmap rm;
  rm.min_radius_m_ = world.car().minTurningRadius_m();
  const auto& nodes = control.nodes();
  const auto& cedges = control.edges();
  // State 2e heads u → v along control edge e, state 2e + 1 heads v → u;
  // colliding states map to -1.
  std::vector<int> state_of(2 * cedges.size(), -1);
  for (std::size_t e = 0; e < cedges.size(); ++e) {
    const Point2& u = nodes[static_cast<std::size_t>(cedges[e].u)];
    const Point2& v = nodes[static_cast<std::size_t>(cedges[e].v)];
    const double mx = 0.5 * (u.x + v.x), my = 0.5 * (u.y + v.y);
    const double h = std::atan2(v.y - u.y, v.x - u.x);
    for (int dir = 0; dir < 2; ++dir) {
      const Pose2 p{mx, my, normalizeAngle(h + (dir == 0 ? 0.0 : std::numbers::pi))};
      if (world.collides(p)) continue;
      state_of[2 * e + static_cast<std::size_t>(dir)] = static_cast<int>(rm.states_.size());
      rm.states_.push_back(p);
    }
  }
  for (std::size_t vn = 0; vn < nodes.size(); ++vn) {
    const auto& inc = control.incident(static_cast<int>(vn));
    for (const int j : inc) {
      // Heading toward V along j is u → v when V is j's v end.
      const int toward = state_of[2 * static_cast<std::size_t>(j) + (cedges[static_cast<std::size_t>(j)].v ==
                                                                          static_cast<int>(vn) ? 0 : 1)];
      if (toward < 0) continue;
      for (const int k : inc) {
        if (k == j) continue;
        const int away = state_of[2 * static_cast<std::size_t>(k) + (cedges[static_cast<std::size_t>(k)].u ==
                                                                         static_cast<int>(vn) ? 0 : 1)];
        if (away < 0) continue;
        const auto len = lineArcLineLength(rm.states_[static_cast<std::size_t>(toward)],
                                           rm.states_[static_cast<std::size_t>(away)], Gear::Forward,
                                           rm.min_radius_m_);
        if (!len) continue;
        rm.edges_.push_back({toward, away, Gear::Forward, *len});
        // The reverse motion is the same curve; recomputing it from its own
        // end guards edgePath() against rounding right at R = R_min.
        const auto back = lineArcLineLength(rm.states_[static_cast<std::size_t>(away)],
                                            rm.states_[static_cast<std::size_t>(toward)], Gear::Reverse,
                                            rm.min_radius_m_);
        if (back) rm.edges_.push_back({away, toward, Gear::Reverse, *back});
      }
    }
  }
  return rm;
}

Path ApproximateRoadmap::edgePath(int e) const {
  const Edge& ed = edges_[static_cast<std::size_t>(e)];
  // Built from the same two states and radius as in build(), so it is feasible.
  return *lineArcLine(states_[static_cast<std::size_t>(ed.from)], states_[static_cast<std::size_t>(ed.to)], ed.gear,
                      min_radius_m_);
}

}  // namespace hypark
