#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "collision/obstacle.h"
#include "plan/plan_problem.h"
#include "plan/plan_result.h"
#include "plan/planner_config.h"
#include "scenario/run_observer.h"
#include "scenario/run_outcome.h"
#include "scenario/scenario_spec.h"

namespace hypark {

namespace pb {
class LogRecord;
}  // namespace pb

/// Version of the log layout (LogRecord stream of proto/hypark.proto). Bump it
/// when a change makes old readers misread new logs; readers refuse newer ones.
inline constexpr std::uint32_t kLogFormatVersion = 2;

/// Writes a hypark run log: a stream of LogRecord messages in version-2
/// framing (log_framing.h: a magic, then each record with its size and two
/// CRC-32s). The first record must be the header.
///
/// The log is written to PATH.partial beside PATH and renamed to PATH by
/// finish(), so an earlier log at PATH is replaced only by a finished one. A
/// writer destroyed without finish() (a run refused after SUMO started)
/// removes its partial file; a process killed meanwhile leaves PATH.partial,
/// which reads up to its last whole record. PATH.partial is held under an
/// advisory lock (flock) for the writer's life, so a second writer of the same
/// PATH, in this or another process, is refused; the kernel releases the lock
/// when the process ends, however it ends. A PATH that is not a regular file
/// (/dev/stdout, /dev/full, a pipe) is written in place, without lock or rename.
///
/// Each record goes to the OS in a single write() before the call returns (no
/// user-space buffer), so a process killed afterwards leaves it complete on
/// disk; a crash during a call leaves at most a truncated last record, which
/// readLog reports and skips. Every error throws OutputError "cannot write log
/// FILE: <reason>" (a full disk, /dev/full, a revoked permission, a log in use).
class LogWriter {
 public:
  /// Opens and locks PATH.partial, creating it if needed: an unwritable
  /// folder, or a PATH another writer holds, throws here. An existing
  /// PATH.partial (of a killed run) is truncated only when the first record
  /// is written.
  explicit LogWriter(const std::string& path);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  /// The file the log is written to until finish(): PATH.partial.
  static std::string partialPath(const std::string& path) { return path + ".partial"; }

  const std::string& path() const { return path_; }

  /// The header record: format version, versions of hypark, protobuf and (if
  /// known) SUMO, the command line and the creation time in UTC (ISO 8601).
  void writeHeader(const std::vector<std::string>& argv, const std::string& hypark_version,
                   const std::string& sumo_version = {});
  /// The header of a `hypark run` log: the above plus the scenario as run,
  /// the exact SUMO options and the seed.
  void writeRunHeader(const std::vector<std::string>& argv, const std::string& hypark_version,
                      const std::string& sumo_version, const ScenarioSpec& scenario,
                      const std::vector<std::string>& sumo_args);
  /// One planning query with its configuration and outcome (`t_s`: the
  /// simulation time, for runs).
  void writePlan(const PlanProblem& problem, const HybridConfig& config, const PlanResult& result, double t_s = 0.0);
  /// A static world (e.g. extracted from SUMO) on its own.
  void writeWorld(const WorldSpec& world, double t_s = 0.0);
  /// Whole-lot runs: the records written from now on are about this car.
  void setVehicle(const std::string& vehicle_id) { vehicle_ = vehicle_id; }
  void writeTakeOver(const TakeOver& take_over);
  void writeTrajectory(const Trajectory& trajectory, double t_s);
  void writeStep(const RunStep& step);
  void writeOutcome(const RunOutcome& outcome);
  /// Any record as it is (a header first, its format_version set to this
  /// writer's): for tools and tests that edit a log.
  void write(const pb::LogRecord& record);
  /// The log is complete: renames PATH.partial to PATH. Writes after it throw.
  void finish();

 private:
  /// Writes one serialized LogRecord in its framing (the magic before the first).
  void writeRecord(const std::string& record_bytes);

  std::string path_;
  std::string writing_path_;  // PATH.partial, or PATH itself when it is no regular file
  int fd_{-1};
  bool started_{false};  // the file has been truncated for this log
  bool header_written_{false};
  bool finished_{false};
  std::string vehicle_;
};

}  // namespace hypark
