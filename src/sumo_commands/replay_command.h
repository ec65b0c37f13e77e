#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace hypark {

/// Options of `hypark replay`.
struct ReplayOptions {
  std::string log_file;
  bool replan{false};
  bool gui{false};
};

/// Registers `replay` and its flags on the application.
CLI::App* addReplayCommand(CLI::App& app, ReplayOptions& options);

/// Runs `hypark replay`: 0 when the run reproduces, 2 when it diverges, 1
/// for a log that cannot be replayed (see exit_codes.h).
int runReplayCommand(const ReplayOptions& options);

}  // namespace hypark
