#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scenario/lot_family.h"
#include "scenario/planner_settings.h"

namespace hypark {

/// A family of generated lots: each list holds the values of one parameter
/// (empty: the generator's default); the family is every combination.
struct LotFamilyGrid {
  std::string name;
  std::vector<std::string> layout;
  std::vector<int> rows, spaces_per_row, goal_space;
  std::vector<double> space_width_m, space_length_m, aisle_width_m, occupancy, traffic_per_hour;
  std::vector<std::string> maneuver, traffic_direction;
  std::vector<double> arrivals_per_hour, simulated_s, mean_stay_s;  ///< whole_lot
};

/// A planner configuration of a batch, by name.
struct BatchConfig {
  std::string name;
  PlannerSettings planner;
  std::vector<std::string> extra_args;  ///< more `hypark run` flags
};

/// What `hypark batch SPEC.pbtxt` is asked to run. Paths are as the reader
/// resolved them (relative to the spec's folder).
struct BatchSpec {
  std::vector<std::string> scenarios;  ///< after glob expansion, sorted
  std::vector<LotFamilyGrid> families;
  std::vector<std::uint64_t> seeds{1};
  std::vector<BatchConfig> configs{BatchConfig{"default", {}, {}}};
  int jobs{1};
  double time_limit_s{300.0};
  std::string output;
};

/// Every parameter combination of a family, in a fixed order (the first
/// list varies slowest), each with `seed` set.
std::vector<LotFamilyParams> expandFamily(const LotFamilyGrid& grid, std::uint64_t seed);

}  // namespace hypark
