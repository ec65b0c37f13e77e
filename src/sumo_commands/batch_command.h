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
  std::string shard;  ///< "I/N"
  std::vector<std::string> merge_folders;
};

/// Registers `batch` and `merge`.
CLI::App* addBatchCommand(CLI::App& app, BatchCommandOptions& options);
CLI::App* addMergeCommand(CLI::App& app, BatchCommandOptions& options);

/// Runs `hypark batch`: 0 when every run of the shard has a row, 1 for a bad
/// spec or flag, 3 when the output cannot be written, 128 + signal when it
/// was interrupted (finished rows stay; run it again to resume).
int runBatchCommand(const BatchCommandOptions& options);
/// Runs `hypark merge`.
int runMergeCommand(const BatchCommandOptions& options);

}  // namespace hypark
