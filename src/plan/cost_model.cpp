#include "plan/cost_model.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace hypark {

// The rationale of each preset, in seconds (README, "The cost"): with the
// default limits forward driving takes 0.5 s/m, reverse 1 s/m, and a cusp's
// own standstill about 2 s (braking, 0.5 s dwell, starting again). `shortest`
// is geometry alone (length and cusps); `safe` keeps out of the traffic's
// lanes three times as hard as the default.
const std::vector<CostPreset>& costPresets() {
  static const std::vector<CostPreset> presets{
      {"shortest", CostWeights{.time_per_s = 0.0,
                               .length_per_m = 1.0,
                               .cusp = 1.0,
                               .reverse_per_m = 0.0,
                               .smooth_per_inv_m = 0.0,
                               .clearance_per_m = 0.0,
                               .live_lane_per_m = 0.0}},
      {"fewest-reversals", CostWeights{}},
      {"smooth", CostWeights{.time_per_s = 1.0,
                             .length_per_m = 0.1,
                             .cusp = 4.0,
                             .reverse_per_m = 0.1,
                             .smooth_per_inv_m = 5.0,
                             .clearance_per_m = 0.5}},
      {"safe", CostWeights{.time_per_s = 1.0,
                           .length_per_m = 0.1,
                           .cusp = 3.0,
                           .reverse_per_m = 0.1,
                           .smooth_per_inv_m = 0.5,
                           .clearance_per_m = 10.0,
                           .safe_distance_m = 0.6,
                           .live_lane_per_m = 3.0}},
  };
  return presets;
}

CostWeights costPreset(std::string_view name) {
  for (const CostPreset& p : costPresets())
    if (p.name == name) return p.weights;
  throw std::invalid_argument("unknown objective preset '" + std::string(name) + "' (expected one of " +
                              costPresetNameList() + ")");
}

const std::vector<std::string>& costPresetNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const CostPreset& p : costPresets()) n.emplace_back(p.name);
    return n;
  }();
  return names;
}

std::string costPresetNameList(std::string_view default_mark) {
  std::string list;
  for (const CostPreset& p : costPresets()) {
    if (!list.empty()) list += ", ";
    list += p.name;
    if (p.name == kDefaultCostPreset) list += default_mark;
  }
  return list;
}

void validate(const CostWeights& w) {
  auto check = [](const char* name, double v, bool strictly_positive) {
    if (!std::isfinite(v) || v < 0.0 || (strictly_positive && v == 0.0)) {
      std::ostringstream o;
      o << "cost weight " << name << " must be a finite number " << (strictly_positive ? "> 0" : ">= 0") << ", got "
        << v;
      throw std::invalid_argument(o.str());
    }
  };
  check("w-time", w.time_per_s, false);
  check("w-length", w.length_per_m, false);
  check("w-cusp", w.cusp, false);
  check("w-reverse", w.reverse_per_m, false);
  check("w-smooth", w.smooth_per_inv_m, false);
  check("w-clearance", w.clearance_per_m, false);
  check("safe-distance", w.safe_distance_m, true);
  check("w-live-lane", w.live_lane_per_m, false);
  // Every metre must cost something: it keeps the search's heuristic
  // admissible and every cost positive.
  if (w.time_per_s == 0.0 && w.length_per_m == 0.0)
    throw std::invalid_argument("cost weights w-time and w-length are both 0: one must be > 0");
  w.limits.validate();
}

double costPerMetreLowerBound(const CostWeights& w) {
  return w.length_per_m + w.time_per_s / std::max(w.limits.forward_speed_mps, w.limits.reverse_speed_mps);
}

double segmentCost(const Segment& s, const CostWeights& w) {
  const bool reverse = s.gear == Gear::Reverse;
  // Each metre at the segment's own limit (lower in a turn when the tracked
  // point's speed is capped), as timeParameterize drives it.
  const double v = w.limits.speed_mps(s.gear, s.curvature);
  return s.length_m * (w.length_per_m + (reverse ? w.reverse_per_m : 0.0) + w.time_per_s / v);
}

