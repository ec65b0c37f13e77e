#pragma once

namespace hypark {

/// Exit statuses of the hypark command line (documented in the README).
enum ExitCode : int {
  kExitOk = 0,           ///< solved / succeeded
  kExitBadInput = 1,     ///< a file, field or flag value is broken (one-line message on stderr)
  kExitNotSolved = 2,    ///< the input was fine but no maneuver was found
  kExitOutputError = 3,  ///< an output (log, picture) could not be written
  /// `hypark run`: the simulation failed under the run (status error: SUMO
  /// failed in a step, the ego left the simulation, the simulation ended
  /// before the maneuver finished); the outcome is in the log.
  kExitSimulationError = 4,
  /// A part of the installation is missing or cannot be started: the
  /// `hypark` front found no `hypark-sumo` (the SUMO commands) beside it.
  kExitNotInstalled = 5,
  /// `hypark merge`: runs of the spec are in none of the given shards (the
  /// message names them); nothing is written unless --allow-partial.
  kExitIncompleteMerge = 6,
};

/// Stopped by a signal (SIGINT, SIGTERM): `hypark run` and `hypark batch`
/// exit with 128 + the signal's number, as a shell reports a killed process.
inline constexpr int kExitSignalBase = 128;

}  // namespace hypark
