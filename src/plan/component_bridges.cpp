#include "plan/component_bridges.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace hypark {

namespace {

/// An index in [0, n), n > 0 (clamped: a uniform draw times n may round up to n).
std::size_t drawIndex(std::size_t n, Rng& rng) {
  return std::min(n - 1, static_cast<std::size_t>(rng.uniform(0.0, static_cast<double>(n))));
}

/// The poses of one side, bucketed in square cells of the pair span, so that
/// the partners of a pose are looked up in the 3 × 3 cells around it.
class SideGrid {
 public:
  SideGrid(const std::vector<Pose2>& poses, double cell_m) : cell_(cell_m) {
    cells_.reserve(poses.size());
    for (int i = 0; i < static_cast<int>(poses.size()); ++i)
      cells_.emplace_back(
          key(cellOf(poses[static_cast<std::size_t>(i)].x), cellOf(poses[static_cast<std::size_t>(i)].y)), i);
    std::sort(cells_.begin(), cells_.end());
  }

  /// A pose of this side drawn uniformly among those in the cells around p
  /// (-1 when there is none).
  int drawNear(const Point2& p, Rng& rng) const {
    const long cx = cellOf(p.x), cy = cellOf(p.y);
    using Range = std::pair<std::vector<Item>::const_iterator, std::vector<Item>::const_iterator>;
    Range ranges[9];
    std::size_t total = 0;
    for (int k = 0; k < 9; ++k) {
      const std::int64_t kk = key(cx + k % 3 - 1, cy + k / 3 - 1);
      ranges[k] = std::equal_range(cells_.begin(), cells_.end(), Item{kk, -1},
                                   [](const Item& a, const Item& b) { return a.first < b.first; });
      total += static_cast<std::size_t>(ranges[k].second - ranges[k].first);
    }
    if (total == 0) return -1;
    std::size_t pick = drawIndex(total, rng);
    for (const Range& r : ranges) {
      const auto n = static_cast<std::size_t>(r.second - r.first);
      if (pick < n) return (r.first + static_cast<std::ptrdiff_t>(pick))->second;
      pick -= n;
    }
    return -1;  // not reached: pick < total
  }

 private:
  using Item = std::pair<std::int64_t, int>;
  long cellOf(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static std::int64_t key(long cx, long cy) {
    const std::uint64_t hi = static_cast<std::uint64_t>(cx) << 32, lo = static_cast<std::uint64_t>(cy) & 0xffffffffull;
    return static_cast<std::int64_t>(hi ^ lo);
  }

  double cell_;
  std::vector<Item> cells_;
};

Point2 lerp(const Point2& a, const Point2& b, double t) { return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}; }

/// The axis along which the free space opens on both sides of p (a
/// passage's direction): of 16 directions, the one where the field's
/// distance a metre ahead and a metre behind add up to the most. Returned as
/// the heading closer to `along`.
double passageAxis(const CollisionWorld& world, const Point2& p, double along) {
  double best = along, best_room = -1e300;
  for (int k = 0; k < 16; ++k) {
    const double phi = std::numbers::pi * k / 16.0;
    const double cx = std::cos(phi), sy = std::sin(phi);
    const double room = world.fieldDistance_m({p.x + cx, p.y + sy}) + world.fieldDistance_m({p.x - cx, p.y - sy});
    if (room > best_room) {
      best_room = room;
      best = phi;
    }
  }
  if (std::cos(best - along) < 0.0) best += std::numbers::pi;
  return normalizeAngle(best);
}

/// p moved across `heading`, up to half a metre either way, to where the
/// field shows most room: the middle of a passage.
Point2 centred(const CollisionWorld& world, const Point2& p, double heading) {
  const double nx = -std::sin(heading), ny = std::cos(heading);
  Point2 best = p;
  double best_room = world.fieldDistance_m(p);
  for (int k = -10; k <= 10; ++k) {
    const Point2 q{p.x + 0.05 * k * nx, p.y + 0.05 * k * ny};
    const double room = world.fieldDistance_m(q);
    if (room > best_room) {
      best_room = room;
      best = q;
    }
  }
  return best;
}

}  // namespace

std::vector<Pose2> componentBridgePoses(const std::vector<Pose2>& from_side, const std::vector<Pose2>& to_side,
                                        const CollisionWorld& world, const ComponentBridgeConfig& config, Rng& rng) {
  std::vector<Pose2> out;
  if (from_side.empty() || to_side.empty() || config.max_poses <= 0 || config.max_span_m <= 0.0) return out;
  const SideGrid partners(to_side, config.max_span_m);
  // The disc only filters pairs (the pose found is checked with the full
  // car), so it may be small: the field's answers near thin obstacles err
  // on the blocked side by up to twice its slack, and a gap a few
  // centimetres wider than the car must still get through.
  const double radius = std::max(0.1, 0.5 * world.car().width_m - 2.0 * world.reducedBodySlack_m());
  const double span2 = config.max_span_m * config.max_span_m;
  auto isNew = [&](const Pose2& q) {
    return std::none_of(out.begin(), out.end(), [&](const Pose2& o) {
      return std::hypot(o.x - q.x, o.y - q.y) < 0.5 && std::abs(normalizeAngle(o.theta - q.theta)) < 0.2;
    });
  };
  for (int draw = 0; draw < config.pair_draws && static_cast<int>(out.size()) < config.max_poses; ++draw) {
    const Pose2& a = from_side[drawIndex(from_side.size(), rng)];
    const int bi = partners.drawNear({a.x, a.y}, rng);
    if (bi < 0) continue;
    const Pose2& b = to_side[static_cast<std::size_t>(bi)];
    const Point2 pa{a.x, a.y}, pb{b.x, b.y};
    const double dx = pb.x - pa.x, dy = pb.y - pa.y, d2 = dx * dx + dy * dy;
    if (d2 > span2 || d2 < 0.25) continue;
    if (world.discSweepCollides(pa, pb, radius)) continue;
    // The narrowest place on the way, in steps of a quarter metre.
    const int steps = std::max(1, static_cast<int>(std::ceil(std::sqrt(d2) / 0.25)));
    Point2 narrow = pa;
    double least = world.fieldDistance_m(pa);
    for (int k = 1; k <= steps; ++k) {
      const Point2 q = lerp(pa, pb, static_cast<double>(k) / steps);
      const double room = world.fieldDistance_m(q);
      if (room < least) {
        least = room;
        narrow = q;
      }
    }
    const double line = std::atan2(dy, dx);
    const double axis = passageAxis(world, narrow, line);
    const Point2 mid = centred(world, narrow, axis);
    for (const Pose2& q : {Pose2{mid.x, mid.y, axis}, Pose2{narrow.x, narrow.y, line}, Pose2{mid.x, mid.y, line}}) {
      if (world.collides(q)) continue;
      if (isNew(q)) out.push_back(q);
      break;
    }
  }
  return out;
}

}  // namespace hypark
