#include "plan/cost_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hypark {

CostWeights costPreset(std::string_view name) {
  if (name == "fewest-reversals") return CostWeights{};
  if (name == "shortest")
    return CostWeights{
        .length_per_m = 1.0, .cusp = 1.0, .reverse_per_m = 0.0, .smooth_per_inv_m = 0.0, .clearance_per_m = 0.0};
  if (name == "smooth")
    return CostWeights{
        .length_per_m = 1.0, .cusp = 10.0, .reverse_per_m = 0.2, .smooth_per_inv_m = 10.0, .clearance_per_m = 0.5};
  if (name == "safe")
    return CostWeights{.length_per_m = 1.0,
                       .cusp = 10.0,
                       .reverse_per_m = 0.5,
                       .smooth_per_inv_m = 0.5,
                       .clearance_per_m = 10.0,
                       .safe_distance_m = 0.6};
  throw std::invalid_argument("unknown objective preset '" + std::string(name) +
                              "' (expected shortest, fewest-reversals, smooth or safe)");
}

const std::vector<std::string>& costPresetNames() {
  static const std::vector<std::string> names{"shortest", "fewest-reversals", "smooth", "safe"};
  return names;
}

void validate(const CostWeights& w) {
  auto check = [](const char* name, double v, bool strictly_positive) {
    if (!std::isfinite(v) || v < 0.0 || (strictly_positive && v == 0.0))
      throw std::invalid_argument(std::string("cost weight ") + name + " must be a finite number " +
                                  (strictly_positive ? "> 0" : ">= 0") + ", got " + std::to_string(v));
  };
  check("w-length", w.length_per_m, true);  // keeps the search's heuristic admissible and costs positive
  check("w-cusp", w.cusp, false);
  check("w-reverse", w.reverse_per_m, false);
  check("w-smooth", w.smooth_per_inv_m, false);
  check("w-clearance", w.clearance_per_m, false);
  check("safe-distance", w.safe_distance_m, true);
}

double segmentCost(const Segment& s, const CostWeights& w) {
  return s.length_m * (w.length_per_m + (s.gear == Gear::Reverse ? w.reverse_per_m : 0.0));
}

double jointCost(const Segment& before, const Segment& after, const CostWeights& w) {
  return (before.gear != after.gear ? w.cusp : 0.0) + w.smooth_per_inv_m * std::abs(after.curvature - before.curvature);
}

double clearancePenalty(const Segment& s, const CostWeights& w, const ClearanceFn& clearance, double spacing_m,
                        double body_radius_m) {
  if (w.clearance_per_m == 0.0 || !clearance || s.length_m == 0.0) return 0.0;
  const int n = std::max(1, static_cast<int>(std::ceil(s.length_m / spacing_m)));
  const double ds = s.length_m / n;
  const double lipschitz = 1.0 + std::abs(s.curvature) * body_radius_m;
  // Midpoint rule: each sample stands for the interval of length ds around it.
  double sum = 0.0;
  for (int i = 0; i < n;) {
    const double d = clearance(s.poseAt((i + 0.5) * ds));
    sum += std::max(0.0, 1.0 - d / w.safe_distance_m);
    int skip = 1;
    if (body_radius_m >= 0.0 && d > w.safe_distance_m) {
      // Samples up to (d − safe)/lipschitz further on still have d ≥ safe.
      skip = std::max(1, static_cast<int>(std::floor((d - w.safe_distance_m) / (lipschitz * ds))));
    }
    i += skip;
  }
  return w.clearance_per_m * sum * ds;
}

double pathCost(const Path& p, const CostWeights& w, const ClearanceFn& clearance, double body_radius_m) {
  double c = 0.0;
  const auto& segs = p.segments();
  for (std::size_t i = 0; i < segs.size(); ++i) {
    c += segmentCost(segs[i], w) + clearancePenalty(segs[i], w, clearance, 0.1, body_radius_m);
    if (i > 0) c += jointCost(segs[i - 1], segs[i], w);
  }
  return c;
}

}  // namespace hypark
