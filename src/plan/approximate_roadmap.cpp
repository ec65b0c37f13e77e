#include "plan/approximate_roadmap.h"

#include <cmath>
#include <stdexcept>
#include <string>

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
  // Unit direction u → v and half length of every control edge: the pair
  // test below is then plain arithmetic, no trigonometry.
  std::vector<Point2> dir(cedges.size());
  std::vector<double> half(cedges.size());
  for (std::size_t e = 0; e < cedges.size(); ++e) {
    const Point2& u = nodes[static_cast<std::size_t>(cedges[e].u)];
    const Point2& v = nodes[static_cast<std::size_t>(cedges[e].v)];
    const double len = std::hypot(v.x - u.x, v.y - u.y);
    dir[e] = {(v.x - u.x) / len, (v.y - u.y) / len};
    half[e] = 0.5 * len;
  }
  // A hair above R_min, so that edgePath() rebuilding the curve from the two
  // states with trigonometry never lands a rounding error below R_min.
  const double rmin = rm.min_radius_m_ * (1.0 + 1e-9);
  for (std::size_t vn = 0; vn < nodes.size(); ++vn) {
    const int V = static_cast<int>(vn);
    const auto& inc = control.incident(V);
    for (const int j : inc) {
      const auto js = static_cast<std::size_t>(j);
      const bool j_ends_here = cedges[js].v == V;
      const int toward = state_of[2 * js + (j_ends_here ? 0 : 1)];
      if (toward < 0) continue;
      const Point2 u1 = j_ends_here ? dir[js] : Point2{-dir[js].x, -dir[js].y};
      for (const int k : inc) {
        if (k == j) continue;
        const auto ks = static_cast<std::size_t>(k);
        const bool k_starts_here = cedges[ks].u == V;
        const int away = state_of[2 * ks + (k_starts_here ? 0 : 1)];
        if (away < 0) continue;
        const Point2 u2 = k_starts_here ? dir[ks] : Point2{-dir[ks].x, -dir[ks].y};
        const double c = u1.x * u2.x + u1.y * u2.y;
        const double sn = std::abs(u1.x * u2.y - u1.y * u2.x);
        const double r1 = half[js], r2 = half[ks];
        double length;
        if (sn < 1e-9) {
          if (c < 0) continue;  // a U-turn on the spot
          length = r1 + r2;     // straight through V
        } else {
          // R = min(r1, r2)/tan(|Δ|/2) with tan(|Δ|/2) = sin|Δ|/(1 + cos Δ).
          const double radius = std::min(r1, r2) * (1.0 + c) / sn;
          if (radius < rmin) continue;
          length = std::abs(r1 - r2) + radius * std::atan2(sn, c);
        }
        rm.edges_.push_back({toward, away, Gear::Forward, length});
        rm.edges_.push_back({away, toward, Gear::Reverse, length});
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

ApproximateRoadmap ApproximateRoadmap::fromParts(std::vector<Pose2> states, std::vector<Edge> edges,
                                                 double min_radius_m) {
  if (!std::isfinite(min_radius_m) || min_radius_m <= 0.0)
    throw std::invalid_argument("the turning radius " + std::to_string(min_radius_m) + " is not positive");
  for (const Pose2& p : states)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta))
      throw std::invalid_argument("a roadmap state is not finite");
  const int n = static_cast<int>(states.size());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const Edge& ed = edges[e];
    if (ed.from < 0 || ed.from >= n || ed.to < 0 || ed.to >= n || !std::isfinite(ed.length_m) || ed.length_m < 0.0)
      throw std::invalid_argument("roadmap edge " + std::to_string(e) + " (states " + std::to_string(ed.from) + " to " +
                                  std::to_string(ed.to) + " of " + std::to_string(n) + ") is broken");
    // edgePath() rebuilds the curve; a stored edge it cannot rebuild is not one build() made.
  }
  ApproximateRoadmap rm;
  rm.states_ = std::move(states);
  rm.edges_ = std::move(edges);
  rm.min_radius_m_ = min_radius_m;
  for (std::size_t e = 0; e < rm.edges_.size(); ++e) {
    const Edge& ed = rm.edges_[e];
    if (!lineArcLineLength(rm.states_[static_cast<std::size_t>(ed.from)], rm.states_[static_cast<std::size_t>(ed.to)],
                           ed.gear, min_radius_m))
      throw std::invalid_argument("roadmap edge " + std::to_string(e) + " is not a drivable line-arc-line");
  }
  return rm;
}

}  // namespace hypark
