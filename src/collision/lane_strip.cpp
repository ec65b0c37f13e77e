#include "collision/lane_strip.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/polygon.h"

namespace hypark {

namespace {

constexpr std::size_t kMaxCorners = 12;
// A convex polygon clipped by the four sides of a piece gains at most one corner per side.
constexpr std::size_t kClipCapacity = kMaxCorners + 4;
// A clipped part smaller than this (m²) is a footprint that only touches the
// strip: rounding leaves a sliver of about 1e-17 m² there, and a real overlap
// of 1e-12 m² is a micrometre for a metre.
constexpr double kTouchArea_m2 = 1e-12;
constexpr double kInf = std::numeric_limits<double>::infinity();

Point2 operator-(const Point2& a, const Point2& b) { return {a.x - b.x, a.y - b.y}; }
double dot(const Point2& a, const Point2& b) { return a.x * b.x + a.y * b.y; }

/// A small convex polygon on the stack: the footprint and its clipped parts.
struct Poly {
  std::array<Point2, kClipCapacity> p;
  std::size_t n{0};
};

/// The part of `in` with g·q <= h (Sutherland–Hodgman, one side).
Poly clip(const Poly& in, const Point2& g, double h) {
  Poly out;
  for (std::size_t i = 0; i < in.n; ++i) {
    const Point2& a = in.p[i];
    const Point2& b = in.p[(i + 1) % in.n];
    const double fa = dot(g, a) - h, fb = dot(g, b) - h;
    if (fa <= 0.0) out.p[out.n++] = a;
    if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) {
      const double t = fa / (fa - fb);
      out.p[out.n++] = {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    }
  }
  return out;
}

double signedArea2(const Poly& poly) {
  double a2 = 0.0;
  for (std::size_t i = 0; i < poly.n; ++i) {
    const Point2& a = poly.p[i];
    const Point2& b = poly.p[(i + 1) % poly.n];
    a2 += a.x * b.y - a.y * b.x;
  }
  return a2;
}

/// The unit normal of the cut between two pieces: the bisector of their
/// directions. A centreline that turns straight back has none; its piece is
/// cut square (`own`) there.
Point2 cutNormal(const Point2& before, const Point2& after, const Point2& own) {
  const Point2 s{before.x + after.x, before.y + after.y};
  const double len = std::hypot(s.x, s.y);
  return len < 1e-9 ? own : Point2{s.x / len, s.y / len};
}

Point2 unit(const Point2& d) {
  const double len = std::hypot(d.x, d.y);
  return {d.x / len, d.y / len};
}

}  // namespace

void validate(const LaneStrip& lane) {
  auto fail = [&](const std::string& what) { return std::invalid_argument("lane \"" + lane.id + "\": " + what); };
  if (!std::isfinite(lane.half_width_m) || lane.half_width_m <= 0.0) {
    std::ostringstream o;
    o << "half_width_m must be a finite number > 0, got " << lane.half_width_m;
    throw fail(o.str());
  }
  for (std::size_t i = 0; i < lane.centreline.size(); ++i)
    if (!std::isfinite(lane.centreline[i].x) || !std::isfinite(lane.centreline[i].y))
      throw fail("centreline point " + std::to_string(i) + " is not finite");
  std::vector<Point2> distinct = lane.centreline;
  dropRepeatedVertices(distinct, Closure::Open);
  if (distinct.size() < 2)
    throw fail("the centreline needs at least 2 distinct points, got " + std::to_string(distinct.size()));
}

LaneStripSet::LaneStripSet(const std::vector<LaneStrip>& lanes) {
  for (std::size_t l = 0; l < lanes.size(); ++l) {
    std::vector<Point2> c = lanes[l].centreline;
    dropRepeatedVertices(c, Closure::Open);
    if (c.size() < 2) continue;
    const double hw = lanes[l].half_width_m;
    const std::size_t pieces = c.size() - 1;
    for (std::size_t i = 0; i < pieces; ++i) {
      Piece pc;
      pc.lane = l;
      pc.start = c[i];
      pc.u = unit(c[i + 1] - c[i]);
      pc.n = {-pc.u.y, pc.u.x};
      pc.half_width_m = hw;
      pc.m0 = i == 0 ? pc.u : cutNormal(unit(c[i] - c[i - 1]), pc.u, pc.u);
      pc.m1 = i + 1 == pieces ? pc.u : cutNormal(pc.u, unit(c[i + 2] - c[i + 1]), pc.u);
      const Point2 end = c[i + 1] - c[i];
      pc.end_cut = dot(pc.m1, end);
      // Where each cut meets the right (-hw) and left (+hw) edge: on a cut
      // with normal m through o, q = o + t·perp(m) has n·q = n·o + t·(m·u).
      auto corner = [&](const Point2& o, const Point2& m, double side) {
        const double t = (side - dot(pc.n, o)) / dot(m, pc.u);
        return Point2{o.x - t * m.y, o.y + t * m.x};
      };
      pc.corners = {corner({0.0, 0.0}, pc.m0, -hw), corner(end, pc.m1, -hw), corner(end, pc.m1, hw),
                    corner({0.0, 0.0}, pc.m0, hw)};
      pc.box_min = {kInf, kInf};
      pc.box_max = {-kInf, -kInf};
      for (const Point2& q : pc.corners) {
        pc.box_min = {std::min(pc.box_min.x, pc.start.x + q.x), std::min(pc.box_min.y, pc.start.y + q.y)};
        pc.box_max = {std::max(pc.box_max.x, pc.start.x + q.x), std::max(pc.box_max.y, pc.start.y + q.y)};
      }
      pieces_.push_back(pc);
    }
  }
}

LaneReach LaneStripSet::deepestReach(std::span<const Point2> footprint) const {
  if (footprint.size() > kMaxCorners)
    throw std::invalid_argument("a footprint for a lane reach has at most " + std::to_string(kMaxCorners) +
                                " corners, got " + std::to_string(footprint.size()));
  LaneReach out;
  if (pieces_.empty() || footprint.empty()) return out;
  Point2 lo_box{kInf, kInf}, hi_box{-kInf, -kInf};
  for (const Point2& p : footprint) {
    lo_box = {std::min(lo_box.x, p.x), std::min(lo_box.y, p.y)};
    hi_box = {std::max(hi_box.x, p.x), std::max(hi_box.y, p.y)};
  }
  // The footprint's sides, outward (either orientation given).
  Poly f0;
  for (const Point2& q : footprint) f0.p[f0.n++] = q;
  const double orientation = signedArea2(f0) >= 0.0 ? 1.0 : -1.0;

  std::size_t lane = pieces_.front().lane;
  bool over = false;
  double hi = -kInf, lo = kInf;
  auto finishLane = [&] {
    if (over) out.depth_m = std::max(out.depth_m, hi - lo);
    over = false;
    hi = -kInf;
    lo = kInf;
  };
  for (const Piece& pc : pieces_) {
    if (pc.lane != lane) {
      finishLane();
      lane = pc.lane;
    }
    // Apart by the bounding boxes: the cheap answer for most pieces.
    const double box_gap =
        std::max({pc.box_min.x - hi_box.x, lo_box.x - pc.box_max.x, pc.box_min.y - hi_box.y, lo_box.y - pc.box_max.y});
    if (box_gap > 0.0) {
      out.gap_m = std::min(out.gap_m, box_gap);
      continue;
    }
    // Relative to the piece's start: at 1e9 m the products below would lose
    // every digit that matters.
    Poly f;
    for (const Point2& q : footprint) f.p[f.n++] = q - pc.start;
    // Separating axes, the piece's four sides first: across (n), along the
    // cuts (m0, m1).
    double across_lo = kInf, across_hi = -kInf, start_lo = kInf, start_hi = -kInf, end_lo = kInf, end_hi = -kInf;
    for (std::size_t k = 0; k < f.n; ++k) {
      const double a = dot(pc.n, f.p[k]), s = dot(pc.m0, f.p[k]), e = dot(pc.m1, f.p[k]);
      across_lo = std::min(across_lo, a);
      across_hi = std::max(across_hi, a);
      start_lo = std::min(start_lo, s);
      start_hi = std::max(start_hi, s);
      end_lo = std::min(end_lo, e);
      end_hi = std::max(end_hi, e);
    }
    const double hw = pc.half_width_m;
    const double separation = std::max({across_lo - hw, -hw - across_hi, -start_hi, end_lo - pc.end_cut, 0.0});
    if (separation > 0.0) {
      out.gap_m = std::min(out.gap_m, separation);
      continue;
    }
    if (across_lo >= -hw && across_hi <= hw && start_lo >= 0.0 && end_hi <= pc.end_cut) {
      // Wholly on the piece: its own extent across.
      out.gap_m = 0.0;
      over = true;
      hi = std::max(hi, across_hi);
      lo = std::min(lo, across_lo);
      continue;
    }
    Poly part = clip(f, pc.n, hw);
    part = clip(part, {-pc.n.x, -pc.n.y}, hw);
    part = clip(part, {-pc.m0.x, -pc.m0.y}, 0.0);
    part = clip(part, pc.m1, pc.end_cut);
    if (part.n > 0 && std::abs(signedArea2(part)) > 2.0 * kTouchArea_m2) {
      out.gap_m = 0.0;
      over = true;
      for (std::size_t k = 0; k < part.n; ++k) {
        const double across = dot(pc.n, part.p[k]);
        hi = std::max(hi, across);
        lo = std::min(lo, across);
      }
      continue;
    }
    // Touching, or apart along one of the footprint's own sides (for convex
    // shapes one of the two polygons' sides separates them when they are
    // apart).
    double apart = 0.0;
    for (std::size_t k = 0; k < f.n && f.n > 1 && part.n == 0; ++k) {
      const Point2 e = f.p[(k + 1) % f.n] - f.p[k];
      const Point2 outward{orientation * e.y, -orientation * e.x};  // not unit: scaled below, when it separates
      double nearest = kInf;
      for (const Point2& c : pc.corners) nearest = std::min(nearest, dot(outward, c - f.p[k]));
      if (nearest > 0.0) apart = std::max(apart, nearest / std::hypot(e.x, e.y));
    }
    out.gap_m = std::min(out.gap_m, apart);
  }
  finishLane();
  return out;
}

LaneReach laneReach(const LaneStrip& lane, std::span<const Point2> footprint) {
  return LaneStripSet({lane}).deepestReach(footprint);
}

LaneReach deepestReach(const std::vector<LaneStrip>& lanes, std::span<const Point2> footprint) {
  return LaneStripSet(lanes).deepestReach(footprint);
}

double laneIntrusion_m(const LaneStrip& lane, std::span<const Point2> footprint) {
  return laneReach(lane, footprint).depth_m;
}

double deepestIntrusion_m(const std::vector<LaneStrip>& lanes, std::span<const Point2> footprint) {
  return deepestReach(lanes, footprint).depth_m;
}

double deepestIntrusion_m(const std::vector<LaneStrip>& lanes, const CarModel& car, const Pose2& rear_axle) {
  const std::array<Point2, 4> f = car.footprint(rear_axle);
  return deepestIntrusion_m(lanes, f);
}

double deepestIntrusionAlong_m(const std::vector<LaneStrip>& lanes, const CarModel& car, const Path& path,
                               double spacing_m) {
  double deepest = 0.0;
  const LaneStripSet set(lanes);
  if (set.empty()) return deepest;
  for (const PathSample& s : path.sample(spacing_m)) {
    const std::array<Point2, 4> f = car.footprint(s.pose);
    deepest = std::max(deepest, set.deepestReach(f).depth_m);
  }
  return deepest;
}

}  // namespace hypark
