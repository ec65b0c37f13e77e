#include "plan/escape_maneuver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <queue>
#include <set>
#include <tuple>

namespace hypark {

namespace {

// Longest collision-free prefix of a move, found by stepping at the collision
// world's sampling step so the kept prefix is checked as densely as any other
// motion (the grown footprints at the steps cover the swept area).
double freeLength(const CollisionWorld& world, const Segment& move, double max_length_m) {
  const double step = world.sampleStep_m(move.curvature);
  double s = 0.0;
  Segment probe = move;
  while (s < max_length_m) {
    const double next = std::min(max_length_m, s + step);
    probe.length_m = next;
    if (world.collides(probe.end())) break;
    s = next;
  }
  return s;
}

constexpr int kMoves = 6;  // {forward, reverse} × {left, straight, right}

Gear moveGear(int m) { return m < 3 ? Gear::Forward : Gear::Reverse; }
double moveSteer(int m) { return 1.0 - static_cast<double>(m % 3); }

struct Node {
  Segment move;  // the move that reached this node (unused for the root)
  int parent{-1};
  int depth{0};
  std::array<double, kMoves> free_m{};  // how far each move could go from here
  double room_m{0.0};                   // the longest of them
};

}  // namespace

Path escapeManeuver(const CollisionWorld& world, const Pose2& pose, const EscapeConfig& config) {
  const double kappa = world.car().maxCurvature();
  const double max_arc_m = std::min(config.max_move_m, 0.5 * std::numbers::pi / kappa);  // a quarter turn at most
  auto moveAt = [&](const Pose2& from, int m) {
    return Segment{.start = from, .length_m = 0.0, .curvature = moveSteer(m) * kappa, .gear = moveGear(m)};
  };
  // A pose's room is the longest move it allows: in a slot every move ends
  // against an obstacle after centimetres, in the open one can drive
  // max_move_m. Clearance alone cannot lead the search, since each move ends
  // in contact with something.
  auto makeNode = [&](const Segment& move, const Pose2& at, int parent, int depth) {
    Node nd{.move = move, .parent = parent, .depth = depth};
    for (int m = 0; m < kMoves; ++m) {
      nd.free_m[static_cast<std::size_t>(m)] =
          freeLength(world, moveAt(at, m), moveSteer(m) == 0.0 ? config.max_move_m : max_arc_m);
      nd.room_m = std::max(nd.room_m, nd.free_m[static_cast<std::size_t>(m)]);
    }
    return nd;
  };
  auto isOpen = [&](const Node& nd, const Pose2& at) {
    return nd.room_m >= config.max_move_m && world.clearance(at) >= config.open_clearance_m;
  };
  std::vector<Node> nodes{makeNode(Segment{.start = pose}, pose, -1, 0)};
  if (isOpen(nodes[0], pose)) return {};
  auto endOf = [&](int i) { return i == 0 ? pose : nodes[static_cast<std::size_t>(i)].move.end(); };
  // Poses already reached, on a 1 cm / 0.25° grid: the search must not revisit
  // the same spot through a different sequence of moves.
  std::set<std::tuple<long, long, long>> seen;
  auto key = [](const Pose2& p) {
    return std::tuple{std::lround(p.x / 0.01), std::lround(p.y / 0.01), std::lround(p.theta / 0.004)};
  };
  seen.insert(key(pose));
  using Item = std::pair<double, int>;  // (room, node): most room first, ties to the older node
  auto cmp = [](const Item& a, const Item& b) { return a.first < b.first || (a.first == b.first && a.second > b.second); };
  std::priority_queue<Item, std::vector<Item>, decltype(cmp)> open(cmp);
  open.emplace(nodes[0].room_m, 0);
  int found = -1;
  for (int expansions = 0; !open.empty() && expansions < config.max_expansions && found < 0; ++expansions) {
    const int n = open.top().second;
    open.pop();
    if (nodes[static_cast<std::size_t>(n)].depth >= config.max_moves) continue;
    const Pose2 from = endOf(n);
    for (int m = 0; m < kMoves && found < 0; ++m) {
      const Node& cur = nodes[static_cast<std::size_t>(n)];
      // Repeating the move that got here only continues a move that was already as long as it could be.
      if (n != 0 && cur.move.gear == moveGear(m) && cur.move.curvature == moveSteer(m) * kappa) continue;
      // A move to contact, and the same move stopped halfway: the way out of
      // a slot often needs room on both sides of the next move.
      for (const double fraction : {1.0, 0.5}) {
        const Node& at = nodes[static_cast<std::size_t>(n)];
        Segment move = moveAt(from, m);
        move.length_m = fraction * at.free_m[static_cast<std::size_t>(m)];
        if (move.length_m < config.min_move_m) continue;
        const Pose2 to = move.end();
        if (!seen.insert(key(to)).second) continue;
        nodes.push_back(makeNode(move, to, n, at.depth + 1));
        const int id = static_cast<int>(nodes.size()) - 1;
        if (isOpen(nodes.back(), to)) {
          found = id;
          break;
        }
        open.emplace(nodes.back().room_m +
                         config.turn_priority_per_rad * std::abs(normalizeAngle(to.theta - pose.theta)),
                     id);
      }
    }
  }
  if (found < 0) return {};
  std::vector<Segment> moves;
  for (int i = found; i != 0; i = nodes[static_cast<std::size_t>(i)].parent)
    moves.push_back(nodes[static_cast<std::size_t>(i)].move);
  std::reverse(moves.begin(), moves.end());
  return Path(std::move(moves));
}

}  // namespace hypark
