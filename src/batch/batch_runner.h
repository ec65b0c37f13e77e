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

/// The `hypark run` flags of a configuration: every planner setting it sets,
/// then its extra arguments.
std::vector<std::string> configRunArgs(const BatchConfig& c);

/// How `hypark batch` runs.
struct BatchOptions {
  std::string spec_file;  ///< recorded in the output folder's shard.json
  std::string output;     ///< the output folder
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
/// results.csv are skipped, so running the same spec again resumes. Before
/// the first run the folder's shard.json records the spec and the shard; a
/// folder whose shard.json names another spec or shard is refused
/// (InputError naming both). At the
/// end results.csv is rewritten in run order, results.pb and the report
/// (summary.md, SVG plots) are written. Progress goes to stderr (a bar on a
/// terminal). Returns the rows of this shard, or throws InputError / std::runtime_error.
/// SIGINT and SIGTERM stop it: running children are killed, finished rows stay.
std::vector<BatchRow> runBatch(const BatchSpec& spec, const BatchOptions& options);

/// Writes results.csv and results.pb (rows in run order) and the report into
/// `out`; the summary says "partial: N of M runs" when the rows are fewer
/// than the `runs_planned`.
void writeBatchResults(const std::string& out, std::vector<BatchRow> rows, int runs_planned);

/// Set by the SIGINT/SIGTERM handler of a batch: the signal, or 0.
int batchStopSignal();

}  // namespace hypark
