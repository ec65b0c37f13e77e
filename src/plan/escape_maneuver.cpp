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

constexpr int kMoves = 6;  // {forward, reverse} × {left, straight, right}

Gear moveGear(int m) { return m < 3 ? Gear::Forward : Gear::Reverse; }
double moveSteer(int m) { return 1.0 - static_cast<double>(m % 3); }

struct Node {
  Segment move;                 // the move that reached this node (unused for the root)
  bool move_was_capped{false};  // it stopped at its length limit, not at an obstacle
  int parent{-1};
  int depth{0};
  std::array<double, kMoves> free_m{};  // how far each move could go from here
  double room_m{0.0};                   // the longest of them
};

Path latticeEscape(const CollisionWorld& world, const Pose2& pose, const EscapeConfig& config, Deadline deadline) {
  const double kappa = world.car().maxCurvature();
  const std::array<double, 3> steers{1.0, 0.0, -1.0};
  struct LNode {
    Pose2 pose;
    Segment move;
    int parent{-1};
    double cost{0.0};
  };
  std::vector<LNode> nodes{LNode{.pose = pose, .move = Segment{.start = pose}}};
  std::set<std::tuple<long, long, long>> closed;
  auto key = [](const Pose2& p) {
    return std::tuple{std::lround(p.x / 0.01), std::lround(p.y / 0.01), std::lround(normalizeAngle(p.theta) / 0.00873)};
  };
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  open.emplace(0.0, 0);
  for (int expansions = 0; !open.empty() && expansions < config.lattice_max_expansions; ++expansions) {
    if (expansions % 256 == 255 && deadline.passed()) break;  // a clock read per expansion would cost more
    const auto [c, n] = open.top();
    open.pop();
    const LNode cur = nodes[static_cast<std::size_t>(n)];
    if (!closed.insert(key(cur.pose)).second) continue;
    if (n != 0 && world.clearance(cur.pose) >= config.open_clearance_m) {
      std::vector<Segment> moves;
      for (int i = n; i != 0; i = nodes[static_cast<std::size_t>(i)].parent)
        moves.push_back(nodes[static_cast<std::size_t>(i)].move);
      std::reverse(moves.begin(), moves.end());
      return mergeContinuations(Path(std::move(moves)));  // runs of one move are one segment
    }
    for (const Gear gear : {Gear::Forward, Gear::Reverse})
      for (const double steer : steers) {
        const Segment move{
            .start = cur.pose, .length_m = config.lattice_step_m, .curvature = steer * kappa, .gear = gear};
        const Pose2 to = move.end();
        if (closed.count(key(to)) || world.collides(move)) continue;
        const bool cusp = n != 0 && cur.move.gear != gear;
        nodes.push_back(LNode{.pose = to,
                              .move = move,
                              .parent = n,
                              .cost = c + move.length_m + (cusp ? config.lattice_cusp_cost_m : 0.0)});
        open.emplace(nodes.back().cost, static_cast<int>(nodes.size()) - 1);
      }
  }
  return {};
}

}  // namespace

