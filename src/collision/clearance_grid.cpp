#include "collision/clearance_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hypark {

namespace {

double pointSegmentDistance(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

bool insidePolygon(const Point2& p, const std::vector<Point2>& poly) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
        p.x < (poly[j].x - poly[i].x) * (p.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)
      in = !in;
  return in;
}

// Stands for "no obstacle in this row/column yet": large but finite, so the
// parabola intersections below stay ordinary arithmetic.
constexpr double kFar = 1e20;

// 1-D squared distance transform of f (Felzenszwalb & Huttenlocher 2012):
// d[q] = min_p (q − p)² + f[p], by the lower envelope of parabolas.
void distanceTransform1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                         std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  auto F = [&](int i) { return f[static_cast<std::size_t>(i)]; };
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s;
    while (true) {
      const int r = v[static_cast<std::size_t>(k)];
      s = ((F(q) + static_cast<double>(q) * q) - (F(r) + static_cast<double>(r) * r)) / (2.0 * (q - r));
      if (k > 0 && s <= z[static_cast<std::size_t>(k)]) {
        --k;
        continue;
      }
      break;
    }
    ++k;
    v[static_cast<std::size_t>(k)] = q;
    z[static_cast<std::size_t>(k)] = s;
    z[static_cast<std::size_t>(k) + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[static_cast<std::size_t>(k) + 1] < q) ++k;
    const int r = v[static_cast<std::size_t>(k)];
    d[static_cast<std::size_t>(q)] = static_cast<double>(q - r) * (q - r) + F(r);
  }
}

}  // namespace

ClearanceGrid::ClearanceGrid(const WorldSpec& world, double cell_m) : cell_(cell_m) {
  const Bounds& b = world.bounds;
  // One ring of cells outside the bounds stands for "outside".
  x0_ = b.min_x - 0.5 * cell_;
  y0_ = b.min_y - 0.5 * cell_;
  nx_ = std::max(1, static_cast<int>(std::ceil(b.width() / cell_)) + 2);
  ny_ = std::max(1, static_cast<int>(std::ceil(b.height() / cell_)) + 2);
  const double half_diag = 0.5 * std::sqrt(2.0) * cell_;
  std::vector<char> blocked(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0);
  auto at = [&](int ix, int iy) -> char& { return blocked[static_cast<std::size_t>(iy) * nx_ + ix]; };
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix) {
      const Point2 c{x0_ + ix * cell_, y0_ + iy * cell_};
      if (c.x - half_diag < b.min_x || c.x + half_diag > b.max_x || c.y - half_diag < b.min_y ||
          c.y + half_diag > b.max_y)
        at(ix, iy) = 1;
    }
  // A cell is blocked when an obstacle comes within half a diagonal of its
  // centre: polygon interiors by the centre test, boundaries (and walls) by
  // walking them at half-cell steps and testing the cells around each step.
  // `within(c)`: the obstacle piece near a → b comes within half a diagonal of cell centre c.
  auto blockAlong = [&](const Point2& a, const Point2& b, double reach, const auto& within) {
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.5 * cell_))));
    const int span = static_cast<int>(std::ceil(reach / cell_)) + 1;
    for (int i = 0; i <= steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      const int cx = static_cast<int>(std::lround((a.x + t * (b.x - a.x) - x0_) / cell_));
      const int cy = static_cast<int>(std::lround((a.y + t * (b.y - a.y) - y0_) / cell_));
      for (int iy = std::max(0, cy - span); iy <= std::min(ny_ - 1, cy + span); ++iy)
        for (int ix = std::max(0, cx - span); ix <= std::min(nx_ - 1, cx + span); ++ix)
          if (!at(ix, iy) && within(Point2{x0_ + ix * cell_, y0_ + iy * cell_})) at(ix, iy) = 1;
    }
  };
  auto blockNear = [&](const Point2& a, const Point2& b, double reach) {
    blockAlong(a, b, reach, [&](const Point2& c) { return pointSegmentDistance(c, a, b) <= reach; });
  };
  // A wall stretch is a box with square ends (as CollisionWorld gives it to
  // FCL), not a capsule: rounded ends would narrow a gap between two walls
  // by their width, and a gap the car fits through could be proven closed.
  auto blockWallStretch = [&](const Point2& a, const Point2& b, double half_width) {
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len == 0.0) return;
    const double ux = (b.x - a.x) / len, uy = (b.y - a.y) / len;
    blockAlong(a, b, half_width + half_diag, [&](const Point2& c) {
      const double t = (c.x - a.x) * ux + (c.y - a.y) * uy, n = -(c.x - a.x) * uy + (c.y - a.y) * ux;
      const double out_along = std::max({0.0, -t, t - len}), out_across = std::max(0.0, std::abs(n) - half_width);
      return std::hypot(out_along, out_across) <= half_diag;
    });
  };
  for (const Obstacle& ob : world.obstacles) {
    const auto& pts = ob.points;
    if (pts.empty()) continue;
    if (ob.kind == ObstacleKind::Wall) {
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) blockWallStretch(pts[i], pts[i + 1], 0.5 * ob.width_m);
      // The cylinders at inner vertices fill the bends (CollisionWorld).
      for (std::size_t i = 1; i + 1 < pts.size(); ++i) blockNear(pts[i], pts[i], 0.5 * ob.width_m + half_diag);
      if (pts.size() == 1) blockNear(pts[0], pts[0], 0.5 * ob.width_m + half_diag);
      continue;
    }
    for (std::size_t i = 0; i < pts.size(); ++i) blockNear(pts[i], pts[(i + 1) % pts.size()], half_diag);
    double lo_x = pts[0].x, hi_x = lo_x, lo_y = pts[0].y, hi_y = lo_y;
    for (const Point2& p : pts) {
      lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x), lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
    }
    const int ix0 = std::max(0, static_cast<int>(std::floor((lo_x - x0_) / cell_)));
    const int ix1 = std::min(nx_ - 1, static_cast<int>(std::ceil((hi_x - x0_) / cell_)));
    const int iy0 = std::max(0, static_cast<int>(std::floor((lo_y - y0_) / cell_)));
    const int iy1 = std::min(ny_ - 1, static_cast<int>(std::ceil((hi_y - y0_) / cell_)));
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix)
        if (!at(ix, iy) && insidePolygon({x0_ + ix * cell_, y0_ + iy * cell_}, pts)) at(ix, iy) = 1;
  }
  // Exact EDT: columns then rows, squared distances in cells.
  std::vector<double> grid(blocked.size());
  for (std::size_t i = 0; i < blocked.size(); ++i) grid[i] = blocked[i] ? 0.0 : kFar;
  const int n = std::max(nx_, ny_);
  std::vector<double> f(static_cast<std::size_t>(n)), d(static_cast<std::size_t>(n)),
      z(static_cast<std::size_t>(n) + 1);
  std::vector<int> v(static_cast<std::size_t>(n));
  for (int ix = 0; ix < nx_; ++ix) {
    f.resize(static_cast<std::size_t>(ny_));
    d.resize(static_cast<std::size_t>(ny_));
    for (int iy = 0; iy < ny_; ++iy) f[static_cast<std::size_t>(iy)] = grid[static_cast<std::size_t>(iy) * nx_ + ix];
    distanceTransform1d(f, d, v, z);
    for (int iy = 0; iy < ny_; ++iy) grid[static_cast<std::size_t>(iy) * nx_ + ix] = d[static_cast<std::size_t>(iy)];
  }
  for (int iy = 0; iy < ny_; ++iy) {
    f.assign(grid.begin() + static_cast<long>(iy) * nx_, grid.begin() + static_cast<long>(iy + 1) * nx_);
    d.resize(static_cast<std::size_t>(nx_));
    distanceTransform1d(f, d, v, z);
    std::copy(d.begin(), d.end(), grid.begin() + static_cast<long>(iy) * nx_);
  }
  dist_.resize(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i)
    dist_[i] = static_cast<float>(std::sqrt(std::min(grid[i], 1e12)) * cell_);
}

