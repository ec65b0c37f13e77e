#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenario/batch_row.h"
#include "scenario/batch_spec.h"

namespace hypark {

/// One run of a batch, before it runs.
struct BatchRunPlan {
  int index{0};
  std::string run_id;
  std::string scenario;  ///< a scenario folder or .pbtxt, or the generated scenario's name
  std::string family;
  std::optional<LotFamilyParams> params;
  int combination{0};  ///< position of `params` in its family's grid
  std::uint64_t seed{1};
  const BatchConfig* config{nullptr};
};

/// Every run of `spec`, in a fixed order: the listed scenarios × configs ×
/// seeds, then each family's combinations × seeds × configs. Indices count
/// from 0 in that order; run ids are stable across re-runs of the same spec.
std::vector<BatchRunPlan> planBatchRuns(const BatchSpec& spec);

/// Which part of the runs this process does: index % count == part.
struct BatchShard {
  int part{0};
  int count{1};
};

/// How `hypark batch` runs.
struct BatchOptions {
  std::string output;  ///< the output folder
  int jobs{1};
  double time_limit_s{300.0};
  BatchShard shard;
  std::string hypark_binary;  ///< the program each run is a child process of
};

/// Runs the batch into `options.output`: each run is its own child process
/// (`hypark run ... --json --log`), at most `jobs` at a time, killed at the
/// time limit (recorded `timeout`), recorded `crashed` with its signal when it
/// dies of one. Each finished run is appended to results.csv in one write
/// (a run interrupted or still running is never a row); runs already in
/// results.csv are skipped, so running the same spec again resumes. At the
/// end results.csv is rewritten in run order, results.pb and the report
/// (summary.md, SVG plots) are written. Progress goes to stderr (a bar on a
/// terminal). Returns the rows of this shard, or throws InputError / std::runtime_error.
/// SIGINT and SIGTERM stop it: running children are killed, finished rows stay.
std::vector<BatchRow> runBatch(const BatchSpec& spec, const BatchOptions& options);

/// Combines shard folders into `output`: rows (by run id, first folder
/// wins), logs and generated scenarios copied, results in run order, report.
/// Identical to the unsharded batch apart from wall-clock columns.
std::vector<BatchRow> mergeBatches(const std::vector<std::string>& folders, const std::string& output);

/// Set by the SIGINT/SIGTERM handler of a batch: the signal, or 0.
int batchStopSignal();

}  // namespace hypark
