#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scenario/planner_settings.h"

namespace hypark {

/// Options of `hypark plan`; in-class values are the defaults.
struct PlanOptions {
  std::string tpcap_file;
  std::string problem_file;
  std::string example;
  std::string log_file;
  std::string svg_file;
  bool json{false};
  std::uint64_t seed{1};
  PlannerSettings planner;
};

/// Registers `plan` and its flags on the application.
CLI::App* addPlanCommand(CLI::App& app, PlanOptions& options);

/// Runs `hypark plan`; returns the process exit code (see exit_codes.h).
int runPlanCommand(const PlanOptions& options, const std::vector<std::string>& command_line);

}  // namespace hypark
