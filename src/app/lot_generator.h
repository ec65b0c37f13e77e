#pragma once

#include <string>

#include "scenario/lot_family.h"

namespace hypark {

/// The ego every generated lot uses (the "ego_car" vType of the hand-written
/// scenarios): 4.689 m x 1.942 m, wheelbase 2.8 m, overhangs 0.96 / 0.929 m,
/// 43 degrees of steering.
inline constexpr double kLotEgoLength_m = 4.689;
inline constexpr double kLotEgoWidth_m = 1.942;

/// Throws InputError naming the parameter when `p` cannot be generated:
/// layout not perpendicular / angled / parallel, rows not 1 or 2,
/// spaces_per_row not in 2..200, a size not a finite number in (0, 100] m,
/// occupancy not in [0, 1], goal_space not -1 or 0..rows*spaces_per_row-1,
/// maneuver not park_in / park_out, traffic_per_hour not in [0, 36000].
void validateLotFamilyParams(const LotFamilyParams& p);

/// The readable name of the scenario of `p`: layout, rows, spaces, occupancy,
/// maneuver, then only what differs from LotFamilyParams' defaults (goal,
/// traffic, sizes), then the seed, e.g.
/// "perpendicular_r2_s10_occ0.70_park_in_t120_seed3". Different parameters
/// give different names. Validates `p` first.
std::string lotScenarioName(const LotFamilyParams& p);

/// Writes a complete SUMO scenario folder for `hypark run OUT_DIR` from the
/// parameters (creating `out_dir` if needed, overwriting the files it writes):
/// lot.{nod,edg,netccfg,net,add,rou}.xml / .sumocfg (0.1 s steps),
/// scenario.pbtxt and family.txt (every parameter, what the seed chose and the
/// expectation, as "key: value" lines). The same parameters give
/// byte-identical files (netconvert's date line in lot.net.xml is dropped).
///
/// Geometry (net coordinates, x east, y north; "row 0" is the south row, to
/// the right of the eastbound travel direction, "row 1" the north row; spaces
/// are numbered from the west, goal_space = row * spaces_per_row + k):
/// - perpendicular: a one-way eastbound aisle (lane centred on y = 0, width
///   aisle_width_m - 0.5) with the rows' space ends at y = -+aisle_width_m/2;
///   spaces space_width_m along the aisle, space_length_m deep, from x = 20;
///   a kerb 0.35 m behind each row; with one row a kerb faces it across the
///   aisle. Each space faces the aisle or away (seeded); so does the goal.
/// - angled: the same aisle with 45 degree spaces (space_width_m across,
///   space_length_m along the space's axis, pitch space_width_m*sqrt(2));
///   cars drive in forwards along the travel direction (row 0 turning right,
///   row 1 left); the spaces' aisle-side corners are at y = -+aisle_width_m/2.
/// - parallel: a two-way street (two lanes of aisle_width_m/2) with roadside
///   lots (roadsideCapacity = spaces_per_row): space_width_m is the lot length
///   along the kerb, space_length_m the depth of the strip (the parkingArea's
///   width) up to the kerb. Row 0 lies right of the eastbound lane, row 1 right
///   of the westbound one; the ego uses the lane of its goal's row and traffic
///   the other one. SUMO fills roadside lots in order, so every free lot
///   before the last taken one gets a "keeper" car that parks until all cars
///   are in and then leaves (it arrives 5 m past the strip).
/// Occupancy: round(occupancy * (spaces - 1)) of the other spaces are taken
/// (SplitMix64 from the seed); goal_space -1: the goal is chosen from the seed.
/// `<space>` lots are listed as in the hand-written scenarios: (park_out) the
/// ego's space, the occupied spaces, the free ones; one parked car departs per
/// taken lot, 0.1 s apart. park_in: the ego departs standing on the aisle
/// (street) 9 m (13 m) before the goal; park_out: it starts parked in the
/// goal (stop of take-over + 17 s), exit_to is its lane 12 m past the goal
/// and its route goes on to an exit edge (parallel: the street's end).
/// traffic_per_hour > 0: a flow from the aisle's start (parallel: on the
/// other lane) from a seeded 2-6 s after the ego's start.
///
/// expected_solvable is false (with the reason) when the ego cannot fit by
/// the generator's rules: aisle narrower than the car's width + 0.2 m;
/// perpendicular aisle under 4 m, angled aisle under 3 m; perpendicular or
/// angled space narrower than the car's width + 0.2 m; a perpendicular goal
/// facing the aisle whose space is too short to keep the car off the kerb;
/// parallel lot shorter than the car + 0.5 m or strip shallower than the car's
/// width + 0.2 m.
///
/// Throws InputError (validateLotFamilyParams) for bad parameters and
/// std::runtime_error naming the folder, file or tool when the folder cannot
/// be created, a file cannot be written, or netconvert fails.
GeneratedScenario generateLotScenario(const LotFamilyParams& p, const std::string& out_dir);

}  // namespace hypark
