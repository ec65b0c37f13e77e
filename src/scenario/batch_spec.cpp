#include "scenario/batch_spec.h"

namespace hypark {

namespace {

// Calls `f(value)` for each value of `values`, or once with `fallback` when empty.
template <typename T, typename F>
void each(const std::vector<T>& values, const T& fallback, F&& f) {
  if (values.empty()) {
    f(fallback);
    return;
  }
  for (const T& v : values) f(v);
}

}  // namespace

std::vector<LotFamilyParams> expandFamily(const LotFamilyGrid& g, std::uint64_t seed) {
  std::vector<LotFamilyParams> out;
  const LotFamilyParams d;
  each(g.layout, d.layout, [&](const std::string& layout) {
    each(g.rows, d.rows, [&](int rows) {
      each(g.spaces_per_row, d.spaces_per_row, [&](int spaces) {
        each(g.space_width_m, d.space_width_m, [&](double width) {
          each(g.space_length_m, d.space_length_m, [&](double length) {
            each(g.aisle_width_m, d.aisle_width_m, [&](double aisle) {
              each(g.occupancy, d.occupancy, [&](double occupancy) {
                each(g.goal_space, d.goal_space, [&](int goal) {
                  each(g.maneuver, d.maneuver, [&](const std::string& maneuver) {
                    each(g.traffic_per_hour, d.traffic_per_hour, [&](double traffic) {
                      each(g.traffic_direction, d.traffic_direction, [&](const std::string& direction) {
                        each(g.arrivals_per_hour, d.arrivals_per_hour, [&](double arrivals) {
                          each(g.simulated_s, d.simulated_s, [&](double simulated) {
                            each(g.mean_stay_s, d.mean_stay_s, [&](double stay) {
                              out.push_back({layout, rows, spaces, width, length, aisle, occupancy, goal, maneuver,
                                             traffic, direction, seed, arrivals, simulated, stay});
                            });
                          });
                        });
                      });
                    });
                  });
                });
              });
            });
          });
        });
      });
    });
  });
  return out;
}

}  // namespace hypark
