#include "plan/control_roadmap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hypark {

ControlRoadmap ControlRoadmap::build(const CollisionWorld& world, const CprmConfig& config, Rng& rng) {
  ControlRoadmap rm;
  const Bounds& b = world.bounds();
  // The reduced body is the disc of half the car's width. The distance field
  // answers conservatively, about 1.2 cells early; taking that out of the
  // radius keeps narrow passages (a gap a little wider than the car) in the
  // roadmap. Nothing is lost: every motion is checked with the full car.
  const double radius = std::max(0.1, 0.5 * world.car().width_m - world.reducedBodySlack_m());
  const double area = std::max(0.0, b.width()) * std::max(0.0, b.height());
  const int samples = std::clamp(static_cast<int>(std::lround(config.control_nodes_per_100m2 * area / 100.0)), 2,
                                 std::max(2, config.max_control_nodes));
  const int narrow = static_cast<int>(std::lround(std::clamp(config.narrow_passage_share, 0.0, 1.0) * samples));
  auto blocked = [&](const Point2& p) {  // the bounds are walls too
    return p.x < b.min_x || p.x > b.max_x || p.y < b.min_y || p.y > b.max_y || world.discCollides(p, radius);
  };
  for (int i = 0; i < samples - narrow; ++i) {
    const Point2 p{rng.uniform(b.min_x, b.max_x), rng.uniform(b.min_y, b.max_y)};
    if (!blocked(p)) rm.nodes_.push_back(p);
  }
  // Pairs a normal step apart, the step about the width of a gap the disc
  // just passes: one free and one blocked keeps the free one, next to an
  // obstacle (Gaussian sampling, Boor et al. 1999); both blocked keeps their
  // midpoint when it is free, between two obstacles (the bridge test, Hsu et
  // al. 2003). Both fill the openings and corridors uniform samples miss.
  const double step_sigma = world.car().width_m;
  for (int i = 0; i < narrow; ++i) {
    const Point2 a{rng.uniform(b.min_x, b.max_x), rng.uniform(b.min_y, b.max_y)};
    const Point2 c{a.x + step_sigma * rng.normal(), a.y + step_sigma * rng.normal()};
    const bool a_blocked = blocked(a), c_blocked = blocked(c);
    if (a_blocked != c_blocked) {
      rm.nodes_.push_back(a_blocked ? c : a);
    } else if (a_blocked) {
      const Point2 mid{0.5 * (a.x + c.x), 0.5 * (a.y + c.y)};
      if (!blocked(mid)) rm.nodes_.push_back(mid);
    }
  }
  const int n = static_cast<int>(rm.nodes_.size());
  rm.incident_.assign(static_cast<std::size_t>(n), {});
  const double r2max = config.connect_radius_m * config.connect_radius_m;
  std::vector<std::pair<double, int>> near;
  for (int i = 0; i < n; ++i) {
    near.clear();
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const double dx = rm.nodes_[j].x - rm.nodes_[i].x, dy = rm.nodes_[j].y - rm.nodes_[i].y;
      const double d2 = dx * dx + dy * dy;
      if (d2 <= r2max) near.emplace_back(d2, j);
    }
    std::sort(near.begin(), near.end());
    if (static_cast<int>(near.size()) > config.max_neighbours)
      near.resize(static_cast<std::size_t>(config.max_neighbours));
    for (const auto& [d2, j] : near) {
      // Each undirected edge once: the pair is tried from its lower index, and
      // from the higher one only when the lower did not list it as a neighbour.
      if (j < i) {
        const auto& inc = rm.incident_[static_cast<std::size_t>(i)];
        // A named copy: clang 14 (Debian's, used for fuzzing) cannot capture a structured binding.
        const int lower = j;
        const bool have = std::any_of(inc.begin(), inc.end(),
                                      [&](int e) { return rm.edges_[static_cast<std::size_t>(e)].u == lower; });
        if (have) continue;
      }
      if (world.discSweepCollides(rm.nodes_[i], rm.nodes_[j], radius)) continue;
      const int e = static_cast<int>(rm.edges_.size());
      rm.edges_.push_back({std::min(i, j), std::max(i, j)});
      rm.incident_[static_cast<std::size_t>(i)].push_back(e);
      rm.incident_[static_cast<std::size_t>(j)].push_back(e);
    }
  }
  return rm;
}

ControlRoadmap ControlRoadmap::fromParts(std::vector<Point2> nodes, std::vector<Edge> edges) {
  ControlRoadmap rm;
  const int n = static_cast<int>(nodes.size());
  for (const Point2& p : nodes)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw std::invalid_argument("a control node is not finite");
  rm.nodes_ = std::move(nodes);
  rm.incident_.assign(rm.nodes_.size(), {});
  // build() appends each edge to both ends' lists as it is made, in index order.
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const Edge& ed = edges[e];
    if (ed.u < 0 || ed.u >= n || ed.v < 0 || ed.v >= n || ed.u == ed.v)
      throw std::invalid_argument("control edge " + std::to_string(e) + " joins nodes " + std::to_string(ed.u) +
                                  " and " + std::to_string(ed.v) + " of " + std::to_string(n));
    rm.incident_[static_cast<std::size_t>(ed.u)].push_back(static_cast<int>(e));
    rm.incident_[static_cast<std::size_t>(ed.v)].push_back(static_cast<int>(e));
  }
  rm.edges_ = std::move(edges);
  return rm;
}

}  // namespace hypark
