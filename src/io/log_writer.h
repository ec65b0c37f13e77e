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

/// Version of the log layout (LogRecord stream of proto/hypark.proto). Bump it
/// when a change makes old readers misread new logs; readers refuse newer ones.
inline constexpr std::uint32_t kLogFormatVersion = 1;

/// Writes a hypark run log: a stream of LogRecord messages, each preceded by
/// its size as a varint (what google::protobuf::util::SerializeDelimitedToOstream
/// writes). The first record must be the header.
///
/// Each record goes to the OS in a single write() before the call returns (no
/// user-space buffer), so a process killed afterwards leaves it complete on
/// disk; a crash during a call leaves at most a truncated last record, which
/// readLog reports and skips. Every error throws InputError "cannot write log
/// FILE: <reason>" (a full disk, /dev/full, a revoked permission).
class LogWriter {
 public:
  /// Opens `path` for writing, creating it if needed (an unwritable path
  /// throws here). An existing file is truncated only when the first record
  /// is written: a run that fails before it leaves an earlier log intact.
  explicit LogWriter(const std::string& path);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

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
  void writeTakeOver(const TakeOver& take_over);
  void writeTrajectory(const Trajectory& trajectory, double t_s);
  void writeStep(const RunStep& step);
  void writeOutcome(const RunOutcome& outcome);

 private:
  /// Writes one serialized LogRecord with its size prefix.
  void writeRecord(const std::string& record_bytes);

  std::string path_;
  int fd_{-1};
  bool started_{false};  // the file has been truncated for this log
  bool header_written_{false};
};

}  // namespace hypark
