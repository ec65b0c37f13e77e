#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>

namespace hypark {

/// The `hypark` application (its description and --version), requiring one
/// subcommand; both executables, the `hypark` front and `hypark-sumo`,
/// register their commands on it, so their help and messages are the same.
std::unique_ptr<CLI::App> makeHyparkApp();

/// Parses the command line into `app`. Returns the exit status when nothing
/// is left to run: help or the version printed, or a bad flag or value (one
/// line on stderr, the bad-input status). std::nullopt: run the parsed command.
std::optional<int> parseHyparkCommandLine(CLI::App& app, int argc, char** argv);

}  // namespace hypark
