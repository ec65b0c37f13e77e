#include "core/path_metrics.h"

#include <algorithm>
#include <cmath>

namespace hypark {

int countCusps(const Path& p) {
  int n = 0;
  const auto& segs = p.segments();
  for (std::size_t i = 1; i < segs.size(); ++i) n += segs[i].gear != segs[i - 1].gear ? 1 : 0;
  return n;
}

std::vector<double> strokeLengths(const Path& p) {
  std::vector<double> out;
  const auto& segs = p.segments();
  for (std::size_t i = 0; i < segs.size(); ++i) {
    if (i == 0 || segs[i].gear != segs[i - 1].gear) out.push_back(0.0);
    out.back() += segs[i].length_m;
  }
  return out;
}

bool strokesAtLeast(const Path& p, double min_stroke_m) {
  if (min_stroke_m <= 0.0) return true;
  const std::vector<double> strokes = strokeLengths(p);
  return std::all_of(strokes.begin(), strokes.end(), [&](double s) { return s >= min_stroke_m - 1e-9; });
}

double curvatureJumps(const Path& p) {
  double sum = 0.0;
  const auto& segs = p.segments();
  for (std::size_t i = 1; i < segs.size(); ++i) sum += std::abs(segs[i].curvature - segs[i - 1].curvature);
  return sum;
}

PathMetrics computeMetrics(const Path& p, const ClearanceFn& clearance, double clearance_spacing_m) {
  PathMetrics m;
  for (const Segment& s : p.segments()) {
    m.length_m += s.length_m;
    if (s.gear == Gear::Reverse) m.reverse_length_m += s.length_m;
    m.max_abs_curvature = std::max(m.max_abs_curvature, std::abs(s.curvature));
  }
  m.cusps = countCusps(p);
  m.smoothness = curvatureJumps(p);
  const std::vector<double> strokes = strokeLengths(p);
  if (!strokes.empty()) m.min_stroke_m = *std::min_element(strokes.begin(), strokes.end());
  if (clearance && !p.empty())
    for (const PathSample& smp : p.sample(clearance_spacing_m))
      m.min_clearance_m = std::min(m.min_clearance_m, clearance(smp.pose));
  return m;
}

}  // namespace hypark
