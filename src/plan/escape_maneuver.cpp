#include "plan/escape_maneuver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <queue>
#include <set>
#include <thread>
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

// The move search (see the header).
std::vector<Path> moveEscapes(const CollisionWorld& world, const Pose2& pose, const EscapeConfig& config,
                              Deadline deadline, int& expansions) {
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
    return nd.room_m >= config.max_move_m &&
           world.clearanceBelow(at, config.open_clearance_m) >= config.open_clearance_m;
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
  for (expansions = 0; !open.empty() && expansions < config.max_expansions; ++expansions) {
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
  return out;
}

// ---- The stroke search (see the header) ----

// Runs in one gear.
int strokeCount(const Path& p) {
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) n += i == 0 || p.segments()[i].gear != p.segments()[i - 1].gear;
  return n;
}

// The steers of a stroke's pieces: full left, straight, full right.
constexpr std::array<double, 3> kSteers{1.0, 0.0, -1.0};
// Where a two-piece stroke changes steer: after this share of the first arc's free length.
constexpr std::array<double, 2> kSplits{0.5, 1.0};
// A piece shorter than this would only make a near copy of a one-piece stroke.
constexpr double kMinPiece_m = 0.01;
/// A stroke count's poses are split among threads only in shares of at least
/// this many (an expansion costs ~0.3-2 ms; a thread's start far less).
constexpr std::size_t kMinNodesPerShare = 4;
// Bisections of the step after freeLength_m's last free sample: 1/8 of a step
// (2 mm on a full-lock arc at the 2 cm margin) is left short of contact.
constexpr int kContactBisections = 3;

// How far `s` can be driven before contact, at most s.length_m. Any length up
// to the next sample after freeLength_m's last free one is collision-free by
// collides(const Segment&) when its end pose is, since that check samples the
// same poses up to there: so the step is bisected on the end pose.
double contactLength(const CollisionWorld& world, const Segment& s) {
  const double free = world.freeLength_m(s);
  if (free >= s.length_m || (free == 0.0 && world.collides(s.start))) return free;
  double lo = free, hi = std::min(s.length_m, free + world.sampleStep_m(s.curvature));
  for (int i = 0; i < kContactBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    (world.collides(s.poseAt(mid)) ? hi : lo) = mid;
  }
  return lo;
}

/// Breadth-first search over whole strokes, each driven until contact.
class StrokeSearch {
 public:
  StrokeSearch(const CollisionWorld& world, const Pose2& start, const EscapeConfig& config)
      : world_(&world),
        start_(start),
        config_(config),
        kappa_(world.car().maxCurvature()),
        max_arc_m_(std::min(config.max_move_m, 0.5 * std::numbers::pi / kappa_)) {}  // a quarter turn at most

