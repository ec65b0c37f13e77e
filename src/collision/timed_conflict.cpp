#include "collision/timed_conflict.h"

#include <algorithm>
#include <cmath>

namespace hypark {

namespace {

/// Positions along a vehicle's route are sampled this close; half of it is
/// added to the lateral margin so that nothing between two samples is missed.
constexpr double kAlongSpacing_m = 0.5;

/// A vehicle's route as a polyline with its length at every vertex.
class RouteLine {
 public:
  RouteLine(const MovingVehicle& v) {
    const Point2 rear{0.5 * (v.footprint[0].x + v.footprint[3].x), 0.5 * (v.footprint[0].y + v.footprint[3].y)};
    const Point2 front{0.5 * (v.footprint[1].x + v.footprint[2].x), 0.5 * (v.footprint[1].y + v.footprint[2].y)};
    length_m_ = std::hypot(front.x - rear.x, front.y - rear.y);
    width_m_ = std::hypot(v.footprint[2].x - v.footprint[1].x, v.footprint[2].y - v.footprint[1].y);
    points_.push_back(front);
    for (const Point2& p : v.route)
      if (std::hypot(p.x - points_.back().x, p.y - points_.back().y) > 1e-6) points_.push_back(p);
    if (points_.size() == 1) {  // straight along its heading
      const double n = std::max(length_m_, 1e-9);
      points_.push_back({front.x + (front.x - rear.x) / n, front.y + (front.y - rear.y) / n});
    }
    cumulative_.push_back(0.0);
    for (std::size_t i = 1; i < points_.size(); ++i)
      cumulative_.push_back(cumulative_.back() +
                            std::hypot(points_[i].x - points_[i - 1].x, points_[i].y - points_[i - 1].y));
  }

  /// The footprint with its front `d` metres along the route, its axis along the route there.
  Footprint footprintAt(double d) const {
    std::size_t i = 1;
    while (i + 1 < points_.size() && cumulative_[i] < d) ++i;
    const Point2& a = points_[i - 1];
    const Point2& b = points_[i];
    const double seg = cumulative_[i] - cumulative_[i - 1];
    const double ux = (b.x - a.x) / seg, uy = (b.y - a.y) / seg;
    const double along = d - cumulative_[i - 1];  // past the last vertex: straight on
    const Point2 f{a.x + ux * along, a.y + uy * along};
    const double hw = 0.5 * width_m_, l = length_m_;
    // Counter-clockwise from rear-right, as CarModel::footprint.
    return {Point2{f.x - ux * l + uy * hw, f.y - uy * l - ux * hw},
            {f.x + uy * hw, f.y - ux * hw},
            {f.x - uy * hw, f.y + ux * hw},
            {f.x - ux * l - uy * hw, f.y - uy * l + ux * hw}};
  }

  double length_m() const { return length_m_; }
  double width_m() const { return width_m_; }

 private:
  std::vector<Point2> points_;
  std::vector<double> cumulative_;
  double length_m_{0.0};
  double width_m_{0.0};
};

double circumradius(const Footprint& f) {
  const Point2 c = footprintCentre(f);
  double r = 0.0;
  for (const Point2& p : f) r = std::max(r, std::hypot(p.x - c.x, p.y - c.y));
  return r;
}

/// Around a standing hypark car: what the footprints may be off by.
constexpr double kStandingMargin_m = 0.05;

/// The other car's planned footprints from `from_s` to `to_s` (and the one
/// it stands at after its plan ends, when that lies in the window).
template <typename Visit>
void plannedBetween(const std::vector<TimedFootprint>& planned, double from_s, double to_s, Visit visit) {
  for (const TimedFootprint& f : planned) {
    if (f.t_s > to_s) return;
    if (f.t_s >= from_s || &f == &planned.back()) visit(f.footprint);
  }
}

/// A car on its own timed plan meets the ego's footprint at ego time t when
/// any of its footprints over [t - margin, t + margin] does; its current one
/// counts for every t (it may be held where it is).
std::optional<TimedConflict> plannedConflict(const std::vector<TimedFootprint>& ego, const MovingVehicle& v,
                                             const PredictionMargins& m, double margin) {
  const double slack = 2 * m.ego_time_s;
  // A car that stands (one footprint) is where it is: no prediction to
  // allow for, only the footprints themselves (the ego's plan keeps its own
  // clearance to it), as a parked car in the static world.
  if (v.planned.size() == 1) margin = kStandingMargin_m;
  for (const TimedFootprint& e : ego) {
    bool hit = footprintsOverlap(e.footprint, v.planned.front().footprint, margin);
    if (!hit)
      plannedBetween(v.planned, e.t_s - slack, e.t_s + slack,
                     [&](const Footprint& f) { hit = hit || footprintsOverlap(e.footprint, f, margin); });
    if (hit) return TimedConflict{v.id, e.t_s};
  }
  return std::nullopt;
}

}  // namespace

std::pair<double, double> travelInterval(const MovingVehicle& v, double t, const PredictionMargins& m) {
  const double speed = std::hypot(v.vx_mps, v.vy_mps);
  const double nominal = std::min(speed * t, v.max_travel_m);
  const double spread = m.along_base_m + m.speed_share * speed * t + 0.5 * m.accel_mps2 * t * t;
  const double lower = std::max(0.0, nominal - spread);
  const double upper = std::min(std::max(nominal + spread, v.travel_m(t)), v.max_travel_m);
  return {lower, std::max(lower, upper)};
}

std::optional<TimedConflict> firstTimedConflict(const std::vector<TimedFootprint>& ego,
                                                const std::vector<MovingVehicle>& others, const PredictionMargins& m) {
  std::optional<TimedConflict> first;
  const double margin = m.lateral_m + 0.5 * kAlongSpacing_m;
  for (const MovingVehicle& v : others) {
    if (!v.planned.empty()) {
      if (auto c = plannedConflict(ego, v, m, margin); c && (!first || c->t_s < first->t_s)) first = c;
      continue;
    }
    const RouteLine route(v);
    const double v_radius = 0.5 * std::hypot(route.length_m(), route.width_m());
    for (const TimedFootprint& e : ego) {
      if (first && e.t_s >= first->t_s) break;  // an earlier conflict is known
      const Point2 ec = footprintCentre(e.footprint);
      const double reach = circumradius(e.footprint) + v_radius + margin;
      const auto [lower, upper] = travelInterval(v, std::max(0.0, e.t_s - m.ego_time_s), m);
      const double upper_late = travelInterval(v, e.t_s + m.ego_time_s, m).second;
      const double hi = std::max(upper, upper_late);
      const int n = std::max(1, static_cast<int>(std::ceil((hi - lower) / kAlongSpacing_m)));
      bool hit = false;
      for (int k = 0; k <= n && !hit; ++k) {
        const Footprint at = route.footprintAt(lower + (hi - lower) * k / n);
        const Point2 c = footprintCentre(at);
        if (std::hypot(c.x - ec.x, c.y - ec.y) > reach) continue;
        hit = footprintsOverlap(e.footprint, at, margin);
      }
      if (hit) {
        first = TimedConflict{v.id, e.t_s};
        break;
      }
    }
  }
  return first;
}

}  // namespace hypark
