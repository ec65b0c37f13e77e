#pragma once

#include <cstdint>
#include <string>

namespace hypark {

/// The parameters of a generated parking-lot scenario (tools/generate_lot,
/// `hypark batch` families). In-class values are the defaults.
struct LotFamilyParams {
  std::string layout{"perpendicular"};  ///< perpendicular, angled (45°) or parallel (roadside)
  int rows{2};                          ///< rows of spaces along the aisle (1 or 2)
  int spaces_per_row{10};
  double space_width_m{2.6};  ///< across the space (parallel: the lot length along the kerb)
  double space_length_m{5.3};
  double aisle_width_m{6.5};        ///< free width between the rows' space ends (parallel: two lanes' width)
  double occupancy{0.7};            ///< fraction of the other spaces taken, in [0, 1] (whole_lot: of all, at t = 0)
  int goal_space{-1};               ///< the goal's index among all spaces, -1: chosen from the seed
  std::string maneuver{"park_in"};  ///< park_in, park_out or whole_lot (every car of the lot, no ego)
  double traffic_per_hour{0.0};     ///< passing vehicles per hour on the aisle or street
  /// parallel: "opposite" (traffic on the other direction's lane) or "same"
  /// (a second lane in the ego's direction, traffic on it passing the ego).
  /// The aisle layouts are one-way: only "opposite", the default, is accepted.
  std::string traffic_direction{"opposite"};
  std::uint64_t seed{1};  ///< which spaces are taken, which is the goal, traffic times
  // whole_lot only (the other maneuvers refuse values other than these defaults):
  double arrivals_per_hour{120.0};  ///< mean rate of the cars arriving to park (a Poisson process)
  double simulated_s{1200.0};       ///< the simulated time the arrivals and departures span
  double mean_stay_s{600.0};        ///< how long an arriving car stands, on average
};

/// What the generator wrote.
struct GeneratedScenario {
  std::string dir;               ///< holds scenario.pbtxt and the SUMO files
  std::string name;              ///< e.g. "perpendicular_r2_s10_occ0.70_seed3"
  bool expected_solvable{true};  ///< false when the parameters make the goal unreachable on purpose
  std::string why_unsolvable;    ///< e.g. "aisle narrower than the car's turning needs"
};

}  // namespace hypark
