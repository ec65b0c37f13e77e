#include "plan/trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hypark {

namespace {

// One phase of a speed profile: constant acceleration `acc` from speed `v0`
// at time t0 and distance s0 (both from the stretch's start).
struct Phase {
  double t0{0}, s0{0}, v0{0}, acc{0}, duration{0};
};

// Speed profile of one stretch (segments in one gear) of total length
// `length`, from v0 to a stop. The stretch is cut into runs of segments with
// the same speed limit; a knot speed is chosen at every run boundary (a
// backward pass: slow enough to brake into the next runs and to the stop; a
// forward pass: no faster than accelerating from the start allows), and each
// run is a trapezoid between its two knot speeds: (brake or accelerate) to
// its peak, cruise, brake. With one limit all along this is the trapezoid
// from v0 to a stop with peak min(limit, √(a·L + v0²/2)).
struct Profile {
  std::vector<Phase> phases;
  double length{0};

  Profile(const std::vector<double>& run_lengths, const std::vector<double>& run_limits, double v0, double a) {
    for (const double l : run_lengths) length += l;
    if (v0 * v0 / (2 * a) > length + 1e-9)
      throw std::invalid_argument("the initial speed " + std::to_string(v0) +
                                  " m/s cannot be braked to a stop within " + std::to_string(length) + " m");
    const std::size_t n = run_lengths.size();
    std::vector<double> w(n + 1, 0.0);  // knot speeds
    for (std::size_t k = n; k-- > 1;)
      w[k] =
          std::min(std::min(run_limits[k - 1], run_limits[k]), std::sqrt(w[k + 1] * w[k + 1] + 2 * a * run_lengths[k]));
    w[0] = v0;
    for (std::size_t k = 1; k < n; ++k) {
      const double before = w[k - 1] * w[k - 1], reach = 2 * a * run_lengths[k - 1];
      // No faster than accelerating allows; no slower than braking allows
      // (a start above the limits: it brakes from v0 all the way).
      w[k] = std::max(std::min(w[k], std::sqrt(before + reach)), std::sqrt(std::max(0.0, before - reach)));
    }
    double t = 0.0, s = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double from = w[k], to = w[k + 1], limit = run_limits[k], l = run_lengths[k];
      // Above the limit (braking from the start speed): brake to it, or all
      // the way to the next knot. Otherwise the highest peak that still
      // reaches the next knot: (v² − from²)/2a + (v² − to²)/2a = l.
      const double peak =
          from >= limit ? std::max(limit, to) : std::min(limit, std::sqrt(a * l + 0.5 * (from * from + to * to)));
      const double d1 = std::abs(peak * peak - from * from) / (2 * a);
      const double d3 = (peak * peak - to * to) / (2 * a);
      const double cruise = std::max(0.0, l - d1 - d3);
      phases.push_back({t, s, from, peak >= from ? a : -a, std::abs(peak - from) / a});
      t += phases.back().duration;
      phases.push_back({t, s + d1, peak, 0.0, peak > 0 ? cruise / peak : 0.0});
      t += phases.back().duration;
      phases.push_back({t, s + d1 + cruise, peak, -a, (peak - to) / a});
      t += phases.back().duration;
      s += l;
    }
  }
  double duration() const { return phases.back().t0 + phases.back().duration; }
  // (distance, speed) at time t in [0, duration].
  std::pair<double, double> at(double t) const {
    std::size_t i = 0;
    while (i + 1 < phases.size() && t > phases[i].t0 + phases[i].duration) ++i;
    const Phase& p = phases[i];
    const double u = std::min(t, p.t0 + p.duration) - p.t0;
    return {std::min(length, p.s0 + p.v0 * u + 0.5 * p.acc * u * u), std::max(0.0, p.v0 + p.acc * u)};
  }
};

}  // namespace

double TrajectoryLimits::speed_mps(Gear g, double curvature) const {
  const double v = speed_mps(g);
  if (!std::isfinite(tracked_speed_mps)) return v;
  // The tracked point, d ahead on the axis, moves at v·√(1 + (κd)²).
  const double kd = curvature * tracked_point_m;
  return std::min(v, tracked_speed_mps / std::sqrt(1.0 + kd * kd));
}

Pose2 poseAlong(const Path& path, double s_m) {
  if (path.empty()) return {};
  double s0 = 0.0;
  for (const Segment& seg : path.segments()) {
    if (s_m <= s0 + seg.length_m) return seg.poseAt(std::max(0.0, s_m - s0));
    s0 += seg.length_m;
  }
  return path.end();
}

void TrajectoryLimits::validate() const {
  auto positive = [](const char* what, double v) {
    if (!std::isfinite(v) || v <= 0) throw std::invalid_argument(std::string(what) + " must be > 0");
  };
  positive("forward speed limit", forward_speed_mps);
  positive("reverse speed limit", reverse_speed_mps);
  positive("acceleration limit", accel_mps2);
  if (!std::isfinite(cusp_dwell_s) || cusp_dwell_s < 0) throw std::invalid_argument("cusp dwell must be >= 0");
  if (!std::isfinite(tracked_point_m)) throw std::invalid_argument("tracked point distance must be finite");
  if (std::isnan(tracked_speed_mps) || tracked_speed_mps <= 0)
    throw std::invalid_argument("tracked point speed limit must be > 0");
}

