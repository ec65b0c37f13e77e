#include "generate/lot_schedule.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "plan/random.h"

namespace hypark {

namespace {

/// `t_s` on the 0.1 s grid of the simulation, in tenths.
long tenthsOf(double t_s) { return std::lround(t_s * 10.0); }

}  // namespace

std::string scheduledCarId(bool parked_at_start, int number) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%s_%03d", parked_at_start ? "park" : "arr", number);
  return buf;
}

int LotSchedule::occupancyAt(double t_s) const {
  int n = 0;
  for (const ScheduledCar& c : cars)
    if (c.reserved_from_s <= t_s && t_s < c.reserved_until_s) ++n;
  return n;
}

LotSchedule scheduleWholeLot(const LotScheduleParams& p, std::uint64_t seed) {
  if (p.parked_at_start < 0 || p.parked_at_start > p.spaces)
    throw std::invalid_argument("parked_at_start " + std::to_string(p.parked_at_start) + " is not in 0.." +
                                std::to_string(p.spaces));
  Rng rng(seed);
  LotSchedule s;
  const double forever = std::numeric_limits<double>::infinity();
  auto settle = [&](ScheduledCar& c, double until_s) {
    c.leaves = until_s <= p.simulated_s;
    c.reserved_until_s = c.leaves ? until_s : forever;
    if (c.leaves) ++s.departures;
  };
  for (int i = 0; i < p.parked_at_start; ++i) {
    ScheduledCar c;
    c.id = scheduledCarId(true, i);
    c.parked_at_start = true;
    c.depart_ds = i;  // one insertion per 0.1 s step
    c.stay_s = static_cast<double>(tenthsOf(rng.uniform(0.05, 1.5) * p.mean_stay_s)) / 10.0;
    settle(c, static_cast<double>(c.depart_ds) / 10.0 + c.stay_s + p.leave_s);
    s.cars.push_back(c);
  }
  s.peak_occupancy = p.parked_at_start;
  const double rate_per_s = p.arrivals_per_hour / 3600.0, last_s = p.simulated_s - p.approach_s;
  double t = p.first_arrival_s;
  while (rate_per_s > 0.0) {
    t += -std::log(1.0 - rng.uniform(0.0, 1.0)) / rate_per_s;  // exponential gaps: a Poisson process
    if (t > last_s) break;
    // Drawn for every arrival, kept or not, so one dropped car does not change the stays of the others.
    const double stay_s = static_cast<double>(tenthsOf(rng.uniform(0.5, 1.5) * p.mean_stay_s)) / 10.0;
    const long depart_ds = tenthsOf(t);
    const double depart_s = static_cast<double>(depart_ds) / 10.0;
    const int taken = s.occupancyAt(depart_s);
    if (taken >= p.spaces) {
      ++s.arrivals_dropped;
      continue;
    }
    ScheduledCar c;
    c.id = scheduledCarId(false, s.arrivals++);
    c.depart_ds = depart_ds;
    c.stay_s = stay_s;
    c.reserved_from_s = depart_s;
    settle(c, depart_s + p.approach_s + stay_s + p.leave_s);
    s.cars.push_back(c);
    if (taken + 1 > s.peak_occupancy) {
      s.peak_occupancy = taken + 1;
      s.peak_at_s = depart_s;
    }
  }
  return s;
}

}  // namespace hypark
