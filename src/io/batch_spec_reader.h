#pragma once

#include <functional>
#include <string>
#include <vector>

#include "scenario/batch_row.h"
#include "scenario/batch_spec.h"

namespace hypark {

/// Reads a batch spec (message hypark.pb.BatchSpec, protobuf text format).
/// Scenario entries and the output folder are made relative to the spec's
/// folder; globs (* ? [) are expanded and sorted. Throws InputError
/// "FILE:LINE:COLUMN: ..." for syntax errors and "FILE: FIELD ..." for a
/// glob that matches nothing, a scenario that does not exist, a bad value
/// (jobs < 1, a non-positive time limit, duplicate or empty config names,
/// a family without a name), or nothing to run at all.
BatchSpec readBatchSpec(const std::string& path);

/// Where scenario entries are looked up. The reader asks only these two
/// questions of the file system, so a caller that must not walk the real one
/// (the fuzzer, where "/*/*/*/*" would list the whole disk) gives its own.
struct ScenarioFileLookup {
  /// Sorted matches of a glob pattern (* ? [), empty when none.
  std::function<std::vector<std::string>(const std::string& pattern)> glob;
  std::function<bool(const std::string& path)> exists;
};

/// The real file system (glob(3) and std::filesystem::exists).
ScenarioFileLookup fileSystemLookup();

/// readBatchSpec for the text of a spec already in memory: `path` names it in
/// messages, and relative entries are taken relative to its folder.
BatchSpec parseBatchSpec(const std::string& text, const std::string& path,
                         const ScenarioFileLookup& files = fileSystemLookup());

/// Writes `rows` as results.pb: length-delimited hypark.pb.BatchResultRow
/// messages, atomically (a temporary file renamed over `path`). Throws
/// OutputError "cannot write PATH: <reason>"; an earlier file stays as it was.
void writeBatchResultsPb(const std::string& path, const std::vector<BatchRow>& rows);

/// Reads results.pb back (for tests and tools).
std::vector<BatchRow> readBatchResultsPb(const std::string& path);

}  // namespace hypark
