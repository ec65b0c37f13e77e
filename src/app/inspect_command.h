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

/// Prints what a log holds; returns the exit code (1 for an unreadable or corrupt log).
int runInspectCommand(const InspectOptions& options);

}  // namespace hypark