double endCost(Gear g, const CostWeights& w) {
  return w.time_per_s * w.limits.speed_mps(g) / (2.0 * w.limits.accel_mps2);
}

double cuspCost(Gear before, Gear after, const CostWeights& w) {
  if (before == after) return 0.0;
  return w.cusp + endCost(before, w) + w.time_per_s * w.limits.cusp_dwell_s + endCost(after, w);
}

double jointCost(const Segment& before, const Segment& after, const CostWeights& w) {
  return cuspCost(before.gear, after.gear, w) + w.smooth_per_inv_m * std::abs(after.curvature - before.curvature);
}

namespace {

// clearancePenalty's sum, abandoned (nullopt) as soon as `exceeds` holds for
// the penalty so far: the sum only grows, so the caller's total would too.
template <class Exceeds>
std::optional<double> clearancePenaltyUntil(const Segment& s, const CostWeights& w, const ClearanceFn& clearance,
                                            double spacing_m, double body_radius_m, const Exceeds& exceeds) {
  if (w.clearance_per_m == 0.0 || !clearance || s.length_m == 0.0) return 0.0;
  const int n = std::max(1, static_cast<int>(std::ceil(s.length_m / spacing_m)));
  const double ds = s.length_m / n;
  const double lipschitz = 1.0 + std::abs(s.curvature) * body_radius_m;
  // Midpoint rule: each sample stands for the interval of length ds around it.
  double sum = 0.0;
  for (int i = 0; i < n;) {
    const double d = clearance(s.poseAt((i + 0.5) * ds));
    const double term = std::max(0.0, 1.0 - d / w.safe_distance_m);
    sum += term;
    if (term > 0.0 && exceeds(w.clearance_per_m * sum * ds)) return std::nullopt;
    int skip = 1;
    if (body_radius_m >= 0.0 && d > w.safe_distance_m) {
      // Samples up to (d − safe)/lipschitz further on still have d ≥ safe.
      skip = std::max(1, static_cast<int>(std::floor((d - w.safe_distance_m) / (lipschitz * ds))));
    }
    i += skip;
  }
  return w.clearance_per_m * sum * ds;
}

// The `exceeds` of an unbounded cost: never abandoned, and nothing is spent
// on estimates.
struct Never {
  constexpr bool operator()(double) const { return false; }
};

// motionCost, abandoned (nullopt) as soon as `exceeds` holds for an estimate
// of the finished sum: the sum so far, the penalty of the segment being
// sampled so far, and the driving terms (segments and joints) still to come.
// Every term is non-negative, so the finished sum is at least the estimate
// up to rounding (the estimate adds in another order); `exceeds` allows for
// that. When nothing is abandoned the sum is motionCost's, bit for bit.
template <class Exceeds>
std::optional<double> motionCostUntil(const Path& p, const CostWeights& w, const CostWorld& world,
                                      const Exceeds& exceeds) {
  constexpr bool kBounded = !std::is_same_v<Exceeds, Never>;
  const auto& segs = p.segments();
  // still[i]: the driving terms of the segments after i and their joints.
  std::vector<double> still(kBounded ? segs.size() + 1 : 0, 0.0);
  if constexpr (kBounded)
    for (std::size_t i = segs.size(); i-- > 1;)
      still[i - 1] = still[i] + segmentCost(segs[i], w) + jointCost(segs[i - 1], segs[i], w);
  double c = 0.0;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const double seg = segmentCost(segs[i], w);
    const auto clear =
        clearancePenaltyUntil(segs[i], w, world.clearance, 0.1, world.body_radius_m, [&](double partial) {
          if constexpr (kBounded) return exceeds(c + seg + partial + still[i]);
          return false;
        });
    if (!clear) return std::nullopt;
    c += seg + (*clear + liveLanePenalty(segs[i], w, world.live_lanes, kLiveLaneSpacing_m, world.body_radius_m));
    if (i > 0) c += jointCost(segs[i - 1], segs[i], w);
    if constexpr (kBounded)
      if (exceeds(c + still[i])) return std::nullopt;
  }
  return c;
}

