#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace hypark {

/// Options of `hypark batch` and `hypark merge`.
struct BatchCommandOptions {
  std::string spec_file;
  std::string output;
  std::optional<int> jobs;
  std::string shard;       ///< "I/N"
  bool check_only{false};  ///< `batch --check`: read and plan the spec, run nothing
  std::vector<std::string> merge_folders;
  std::string merge_spec;  ///< `merge --spec`
  bool allow_partial{false};
};

/// Registers `batch` and `merge`.
CLI::App* addBatchCommand(CLI::App& app, BatchCommandOptions& options);
CLI::App* addMergeCommand(CLI::App& app, BatchCommandOptions& options);

/// Runs `hypark batch`: 0 when every run of the shard has a row, 1 for a bad
/// spec or flag, 3 when the output cannot be written, 128 + signal when it
/// was interrupted (finished rows stay; run it again to resume). With
/// --check it only reads the spec and prints its run count and digest.
int runBatchCommand(const BatchCommandOptions& options);
/// Runs `hypark merge`: 0 when every run of the spec is merged (or with
/// --allow-partial), 1 for folders that are not shards of one spec or that
/// hold a run twice, 3 when the output cannot be written, 5 when runs are
/// missing (no results are written then).
int runMergeCommand(const BatchCommandOptions& options);

}  // namespace hypark
