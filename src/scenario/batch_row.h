#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "scenario/lot_family.h"

namespace hypark {

/// One run of a batch and its result: a row of results.csv (and of
/// results.pb). The outcome fields are those of `hypark run --json`.
struct BatchRow {
  int index{0};             ///< position in the batch's full, deterministic run list
  std::string run_id;       ///< stable key of the run (what resume and merge match on)
  std::string scenario;     ///< scenario folder, or the generated scenario's name
  std::string family;       ///< the generator family's name, "" for a listed scenario
  std::optional<LotFamilyParams> params;  ///< the family parameters of a generated scenario
  bool expected_solvable{true};
  std::uint64_t seed{1};
  std::string config;       ///< the planner configuration's name
  std::string status;       ///< a run status, or "crashed" (signal in reason) or "timeout"
  std::string reason;
  double plan_ms{0.0};
  double length_m{0.0};
  int cusps{0};
  double maneuver_s{0.0};
  double duration_s{0.0};   ///< the first plan's time-parameterized duration
  double final_pos_err_m{0.0};
  double final_heading_err_deg{0.0};
  double min_clearance_m{0.0};
  int collisions_hypark{0};
  int collisions_sumo{0};
  double yield_s{0.0};
  int replans{0};
  double lane_blocked_s{0.0};
  double wall_s{0.0};       ///< wall time of the child process
  std::int64_t max_rss_kb{0};  ///< the child's peak resident memory in KiB (getrusage's ru_maxrss), 0 when unknown
  std::string log_file;     ///< relative to the output folder
};

}  // namespace hypark