// Whether an estimate of a cost shows it at `cap` or above, allowing for the
// rounding by which the estimate may exceed the cost (a relative 1e-9 is
// about 10^6 times what a sum of 10^4 terms can lose).
bool surelyReaches(double estimate, double cap) { return estimate >= cap + 1e-9 * (1.0 + std::abs(cap)); }

}  // namespace

double clearancePenalty(const Segment& s, const CostWeights& w, const ClearanceFn& clearance, double spacing_m,
                        double body_radius_m) {
  return *clearancePenaltyUntil(s, w, clearance, spacing_m, body_radius_m, Never{});
}

double liveLanePenalty(const Segment& s, const CostWeights& w, const LaneReachFn& reach, double spacing_m,
                       double body_radius_m) {
  if (w.live_lane_per_m == 0.0 || !reach || s.length_m == 0.0) return 0.0;
  const int n = std::max(1, static_cast<int>(std::ceil(s.length_m / spacing_m)));
  const double ds = s.length_m / n;
  const double lipschitz = 1.0 + std::abs(s.curvature) * body_radius_m;
  // Midpoint rule, as clearancePenalty: each sample stands for ds around it.
  double sum = 0.0;
  for (int i = 0; i < n;) {
    const LaneReach r = reach(s.poseAt((i + 0.5) * ds));
    if (r.depth_m > 0.0) sum += 1.0 + r.depth_m / kLiveLaneDepthScale_m;
    int skip = 1;
    // No body point moves more than lipschitz·ds per sample: the samples
    // before the gap can close are outside every lane too.
    if (body_radius_m >= 0.0 && r.depth_m == 0.0 && r.gap_m > 0.0)
      skip = static_cast<int>(std::clamp(std::floor(r.gap_m / (lipschitz * ds)), 1.0, static_cast<double>(n)));
    i += skip;
  }
  return w.live_lane_per_m * sum * ds;
}

double worldPenalty(const Segment& s, const CostWeights& w, const CostWorld& world) {
  return clearancePenalty(s, w, world.clearance, 0.1, world.body_radius_m) +
         liveLanePenalty(s, w, world.live_lanes, kLiveLaneSpacing_m, world.body_radius_m);
}

double motionCost(const Path& p, const CostWeights& w, const CostWorld& world) {
  return *motionCostUntil(p, w, world, Never{});
}

double pathCost(const Path& p, const CostWeights& w, const CostWorld& world) {
  if (p.empty()) return 0.0;
  return endCost(p.segments().front().gear, w) + motionCost(p, w, world) + endCost(p.segments().back().gear, w);
}

std::optional<double> motionCostBelow(const Path& p, const CostWeights& w, const CostWorld& world, double cap,
                                      double added) {
  const auto motion =
      motionCostUntil(p, w, world, [&](double estimate) { return surelyReaches(estimate + added, cap); });
  if (!motion || *motion + added >= cap) return std::nullopt;
  return motion;
}

std::optional<double> pathCostBelow(const Path& p, const CostWeights& w, const CostWorld& world, double cap) {
  if (p.empty()) return 0.0 < cap ? std::optional<double>(0.0) : std::nullopt;
  const double first = endCost(p.segments().front().gear, w), last = endCost(p.segments().back().gear, w);
  auto total = [&](double motion) { return first + motion + last; };
  const auto motion =
      motionCostUntil(p, w, world, [&](double estimate) { return surelyReaches(total(estimate), cap); });
  if (!motion || total(*motion) >= cap) return std::nullopt;
  return total(*motion);
}

}  // namespace hypark
