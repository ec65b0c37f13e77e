#include "plan/trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hypark {

namespace {

// Speed profile of one stretch of length L: from v0 to a stop, peak at most
// vmax, |acceleration| = a. Phases: (brake or accelerate) to the peak, cruise,
// brake to zero.
struct Profile {
  double v0{0}, vpeak{0}, a{1};
  double t1{0}, t2{0}, t3{0};  // ends of the three phases
  double s1{0}, s2{0}, length{0};

  Profile(double length_m, double v0_mps, double vmax, double accel) : v0(v0_mps), a(accel), length(length_m) {
    if (v0 * v0 / (2 * a) > length + 1e-9)
      throw std::invalid_argument("the initial speed " + std::to_string(v0) +
                                  " m/s cannot be braked to a stop within " + std::to_string(length) + " m");
    // Faster than the limit: brake to it first. Otherwise the highest peak
    // that still stops in time: (v² − v0²)/2a + v²/2a = L.
    vpeak = v0 >= vmax ? vmax : std::min(vmax, std::sqrt(a * length + 0.5 * v0 * v0));
    const double d1 = std::abs(vpeak * vpeak - v0 * v0) / (2 * a);
    const double d3 = vpeak * vpeak / (2 * a);
    const double cruise = std::max(0.0, length - d1 - d3);
    t1 = std::abs(vpeak - v0) / a;
    t2 = t1 + (vpeak > 0 ? cruise / vpeak : 0.0);
    t3 = t2 + vpeak / a;
    s1 = d1;
    s2 = d1 + cruise;
  }
  double duration() const { return t3; }
  // (distance, speed) at time t in [0, t3].
  std::pair<double, double> at(double t) const {
    if (t <= t1) {
      const double sgn = vpeak >= v0 ? 1.0 : -1.0;
      return {v0 * t + 0.5 * sgn * a * t * t, v0 + sgn * a * t};
    }
    if (t <= t2) return {s1 + vpeak * (t - t1), vpeak};
    const double u = std::min(t, t3) - t2;
    return {std::min(length, s2 + vpeak * u - 0.5 * a * u * u), std::max(0.0, vpeak - a * u)};
  }
};

}  // namespace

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
    tl.profiles.emplace_back(tl.stretches[k].length, k == 0 ? initial_speed_mps : 0.0,
                             lim.speed_mps(tl.stretches[k].gear), lim.accel_mps2);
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