namespace {

// Stretches between cusps: [first segment, end segment).
struct Stretch {
  std::size_t first, end;
  double s0, length;
  Gear gear;
};

// When each stretch is driven: stretch k runs over [begin_k, begin_k +
// duration_k], then a dwell.
struct Timeline {
  std::vector<Stretch> stretches;
  std::vector<Profile> profiles;
  std::vector<double> begin;
  double total{0.0};
};

Timeline timelineOf(const Path& path, const TrajectoryLimits& lim, double initial_speed_mps) {
  lim.validate();
  if (!std::isfinite(initial_speed_mps) || initial_speed_mps < 0)
    throw std::invalid_argument("initial speed must be >= 0");
  Timeline tl;
  const auto& segs = path.segments();
  double s0 = 0.0;
  for (std::size_t i = 0; i < segs.size();) {
    Stretch st{i, i, s0, 0.0, segs[i].gear};
    while (st.end < segs.size() && segs[st.end].gear == st.gear) st.length += segs[st.end++].length_m;
    s0 += st.length;
    i = st.end;
    tl.stretches.push_back(st);
  }
  double t = 0.0;
  for (std::size_t k = 0; k < tl.stretches.size(); ++k) {
    const Stretch& st = tl.stretches[k];
    std::vector<double> run_lengths, run_limits;
    for (std::size_t i = st.first; i < st.end; ++i) {
      const double limit = lim.speed_mps(st.gear, segs[i].curvature);
      if (!run_limits.empty() && run_limits.back() == limit) {
        run_lengths.back() += segs[i].length_m;
      } else {
        run_lengths.push_back(segs[i].length_m);
        run_limits.push_back(limit);
      }
    }
    tl.profiles.emplace_back(run_lengths, run_limits, k == 0 ? initial_speed_mps : 0.0, lim.accel_mps2);
    tl.begin.push_back(t);
    t += tl.profiles.back().duration() + (k + 1 < tl.stretches.size() ? lim.cusp_dwell_s : 0.0);
  }
  if (!tl.stretches.empty()) tl.total = tl.begin.back() + tl.profiles.back().duration();
  return tl;
}

}  // namespace

double maneuverDuration_s(const Path& path, const TrajectoryLimits& limits, double initial_speed_mps) {
  return timelineOf(path, limits, initial_speed_mps).total;
}

Trajectory timeParameterize(const Path& path, const TrajectoryLimits& lim, double dt_s, double initial_speed_mps) {
  if (!std::isfinite(dt_s) || dt_s <= 0) throw std::invalid_argument("time step must be > 0");
  const Timeline tl = timelineOf(path, lim, initial_speed_mps);
  const auto& stretches = tl.stretches;
  Trajectory out;
  if (stretches.empty()) {
    out.points.push_back({0.0, path.start(), initial_speed_mps, Gear::Forward, 0.0});
    return out;
  }
  const double total = tl.total;
  auto sampleAt = [&](double time) {
    std::size_t k = 0;
    while (k + 1 < stretches.size() && time >= tl.begin[k + 1]) ++k;
    const double local = std::min(time - tl.begin[k], tl.profiles[k].duration());  // a dwell holds the stretch's end
    const auto [ds, v] = tl.profiles[k].at(local);
    const double s = stretches[k].s0 + ds;
    return TrajectoryPoint{time, poseAlong(path, s), v, stretches[k].gear, s};
  };
  const auto steps = static_cast<long>(std::floor(total / dt_s));
  for (long i = 0; i <= steps; ++i) out.points.push_back(sampleAt(static_cast<double>(i) * dt_s));
  // The end exactly, at the end time (unless a sample already fell on it).
  TrajectoryPoint last{total, path.end(), 0.0, stretches.back().gear, path.length()};
  if (out.points.back().t_s < total - 1e-12)
    out.points.push_back(last);
  else
    out.points.back() = last;
  return out;
}

Trajectory brakeAlong(const Path& path, double speed_mps, double accel_mps2, double dt_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0) throw std::invalid_argument("time step must be > 0");
  if (!std::isfinite(accel_mps2) || accel_mps2 <= 0) throw std::invalid_argument("braking deceleration must be > 0");
  if (!std::isfinite(speed_mps) || speed_mps < 0) throw std::invalid_argument("speed must be >= 0");
  Trajectory out;
  const Gear gear = path.empty() ? Gear::Forward : path.segments().front().gear;
  double room = 0.0;
  for (const Segment& seg : path.segments()) {
    if (seg.gear != gear) break;
    room += seg.length_m;
  }
  // Where the stretch ends sooner than the braking distance, brake just hard
  // enough to stop at its end (the timed profile was braking there anyway).
  const double a = std::max(accel_mps2, room > 0 ? speed_mps * speed_mps / (2 * room) : accel_mps2);
  const double stop_t = speed_mps / a;
  for (long i = 0;; ++i) {
    const double t = std::min(static_cast<double>(i) * dt_s, stop_t);
    const double s = std::min(room, speed_mps * t - 0.5 * a * t * t);
    const double v = std::max(0.0, speed_mps - a * t);
    out.points.push_back({static_cast<double>(i) * dt_s, poseAlong(path, s), t >= stop_t ? 0.0 : v, gear, s});
    if (t >= stop_t) break;
  }
  return out;
}

}  // namespace hypark