double ClearanceGrid::lowerBoundDistance(const Point2& p) const {
  const int ix = static_cast<int>(std::lround((p.x - x0_) / cell_));
  const int iy = static_cast<int>(std::lround((p.y - y0_) / cell_));
  if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) return -1.0;
  // p is within half a diagonal of its cell centre, the obstacle within half
  // a diagonal of the blocked cell's centre; float storage loses < 1e-5 m.
  return static_cast<double>(dist_[static_cast<std::size_t>(iy) * nx_ + ix]) - std::sqrt(2.0) * cell_ - 1e-5;
}

bool ClearanceGrid::discMayTravel(const Point2& a, const Point2& b, double r) const {
  auto cellOf = [&](const Point2& p) {
    return std::pair{static_cast<int>(std::lround((p.x - x0_) / cell_)),
                     static_cast<int>(std::lround((p.y - y0_) / cell_))};
  };
  const auto [ax, ay] = cellOf(a);
  const auto [bx, by] = cellOf(b);
  auto inside = [&](int ix, int iy) { return ix >= 0 && iy >= 0 && ix < nx_ && iy < ny_; };
  if (!inside(ax, ay) || !inside(bx, by)) return true;  // nothing to prove with
  // A point of cell c is at most field(c) + a diagonal from every obstacle:
  // half a diagonal to c, field(c) to a blocked cell's centre, half a
  // diagonal to the obstacle in it (float storage: 1e-5 more).
  const double need = r - std::sqrt(2.0) * cell_ - 1e-5;
  auto mayFit = [&](int ix, int iy) { return dist_[static_cast<std::size_t>(iy) * nx_ + ix] >= need; };
  std::vector<char> seen(dist_.size(), 0);
  std::vector<std::pair<int, int>> stack{{ax, ay}};
  seen[static_cast<std::size_t>(ay) * nx_ + ax] = 1;
  while (!stack.empty()) {
    const auto [x, y] = stack.back();
    stack.pop_back();
    if (x == bx && y == by) return true;
    // 8-connected: a route may cross a cell corner.
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (!inside(nx, ny)) continue;
        const std::size_t k = static_cast<std::size_t>(ny) * nx_ + nx;
        if (seen[k] || !mayFit(nx, ny)) continue;
        seen[k] = 1;
        stack.emplace_back(nx, ny);
      }
  }
  return false;
}

bool ClearanceGrid::discSweepCollides(const Point2& a, const Point2& b, double r) const {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const int n = std::max(1, static_cast<int>(std::ceil(len / cell_)));
  // Every point of the segment is within half a step of a sample.
  const double need = r + 0.5 * len / n;
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    if (lowerBoundDistance({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}) < need) return true;
  }
  return false;
}

}  // namespace hypark
