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
  /// A roadmap file (hypark roadmap build) to plan on: refused unless it holds this plan's first roadmap.
  std::string roadmap_file;
};

struct PlanProblem;

/// The problem source flags (--tpcap, --problem, --example) on `cmd`: exactly one is required.
void addProblemSourceFlags(CLI::App* cmd, PlanOptions& options);

/// The problem `options` name; what the file reader cleaned goes to `note`
/// ("" when nothing). Throws InputError or std::invalid_argument.
PlanProblem loadPlanProblem(const PlanOptions& options, std::string& note);

/// Registers `plan` and its flags on the application.
CLI::App* addPlanCommand(CLI::App& app, PlanOptions& options);

/// Runs `hypark plan`; returns the process exit code (see exit_codes.h).
int runPlanCommand(const PlanOptions& options, const std::vector<std::string>& command_line);

}  // namespace hypark
