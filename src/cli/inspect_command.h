#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace hypark {

/// Options of `hypark inspect`.
struct InspectOptions {
  std::string log_file;
  bool json{false};
};

CLI::App* addInspectCommand(CLI::App& app, InspectOptions& options);

/// Prints what a log holds (summarizeLog, or with --json every record as one
/// line of protobuf's JSON); a truncated tail is also a warning on stderr.
/// Returns the exit code (1 for an unreadable or corrupt log, one line on stderr).
int runInspectCommand(const InspectOptions& options);

}  // namespace hypark
