#pragma once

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

/// readBatchSpec for the text of a spec already in memory: `path` names it in
/// messages, and relative entries are taken relative to its folder.
BatchSpec parseBatchSpec(const std::string& text, const std::string& path);

/// Writes `rows` as results.pb: length-delimited hypark.pb.BatchResultRow
/// messages, atomically (a temporary file renamed over `path`). Throws
/// OutputError "cannot write PATH: <reason>"; an earlier file stays as it was.
void writeBatchResultsPb(const std::string& path, const std::vector<BatchRow>& rows);

/// Reads results.pb back (for tests and tools).
std::vector<BatchRow> readBatchResultsPb(const std::string& path);

}  // namespace hypark
