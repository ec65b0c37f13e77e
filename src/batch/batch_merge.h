#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "scenario/batch_row.h"

namespace hypark {

/// What `hypark merge` combines and how strictly.
struct MergeOptions {
  std::vector<std::string> folders;  ///< the shard output folders, each with its shard.json
  std::string output;                ///< the merged output folder
  /// The spec the shards must be of (its digest and run count); "" takes
  /// them from the first folder's shard.json.
  std::string spec_file;
  bool allow_partial{false};  ///< merge what there is when runs are missing
};

/// Runs of the spec that no given shard holds: why the merge refused.
class IncompleteMerge : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The merged rows and the number of runs the spec has.
struct MergeResult {
  std::vector<BatchRow> rows;
  int runs_total{0};
};

/// Combines shard folders into `options.output`: rows, logs and generated
/// scenarios copied, results in run order, report; identical to the
/// unsharded batch apart from wall-clock columns. It creates the output
/// folder first (OutputError when it cannot); before writing into it, it
/// checks the folders against each other (their shard.json): every folder is
/// of the same spec (else InputError naming the folder and both specs), no
/// run is in two folders (InputError naming the run and both folders), and
/// every run of the spec is present. A given folder that does not exist is a
/// shard that never started. Missing runs throw IncompleteMerge, naming per
/// shard its folder (or "no folder of it") and the run indices, and the
/// folders that do not exist, unless `allow_partial`, when the summary says
/// "partial: N of M runs".
MergeResult mergeBatches(const MergeOptions& options);

}  // namespace hypark
