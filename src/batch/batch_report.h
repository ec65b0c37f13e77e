#pragma once

#include <string>
#include <vector>

#include "scenario/batch_row.h"

/// The report of a `hypark batch`: summary.md and SVG plots, computed from the
/// rows alone (pure functions: no processes, no SUMO). Every output is
/// deterministic: groups are sorted by name, numbers have a fixed format.
///
/// Definitions used throughout:
///  - success: status "parked" or "exited";
///  - a run "has an outcome" unless its status is "crashed" or "timeout";
///  - plan time statistics are over runs with an outcome; length, cusps,
///    maneuver time and yield time over successful runs;
///  - median: the middle value of the sorted values, the mean of the two
///    middle ones for an even count;
///  - p95: nearest rank, the ceil(0.95 n)-th smallest of n values;
///  - listed scenarios (empty family) form the family "scenarios".
namespace hypark {

/// summary.md: totals (runs, runs by status, crashed and timeout counts),
/// a table by configuration over all runs, then per family the parameter
/// values that vary and a table by configuration (runs, success rate over all
/// and over expected-solvable runs, plan_ms median and p95, medians of
/// length_m, cusps, maneuver_s and yield_s, collisions of both checkers,
/// crashed, timeout), for a family of whole-lot runs a table by
/// configuration, layout and arrival rate (medians over the seeds of the lot
/// figures, collisions, simulated seconds per wall second), and links to the
/// plots. With `runs_planned` above the
/// number of rows, the totals begin with "partial: N of M runs".
std::string summaryMarkdown(const std::vector<BatchRow>& rows, const std::string& title, int runs_planned = 0);

/// Plan time per configuration: a box (quartiles, whiskers to min and max)
/// over the runs' points, log axis when the values span a decade or more.
/// One `<g class='series' data-config='NAME'>` per configuration.
std::string planTimePlotSvg(const std::vector<BatchRow>& rows);

/// Cusps per configuration over successful runs: a bar at the mean, a
/// whisker from min to max and a mark at the median. One series per config.
std::string cuspsPlotSvg(const std::vector<BatchRow>& rows);

/// Success rate against occupancy for generated scenarios (rows with family
/// parameters), one line per family x configuration
/// (`<g class='series' data-family=... data-config=...>`); a picture saying
/// "no generated scenarios" when there are none.
std::string successVsOccupancySvg(const std::vector<BatchRow>& rows);

/// Aisle blocked time of whole-lot runs (rows with lot figures and family
/// parameters) against the arrival rate: one line per family x
/// configuration x layout (`<g class='series' data-family=...
/// data-config=... data-layout=...>`), a point per rate at the median over
/// the seeds; a picture saying "no whole-lot runs" when there are none.
std::string aisleBlockedVsArrivalsSvg(const std::vector<BatchRow>& rows);

/// Writes summary.md, plot_plan_time.svg, plot_cusps.svg,
/// plot_success_vs_occupancy.svg and plot_aisle_blocked_vs_arrivals.svg into `out_dir` (created if missing), each
/// atomically (writeOutputFile). Throws std::runtime_error naming the file.
void writeBatchReport(const std::vector<BatchRow>& rows, const std::string& out_dir, const std::string& title,
                      int runs_planned = 0);

}  // namespace hypark
