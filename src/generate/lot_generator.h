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
/// maneuver not park_in / park_out / whole_lot, traffic_per_hour not in [0, 36000],
/// traffic_direction not opposite / same, or same with an aisle layout;
/// whole_lot with layout parallel or a goal_space; arrivals_per_hour not in
/// [0, 3600], simulated_s not in [300, 86400] s, mean_stay_s not in
/// [10, 86400] s, or one of these three not its default for another maneuver
/// (which would ignore it). The message starts with the field and names the value.
void validateLotFamilyParams(const LotFamilyParams& p);

/// The readable name of the scenario of `p`: layout, rows, spaces, occupancy,
/// maneuver, then only what differs from LotFamilyParams' defaults (goal,
/// traffic, traffic direction, sizes), then the seed; whole_lot adds its
/// arrival rate, simulated time and mean stay after the maneuver, e.g.
/// "perpendicular_r2_s10_occ0.70_park_in_t120_seed3",
/// "perpendicular_r2_s20_occ0.50_whole_lot_arr120_sim1200_stay600_t60_seed1",
/// "parallel_r1_s6_occ0.50_park_in_t500_same_w6.5_l2.4_seed1". Different parameters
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
/// - parallel: a two-way street of aisle_width_m/2 lanes (traffic_direction
///   opposite: one per direction; same: two in the ego's direction, its lane
///   0 at the kerb and lane 1 left of it, and one the other way) with
///   roadside lots (roadsideCapacity = spaces_per_row): space_width_m is the lot length
///   along the kerb, space_length_m the depth of the strip (the parkingArea's
///   width) up to the kerb. The lot length is rounded to 1/64 m (family.txt
///   gives the value used): SUMO 1.15 skips a roadside lot whose position
///   sum is not exact in binary. Row 0 lies right of the eastbound lane 0, row 1 right
///   of the westbound one; the ego uses lane 0 of its goal's row's direction,
///   traffic the other direction's lane (opposite) or lane 1 of the ego's
///   direction (same). SUMO fills roadside lots in order, so every free lot
///   before the last taken one gets a "keeper" car that parks until all cars
///   are in, then leaves (farthest along its lane first, one per second) and
///   arrives 3 m past its lot.
/// Occupancy: round(occupancy * (spaces - 1)) of the other spaces are taken
/// (SplitMix64 from the seed); goal_space -1: the goal is chosen from the seed.
/// `<space>` lots are listed as in the hand-written scenarios: (park_out) the
/// ego's space, the occupied spaces, the free ones; one parked car departs per
/// taken lot, 0.1 s apart. park_in: the ego departs standing on the aisle
/// (street) 9 m (13 m) before the goal; park_out: it starts parked in the
/// goal (stop of take-over + 17 s), exit_to is its lane 12 m past the goal
/// and its route goes on to an exit edge (parallel: the street's end).
/// traffic_per_hour > 0: a steady flow, one vehicle every 3600 /
/// traffic_per_hour s at a seeded phase (within one headway, at most 60 s).
/// Aisle layouts: from the aisle's start, from 2 s plus the phase after the
/// ego's start (park_out: its take-over), so it comes up behind the ego.
/// parallel: from the street's start on the lane above; it runs before the
/// ego starts (which is delayed by one headway plus the traffic's travel
/// time to the goal), so its first vehicle passes the goal within the
/// headway before the start and the ego meets steady traffic.
///
/// expected_solvable is false (with the reason) only when the maneuver is
/// impossible for sure: the ego's goal footprint (park_out: its parked pose),
/// its start on the aisle (park_in) or its exit_to pose overlaps a kerb or a
/// parked car (rectangles: parked_car 4.5 x 1.8 m, parked_car_large 4.8 x 1.9 m).
/// E.g. a space narrower than (car width + parked car width) / 2 next to a
/// taken one, a parallel lot shorter than the car after a taken lot, a strip
/// shallower than the car, a perpendicular space that puts a goal facing the
/// aisle over the kerb, an aisle narrower than the car between cars that face
/// it. Tight but not provably impossible lots (narrow aisles, spaces barely
/// wider than the car) stay expected_solvable: hypark often solves them.
///
/// whole_lot (perpendicular and angled layouts): no ego and no goal; every
/// car of the lot is an ego_car that hypark's whole-lot mode drives
/// (scenario.pbtxt: managed_parking_areas "lot", the one parkingArea that
/// holds every space, seed, boundary). An entrance road of 60 m ("entry",
/// x = -60..0) leads to the aisle, so 80 m of an arriving car's route lie
/// before the first space (a 30 m take-over distance and a queue of ten).
/// SUMO 1.15 stops every car at the parkingArea's end, level with the first
/// space (x = 20), and moves it into the first free lot in the listed order:
/// the spaces taken at the start, then the free ones nearest the entrance
/// first. round(occupancy * spaces) spaces are taken at t = 0 by cars
/// park_000... (departPos stop, route aisle exit); arr_000... depart from the
/// entrance's start (route entry aisle exit) with a stop of their stay; the
/// times, stays and which cars leave are lot_schedule.h's scheduleWholeLot
/// (seeded from the seed). A car that stays to the end gets a 100000 s stop.
/// traffic_per_hour: a flow from the entrance down the aisle to the exit,
/// from 2 s plus a seeded phase after the first arrival time. The .sumocfg
/// ends 60 s after simulated_s (a car held up on its way out still reaches
/// the exit). family.txt adds the schedule's figures: parked_at_start,
/// arrivals, arrivals_dropped, departures, parked_at_end, peak_occupancy and
/// when, sim_end_s. expected_solvable is false only when two cars cannot
/// stand side by side in the first two spaces or one overlaps a kerb.
///
/// Throws InputError (validateLotFamilyParams) for bad parameters and
/// std::runtime_error naming the folder, file or tool when the folder cannot
/// be created, a file cannot be written, or netconvert fails.
GeneratedScenario generateLotScenario(const LotFamilyParams& p, const std::string& out_dir);

}  // namespace hypark