  std::vector<Path> run(Deadline deadline, int& expansions) {
    expansions = 0;
    if (isOpen(start_)) return {};
    seen_.insert(cell(start_));
    // Two roots: the first stroke may be driven in either gear.
    std::vector<int> level;
    for (const Gear g : {Gear::Forward, Gear::Reverse}) {
      nodes_.push_back(Node{.gear = opposite(g), .end = start_});
      level.push_back(static_cast<int>(nodes_.size()) - 1);
    }
    bool stopped = false;
    for (int strokes = 1; strokes <= config_.max_strokes && !level.empty() && !stopped; ++strokes) {
      // As many of this level's poses as the budget leaves, the rest not:
      // counted in work, so where it stops does not depend on the threads.
      const std::size_t budget = static_cast<std::size_t>(std::max(0, config_.max_stroke_expansions - expansions));
      const std::size_t count = std::min(level.size(), budget);
      stopped = count < level.size();
      if (deadline.passed()) break;
      expansions += static_cast<int>(count);
      std::vector<Node> children = expandLevel(level, count, deadline);
      if (deadline.passed()) stopped = true;
      // Poses turned furthest from the start heading claim their cell first
      // and fill the beam: in a slot that is the progress towards getting out.
      std::vector<double> turn(children.size());
      std::vector<std::size_t> order(children.size());
      for (std::size_t i = 0; i < children.size(); ++i) {
        turn[i] = std::abs(normalizeAngle(children[i].end.theta - start_.theta));
        order[i] = i;
      }
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return turn[a] > turn[b]; });
      std::vector<int> next, open;
      for (const std::size_t i : order) {
        const Node& c = children[i];
        const bool kept = static_cast<int>(next.size()) < config_.stroke_beam_width;
        if (seen_.count(cell(c.end))) continue;
        const bool is_open = isOpen(c.end);
        if (!kept && !is_open) continue;
        seen_.insert(cell(c.end));
        nodes_.push_back(c);
        (is_open ? open : next).push_back(static_cast<int>(nodes_.size()) - 1);
      }
      if (!open.empty()) return paths(std::move(open));
      level = std::move(next);
    }
    return {};
  }

 private:
  struct Node {
    std::array<Segment, 2> pieces{};  // the stroke that reached this pose (none at a root)
    int piece_count{0};
    int parent{-1};
    double length_m{0.0};      // driven from the start
    Gear gear{Gear::Forward};  // of that stroke; the next one is driven in the other
    Pose2 end;
  };
  using Cell = std::tuple<long, long, long>;

  Cell cell(const Pose2& p) const {
    return {std::lround(p.x / config_.stroke_grid_m), std::lround(p.y / config_.stroke_grid_m),
            std::lround(normalizeAngle(p.theta) / config_.stroke_grid_rad)};
  }
  Segment piece(const Pose2& from, double steer, Gear gear, double length_m) const {
    return Segment{.start = from, .length_m = length_m, .curvature = steer * kappa_, .gear = gear};
  }
  // A piece of `steer` from `from`, driven until contact.
  Segment toContact(const Pose2& from, double steer, Gear gear) const {
    Segment s = piece(from, steer, gear, steer == 0.0 ? config_.max_move_m : max_arc_m_);
    s.length_m = contactLength(*world_, s);
    return s;
  }
  bool isOpen(const Pose2& p) const {
    if (world_->clearanceBelow(p, config_.open_clearance_m) < config_.open_clearance_m) return false;
    for (const Gear g : {Gear::Forward, Gear::Reverse})
      for (const double steer : kSteers)
        if (toContact(p, steer, g).length_m >= config_.max_move_m) return true;
    return false;
  }

  // The children of the first `count` nodes of `level`, in the order one
  // thread expanding them one after the other gives: expanding a node reads
  // only the nodes and cells kept so far, so the shares run side by side.
  std::vector<Node> expandLevel(const std::vector<int>& level, std::size_t count, const Deadline& deadline) const {
    const std::size_t shares = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(1, config_.threads)), 1,
                                                       std::max<std::size_t>(1, count / kMinNodesPerShare));
    std::vector<std::vector<Node>> parts(shares);
    auto run = [&](std::size_t share) {
      for (std::size_t i = count * share / shares; i < count * (share + 1) / shares; ++i) {
        if (deadline.passed()) return;  // the safety stop; the search ends after this level
        expand(level[i], parts[share]);
      }
    };
    std::vector<std::thread> helpers;
    for (std::size_t share = 1; share < shares; ++share) helpers.emplace_back(run, share);
    run(0);
    for (std::thread& t : helpers) t.join();
    std::vector<Node> children;
    for (std::vector<Node>& part : parts) children.insert(children.end(), part.begin(), part.end());
    return children;
  }

  // Appends the strokes out of node n that are at least min_move_m long and
  // end in a cell not reached with fewer strokes.
  void expand(int n, std::vector<Node>& children) const {
    const Node& from = nodes_[static_cast<std::size_t>(n)];
    const Gear gear = opposite(from.gear);
    auto add = [&](const Segment& a, const Segment* b) {
      const double length = a.length_m + (b ? b->length_m : 0.0);
      if (length < config_.min_move_m) return;
      Node c{.pieces = {a, b ? *b : Segment{}},
             .piece_count = b ? 2 : 1,
             .parent = n,
             .length_m = from.length_m + length,
             .gear = gear,
             .end = (b ? *b : a).end()};
      if (!seen_.count(cell(c.end))) children.push_back(c);
    };
    for (const double steer : kSteers) {
      const Segment first = toContact(from.end, steer, gear);
      add(first, nullptr);
      if (steer == 0.0) continue;
      for (const double split : kSplits) {
        Segment head = first;
        head.length_m *= split;
        if (head.length_m < kMinPiece_m) continue;
        // A prefix of a free piece is free when its end pose is (see contactLength).
        if (split < 1.0 && world_->collides(head.end())) continue;
        const Segment tail = toContact(head.end(), -steer, gear);
        if (tail.length_m >= kMinPiece_m) add(head, &tail);
      }
    }
  }

  // The strokes to each open node, shortest first, at most max_results.
  std::vector<Path> paths(std::vector<int> open) const {
    std::stable_sort(open.begin(), open.end(), [&](int a, int b) {
      return nodes_[static_cast<std::size_t>(a)].length_m < nodes_[static_cast<std::size_t>(b)].length_m;
    });
    if (static_cast<int>(open.size()) > config_.max_results) open.resize(static_cast<std::size_t>(config_.max_results));
    std::vector<Path> out;
    for (const int id : open) {
      std::vector<Segment> segs;
      for (int i = id; nodes_[static_cast<std::size_t>(i)].parent >= 0;
           i = nodes_[static_cast<std::size_t>(i)].parent) {
        const Node& nd = nodes_[static_cast<std::size_t>(i)];
        for (int k = nd.piece_count - 1; k >= 0; --k) segs.push_back(nd.pieces[static_cast<std::size_t>(k)]);
      }
      std::reverse(segs.begin(), segs.end());
      out.emplace_back(std::move(segs));
    }
    return out;
  }

  const CollisionWorld* world_;
  Pose2 start_;
  EscapeConfig config_;
  double kappa_;
  double max_arc_m_;
  std::vector<Node> nodes_;
  std::set<Cell> seen_;  // cells of the poses kept, over all stroke counts
};

}  // namespace

std::vector<Path> escapeManeuvers(const CollisionWorld& world, const Pose2& pose, const EscapeConfig& config,
                                  Deadline deadline, EscapeStats* stats) {
  EscapeStats spent;
  std::vector<Path> out = moveEscapes(world, pose, config, deadline, spent.move_expansions);
  int fewest = config.max_strokes + 1;
  for (const Path& p : out) fewest = std::min(fewest, strokeCount(p));
  if (out.empty() || fewest > config.stroke_search_above) {
    EscapeConfig bounded = config;
    bounded.max_strokes = std::min(config.max_strokes, fewest - 1);
    if (std::vector<Path> strokes = StrokeSearch(world, pose, bounded).run(deadline, spent.stroke_expansions);
        !strokes.empty())
      out = std::move(strokes);
  }
  if (stats) *stats = spent;
  return out;
}

}  // namespace hypark
