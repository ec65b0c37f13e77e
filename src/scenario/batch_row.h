#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "scenario/lot_family.h"
#include "scenario/lot_outcome.h"
#include "scenario/run_outcome.h"

namespace hypark {

/// Why a run of a batch has no outcome of its own: its process died of a
/// signal, or it overran the batch's time limit and was killed.
enum class RunAbort {
  None,     ///< the run ended by itself: its outcome is what it reported (or an error)
  Crashed,  ///< killed by a signal (named in the reason)
  Timeout,  ///< killed at the time limit
};

/// One run of a batch and its result: a row of results.csv (and of
/// results.pb). `outcome` is what the run printed with `hypark run --json`;
/// around it, what only the batch knows.
struct BatchRow {
  int index{0};                           ///< position in the batch's full, deterministic run list
  std::string run_id;                     ///< stable key of the run (what resume and merge match on)
  std::string scenario;                   ///< scenario folder, or the generated scenario's name
  std::string family;                     ///< the generator family's name, "" for a listed scenario
  std::optional<LotFamilyParams> params;  ///< the family parameters of a generated scenario
  bool expected_solvable{true};
  std::uint64_t seed{1};
  std::string config;  ///< the planner configuration's name
  RunAbort abort{RunAbort::None};
  /// The run's outcome. A run that exited without a readable one is status
  /// error, the reason saying why; an aborted run has only the reason set.
  RunOutcome outcome;
  /// A whole-lot run's lot figures, nothing for a one-ego run. Without the
  /// maneuvers (those are in its log); its status, reason, plan time and
  /// collisions are `outcome`'s (setLotFigures), so that a row read back from
  /// results.csv or results.pb is the row that was written.
  std::optional<LotOutcome> lot;
  double wall_s{0.0};          ///< wall time of the child process
  std::int64_t max_rss_kb{0};  ///< the child's peak resident memory in KiB (getrusage's ru_maxrss), 0 when unknown
  std::string log_file;        ///< relative to the output folder

  /// The status column: "crashed" or "timeout" for an aborted run, else the
  /// outcome's status ("parked", "no_plan", ...).
  std::string status() const;
  /// Sets `abort` and the outcome's status from a status column's text;
  /// false (and the row unchanged) for a text that is neither.
  bool setStatus(std::string_view text);
  /// Takes a whole-lot run's outcome: `lot` gets its figures, `outcome` its
  /// plan time, collisions and a status a user reads like a one-ego run's:
  /// "parked" when the run reached its end and every maneuver succeeded with
  /// no collision; else the run's own status when it stopped early (error,
  /// interrupted); "collision" when a checker saw one; else the status of
  /// the first maneuver that failed (no_plan, blocked, ...), the reason
  /// counting the failures. Cars refused for want of a free space are no
  /// failure (SUMO drove them on): they are counted in the lot figures.
  void setLotOutcome(const LotOutcome& lot);
  /// Sets `lot` to `figures` without maneuvers, its status, reason, plan
  /// time and collisions copied from `outcome`.
  void setLotFigures(LotOutcome figures);
};

}  // namespace hypark
