#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hypark::bench {

/// One planner run on one problem with one seed, as measured (a CSV row).
struct RunRow {
  std::string problem;
  std::string family;
  std::string planner;
  std::uint32_t seed{0};
  double budget_ms{0.0};
  bool solved{false};  ///< the planner returned a path
  /// The path passed hypark's independent checker (tests/support/path_checker):
  /// continuous, curvature within the limit, footprint collision-free every
  /// checker_spacing_m, start and goal exact.
  bool checker_ok{false};
  std::string checker_failure;
  double wall_ms{0.0};
  double length_m{0.0};
  int cusps{0};
  double reverse_length_m{0.0};
  double min_clearance_m{0.0};
  double rs_bound_m{0.0};  ///< obstacle-free Reeds–Shepp distance, start to goal
  /// Time to drive the path at hypark's default speed model (TrajectoryLimits),
  /// the same for every planner's path.
  double duration_s{0.0};
  double min_stroke_m{0.0};  ///< the shortest run in one gear
  std::string note;

  /// A usable result: a path that passed the checker.
  bool success() const { return solved && checker_ok; }
};

/// Per problem and planner, over its seeds: success counts and the medians
/// (and p95 of wall time) over the successful runs only.
struct PlannerSummary {
  std::string problem;
  std::string family;
  std::string planner;
  int runs{0};
  int solved{0};
  int checker_failures{0};  ///< returned a path that failed the checker
  int successes{0};
  double median_ms{0.0}, p95_ms{0.0};
  double median_length_m{0.0}, median_cusps{0.0}, median_reverse_m{0.0}, median_clearance_m{0.0};
  double median_length_ratio{0.0};  ///< length / Reeds–Shepp bound
  double median_duration_s{0.0};
  double rs_bound_m{0.0};
  double best_length_m{0.0};
};

/// Summaries in the order problems and planners first appear in `rows`.
std::vector<PlannerSummary> summarize(const std::vector<RunRow>& rows);

/// The CSV header line and one row (RFC 4180 quoting of text fields).
std::string csvHeader();
std::string csvLine(const RunRow& r);

/// The rows of a runs.csv that csvHeader/csvLine wrote. Throws
/// std::runtime_error "FILE:LINE: ..." for another header or a broken row.
std::vector<RunRow> readCsvRows(const std::string& path);

}  // namespace hypark::bench
