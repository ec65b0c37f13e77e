#include "collision/moving_vehicle.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hypark {

namespace {

// Projection interval of a footprint on the unit axis (ax, ay).
std::pair<double, double> project(const Footprint& f, double ax, double ay) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Point2& p : f) {
    const double d = p.x * ax + p.y * ay;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return {lo, hi};
}

bool separatedAlongSidesOf(const Footprint& a, const Footprint& b, double margin) {
  for (std::size_t i = 0; i < 2; ++i) {  // a rectangle has two distinct side directions
    const double ex = a[i + 1].x - a[i].x, ey = a[i + 1].y - a[i].y;
    const double n = std::hypot(ex, ey);
    if (n == 0.0) continue;
    const double ax = -ey / n, ay = ex / n;
    const auto [alo, ahi] = project(a, ax, ay);
    const auto [blo, bhi] = project(b, ax, ay);
    if (blo > ahi + margin || alo > bhi + margin) return true;
  }
  return false;
}

}  // namespace

bool footprintsOverlap(const Footprint& a, const Footprint& b, double margin_m) {
  return !separatedAlongSidesOf(a, b, margin_m) && !separatedAlongSidesOf(b, a, margin_m);
}

double MovingVehicle::travel_m(double t) const {
  const double v = std::hypot(vx_mps, vy_mps);
  double d = v * t;
  if (accel_mps2 > 0 && max_speed_mps > v) {
    const double t_up = (max_speed_mps - v) / accel_mps2;
    d = t <= t_up ? v * t + 0.5 * accel_mps2 * t * t
                  : v * t_up + 0.5 * accel_mps2 * t_up * t_up + max_speed_mps * (t - t_up);
  }
  return std::min(d, max_travel_m);
}

std::optional<std::string> firstConflict(const std::vector<Footprint>& ego_upcoming,
                                         const std::vector<MovingVehicle>& others, double horizon_s, double sample_s,
                                         double margin_m) {
  const int samples = std::max(1, static_cast<int>(std::ceil(horizon_s / sample_s)));
  for (const MovingVehicle& v : others) {
    // Along its heading: the footprint's long axis, pointing the way it moves.
    double ux = v.footprint[1].x - v.footprint[0].x, uy = v.footprint[1].y - v.footprint[0].y;
    const double n = std::hypot(ux, uy);
    ux = n > 0 ? ux / n : 0.0;
    uy = n > 0 ? uy / n : 0.0;
    for (int k = 0; k <= samples; ++k) {
      const double t = std::min(horizon_s, k * sample_s);
      const double d = v.travel_m(t);
      Footprint at = v.footprint;
      for (Point2& p : at) p = {p.x + ux * d, p.y + uy * d};
      for (const Footprint& e : ego_upcoming)
        if (footprintsOverlap(e, at, margin_m)) return v.id;
      if (d >= v.max_travel_m || (v.vx_mps == 0.0 && v.vy_mps == 0.0 && v.accel_mps2 == 0.0))
        break;  // it goes no farther
    }
  }
  return std::nullopt;
}

}  // namespace hypark
