#include "plan/path_shortcut.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "plan/line_arc_line.h"
#include "plan/reeds_shepp.h"

namespace hypark {

namespace {

// The path cut into pieces at most `spacing` long; state i is where piece i
// starts (state pieces.size() is the end).
std::vector<Segment> cutIntoPieces(const Path& p, double spacing) {
  std::vector<Segment> pieces;
  for (const Segment& seg : p.segments()) {
    const int n = std::max(1, static_cast<int>(std::ceil(seg.length_m / spacing)));
    for (int k = 0; k < n; ++k) {
      const double a = seg.length_m * k / n, b = seg.length_m * (k + 1) / n;
      pieces.push_back(
          Segment{.start = seg.poseAt(a), .length_m = b - a, .curvature = seg.curvature, .gear = seg.gear});
    }
  }
  return pieces;
}

// A shortcut must gain at least this much (the cost's unit is the second): a
// near-tie between two shortcuts would otherwise be decided by rounding, and
// the same problem moved to 1e10 m would shortcut differently. Two samplings
// of one stretch's clearance differ by up to ~2e-3 s on 50 m, so a smaller
// margin lets sampling noise pass for a gain (and a moved problem's rounding
// decide it); 10 ms of a maneuver is nothing a driver would notice.
constexpr double kMinGain = 1e-2;
// Pose probes before the full check: a coarse pass drops most candidates that
// cut through something, a finer one most that graze a thin divider between
// the coarse poses (each such graze cost a full check of ~1 ms, and on an
// angled lot they took the whole check budget).
constexpr double kCoarseProbe_m = 0.5, kFineProbe_m = 0.2;

// Whether two motions are one curve: the same gears, curvatures and lengths,
// segment by segment once continuations are merged. Between two states on a
// straight or a turn the shortest curves are often the stretch itself, and
// line-arc-line and Reeds-Shepp often find the same one. Such a candidate
// can only "gain" the difference between two samplings of its clearance
// (~1e-3 s on a 45 m stretch, just over kMinGain) and would spend a full
// check and a whole-path cost to learn that, again and again.
//
// "The same" is to 0.1 mm and 1e-6 /m: far above the rounding of computing
// one curve two ways, and far above the ~2e-6 m by which a problem moved to
// 1e10 m is rounded, so such a move does not flip the verdict.
bool sameMotion(const Path& a, const Path& b) {
  constexpr double kLengthTol_m = 1e-4, kCurvatureTol = 1e-6;
  const Path ma = mergeContinuations(a), mb = mergeContinuations(b);
  if (ma.size() != mb.size()) return false;
  for (std::size_t k = 0; k < ma.size(); ++k) {
    const Segment &x = ma.segments()[k], &y = mb.segments()[k];
    if (x.gear != y.gear || std::abs(x.curvature - y.curvature) > kCurvatureTol ||
        std::abs(x.length_m - y.length_m) > kLengthTol_m)
      return false;
  }
  return true;
}

}  // namespace

ShortcutOutcome shortcutPath(const Path& path, const CollisionWorld& world, const CostWeights& w,
                             const CostWorld& world_cost, const ShortcutConfig& config, Deadline deadline) {
  ShortcutOutcome out;
  const double rmin = world.car().minTurningRadius_m();
  out.path = path;
  out.cost = pathCost(path, w, world_cost);
  if (path.empty()) return out;
  const double per_m = costPerMetreLowerBound(w);
  const CostWorld lanes = withoutClearance(world_cost);

  bool improved = true;
  while (improved && out.candidates < config.max_candidates && out.probed < config.max_probed && !deadline.passed()) {
    improved = false;
    const std::vector<Segment> pieces = cutIntoPieces(out.path, config.state_spacing_m);
    const int n = static_cast<int>(pieces.size());
    // piece_cost[k]: piece k with its world terms; prefix[i]: cost from
    // state 0 to state i (pieces and the joints between them).
    std::vector<double> piece_cost(static_cast<std::size_t>(n));
    std::vector<double> prefix(static_cast<std::size_t>(n) + 1, 0.0);
    for (int k = 0; k < n; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      piece_cost[ku] = motionCost(Path({pieces[ku]}), w, world_cost);
      prefix[ku + 1] = prefix[ku] + piece_cost[ku] + (k > 0 ? jointCost(pieces[ku - 1], pieces[ku], w) : 0.0);
    }
    auto before = [&](int i, const Segment& first) {  // the joint into a stretch that starts at state i
      return i > 0 ? jointCost(pieces[static_cast<std::size_t>(i) - 1], first, w) : endCost(first.gear, w);
    };
    auto after = [&](int j, const Segment& last) {  // the joint out of a stretch that ends at state j
      return j < n ? jointCost(last, pieces[static_cast<std::size_t>(j)], w) : endCost(last.gear, w);
    };
    for (int i = 0; i + 2 <= n && !improved; ++i) {
      const Pose2 pa = pieces[static_cast<std::size_t>(i)].start;
      for (int j = n; j >= i + 2 && !improved; --j) {
        if (out.candidates >= config.max_candidates || out.probed >= config.max_probed) break;
        const Pose2 pb = j < n ? pieces[static_cast<std::size_t>(j)].start : out.path.end();
        // The stretch as driven now, with its joints at both ends.
        const double current = prefix[static_cast<std::size_t>(j)] - prefix[static_cast<std::size_t>(i) + 1] +
                               piece_cost[static_cast<std::size_t>(i)] +
                               before(i, pieces[static_cast<std::size_t>(i)]) +
                               after(j, pieces[static_cast<std::size_t>(j) - 1]);
        if (per_m * std::hypot(pb.x - pa.x, pb.y - pa.y) >= current - kMinGain) continue;  // no curve can be cheaper
        std::vector<Path> candidates;
        for (const Gear g : {Gear::Forward, Gear::Reverse})
          if (auto m = lineArcLine(pa, pb, g, rmin)) candidates.push_back(std::move(*m));
        if (Path rs = reedsSheppShortest(pa, pb, rmin); !rs.empty()) candidates.push_back(std::move(rs));
        for (std::size_t ci = 0; ci < candidates.size(); ++ci) {
          const Path& c = candidates[ci];
          ++out.candidates;
          const Segment& first = c.segments().front();
          const Segment& last = c.segments().back();
          const double joints = before(i, first) + after(j, last);
          // Cheaper even before the world terms? Then with the live lanes
          // (no check needed), before clearance (which needs one)?
          if (motionCost(c, w) + joints >= current - kMinGain) continue;
          if (lanes.live_lanes && motionCost(c, w, lanes) + joints >= current - kMinGain) continue;
          if (sameMotion(c, Path(std::vector<Segment>(pieces.begin() + i, pieces.begin() + j)))) continue;
          if (std::any_of(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(ci),
                          [&](const Path& earlier) { return sameMotion(c, earlier); }))
            continue;
          std::vector<Segment> segs(pieces.begin(), pieces.begin() + i);
          segs.insert(segs.end(), c.segments().begin(), c.segments().end());
          segs.insert(segs.end(), pieces.begin() + j, pieces.end());
          Path candidate = mergeContinuations(Path(std::move(segs)));
          if (!strokesAtLeast(candidate, config.min_stroke_m)) continue;
          // Most cheaper connections cut through something: a few pose
          // checks drop them before the full check.
          ++out.probed;
          if (world.probeCollides(c, kCoarseProbe_m) || world.probeCollides(c, kFineProbe_m)) continue;
          ++out.checks;
          // Priced by its stretch (clearance may eat the gain; the sampling
          // stops once it has), then the exact cost of the whole path only
          // for a likely improvement.
          if (world.collides(c)) continue;
          if (!motionCostBelow(c, w, world_cost, current - kMinGain, joints)) continue;
          const std::optional<double> cost = pathCostBelow(candidate, w, world_cost, out.cost - kMinGain);
          if (!cost) continue;
          out.path = std::move(candidate);
          out.cost = *cost;
          ++out.improvements;
          improved = true;
          break;
        }
      }
    }
  }
  return out;
}

}  // namespace hypark
