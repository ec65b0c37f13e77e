#pragma once

#include <string>
#include <vector>

#include "scenario/batch_row.h"

/// results.csv of `hypark batch`: one BatchRow a line, RFC 4180 quoting.
///
/// Columns, in order: index, run_id, scenario, family; the family parameters
/// (LotFamilyParams) layout, rows, spaces_per_row, space_width_m,
/// space_length_m, aisle_width_m, occupancy, goal_space, maneuver,
/// traffic_per_hour, traffic_direction, family_seed (LotFamilyParams::seed, renamed so it cannot
/// be confused with the run's seed), all empty for a listed scenario;
/// expected_solvable, seed, config, status, reason; the outcome fields
/// plan_ms, length_m, cusps, maneuver_s, final_pos_err_m,
/// final_heading_err_deg, min_clearance_m, collisions_hypark,
/// collisions_sumo, yield_s, replans, lane_blocked_s, traffic_delay_s,
/// vehicles_delayed, max_queue, live_lane_intrusion_m, live_lane_s,
/// longest_live_lane_s; wall_s, max_rss_kb
/// (the child's peak RSS), log_file. Then the columns of whole-lot runs,
/// after the others so that those keep their places: the family parameters
/// arrivals_per_hour, simulated_s and mean_stay_s (empty unless the maneuver
/// is whole_lot), and the lot figures (BatchRow::lot, empty for a one-ego
/// run) lot_maneuvers_done, lot_maneuvers_failed, lot_refused,
/// lot_median_maneuver_s, lot_max_maneuver_s, lot_aisle_blocked_s,
/// lot_max_queue, lot_through_delay_s, lot_longest_hold_s, lot_deadlocks,
/// lot_simulated_s, lot_sumo_lane_overlaps. A lot row's plan_ms,
/// collisions_hypark and collisions_sumo are the whole lot's.
///
/// Booleans are `true`/`false`; doubles are written in the shortest form that
/// reads back to the same value (std::to_chars), so a file round-trips exactly.
namespace hypark {

/// The header line, '\n'-terminated.
std::string csvHeader();

/// The names of the columns, in order (what csvHeader joins).
const std::vector<std::string>& csvColumns();

/// One row as a line, '\n'-terminated. A field holding a comma, a quote, CR
/// or LF is quoted, its quotes doubled.
std::string csvRow(const BatchRow& row);

/// The rows of a results.csv text (header first). Rows are appended whole, so
/// a last record without its terminating newline is an interrupted write and
/// is ignored. A malformed record, a wrong header, a wrong column count or a
/// value that does not parse throws InputError "SOURCE:LINE: ..." (LINE: the
/// 1-based line the record starts on). The family parameters are absent when
/// all their columns are empty, the lot figures likewise. A header of only
/// the first 43 columns (results.csv before the whole-lot columns) is read
/// too, the later columns empty.
std::vector<BatchRow> parseCsv(const std::string& text, const std::string& source);

/// parseCsv of the file at `path`; an unreadable file throws InputError.
std::vector<BatchRow> readCsvFile(const std::string& path);

}  // namespace hypark