std::vector<Path> escapeManeuvers(const CollisionWorld& world, const Pose2& pose, const EscapeConfig& config,
                                  Deadline deadline) {
  const double kappa = world.car().maxCurvature();
  const double max_arc_m = std::min(config.max_move_m, 0.5 * std::numbers::pi / kappa);  // a quarter turn at most
  auto limit = [&](int m) { return moveSteer(m) == 0.0 ? config.max_move_m : max_arc_m; };
  auto moveAt = [&](const Pose2& from, int m) {
    return Segment{.start = from, .length_m = 0.0, .curvature = moveSteer(m) * kappa, .gear = moveGear(m)};
  };
  auto makeNode = [&](const Segment& move, bool capped, const Pose2& at, int parent, int depth) {
    Node nd{.move = move, .move_was_capped = capped, .parent = parent, .depth = depth};
    for (int m = 0; m < kMoves; ++m) {
      Segment move = moveAt(at, m);
      move.length_m = limit(m);
      nd.free_m[static_cast<std::size_t>(m)] = world.freeLength_m(move);
      nd.room_m = std::max(nd.room_m, nd.free_m[static_cast<std::size_t>(m)]);
    }
    return nd;
  };
  auto isOpen = [&](const Node& nd, const Pose2& at) {
    return nd.room_m >= config.max_move_m && world.clearance(at) >= config.open_clearance_m;
  };
  auto priority = [&](const Node& nd, const Pose2& at) {
    return nd.room_m + config.turn_priority_per_rad * std::abs(normalizeAngle(at.theta - pose.theta));
  };
  std::vector<Node> nodes{makeNode(Segment{.start = pose}, false, pose, -1, 0)};
  std::vector<Path> out;
  if (isOpen(nodes[0], pose)) return out;
  auto endOf = [&](int i) { return i == 0 ? pose : nodes[static_cast<std::size_t>(i)].move.end(); };
  // Poses already reached, on a 1 cm / 0.25° grid: the search must not
  // revisit a spot through a different sequence of moves.
  std::set<std::tuple<long, long, long>> seen;
  auto key = [](const Pose2& p) {
    return std::tuple{std::lround(p.x / 0.01), std::lround(p.y / 0.01), std::lround(p.theta / 0.004)};
  };
  seen.insert(key(pose));
  using Item = std::pair<double, int>;  // (priority, node); ties go to the older node
  auto cmp = [](const Item& a, const Item& b) {
    return a.first < b.first || (a.first == b.first && a.second > b.second);
  };
  std::priority_queue<Item, std::vector<Item>, decltype(cmp)> open(cmp);
  open.emplace(priority(nodes[0], pose), 0);
  auto chain = [&](int i) {
    std::vector<Segment> moves;
    for (; i != 0; i = nodes[static_cast<std::size_t>(i)].parent)
      moves.push_back(nodes[static_cast<std::size_t>(i)].move);
    std::reverse(moves.begin(), moves.end());
    return Path(std::move(moves));
  };
  for (int expansions = 0; !open.empty() && expansions < config.max_expansions; ++expansions) {
    if (deadline.passed()) break;
    const int n = open.top().second;
    open.pop();
    if (nodes[static_cast<std::size_t>(n)].depth >= config.max_moves) continue;
    const Pose2 from = endOf(n);
    for (int m = 0; m < kMoves; ++m) {
      {
        const Node& cur = nodes[static_cast<std::size_t>(n)];
        // Repeating a move that ended against an obstacle gets nowhere.
        if (n != 0 && !cur.move_was_capped && cur.move.gear == moveGear(m) &&
            cur.move.curvature == moveSteer(m) * kappa)
          continue;
      }
      // To contact, and stopped halfway: the way out of a slot often needs
      // room on both sides of the next move.
      for (const double fraction : {1.0, 0.5}) {
        const Node& at = nodes[static_cast<std::size_t>(n)];
        const double free = at.free_m[static_cast<std::size_t>(m)];
        Segment move = moveAt(from, m);
        move.length_m = fraction * free;
        if (move.length_m < config.min_move_m) continue;
        const Pose2 to = move.end();
        if (!seen.insert(key(to)).second) continue;
        const bool capped = fraction == 1.0 && free >= limit(m);
        nodes.push_back(makeNode(move, capped, to, n, at.depth + 1));
        const int id = static_cast<int>(nodes.size()) - 1;
        if (isOpen(nodes.back(), to)) {
          out.push_back(chain(id));
          if (static_cast<int>(out.size()) >= config.max_results) return out;
        } else {
          open.emplace(priority(nodes.back(), to), id);
        }
      }
    }
  }
  if (out.empty())
    if (Path fine = latticeEscape(world, pose, config, deadline); !fine.empty()) out.push_back(std::move(fine));
  return out;
}

}  // namespace hypark
