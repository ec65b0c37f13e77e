#pragma once

#include <string>

#include "io/log_reader.h"

namespace hypark {

/// One record as JSON (protobuf's canonical JSON mapping with the .proto field
/// names, default values included so every field is visible). `pretty` indents
/// it over several lines; otherwise it is one line, so a log prints as JSON Lines.
std::string recordToJson(const pb::LogRecord& record, bool pretty);

/// A human summary of a log, one fact a line, ending with a newline:
///   header: format, versions, creation time; the command line; for a run
///     the scenario name and seed and the SUMO options;
///   records: the total and the count of each kind (header, world, plan,
///     take_over, trajectory, step, outcome, all seven always listed);
///   then in file order: the take-over (time, start pose and speed, goal pose
///     and description), one line per plan (name, for a run its simulation
///     time, status, length, cusps, plan time, the reason of a failure), the
///     steps (count, time span, the events with their times, the first 20),
///     the outcome (status, length, cusps, maneuver and yield time, replans,
///     collisions, final position and heading error, the reason if any);
///   a run log without an outcome says so, a truncated log ends with the warning.
/// Poses are rear-axle (x, y, heading in degrees).
std::string summarizeLog(const LogReadResult& log);

}  // namespace hypark
