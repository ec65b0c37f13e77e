#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "plan/planner_config.h"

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
  double time_budget_ms{CprmConfig{}.time_budget_ms};
  int k{HybridConfig{}.k};
  int threads{HybridConfig{}.threads};
  std::string objective{"fewest-reversals"};
  std::optional<double> w_length, w_cusp, w_reverse, w_smooth, w_clearance, safe_distance;
};

/// Registers `plan` and its flags on the application.
CLI::App* addPlanCommand(CLI::App& app, PlanOptions& options);

/// Runs `hypark plan`; returns the process exit code (see exit_codes.h).
int runPlanCommand(const PlanOptions& options, const std::vector<std::string>& command_line);

}  // namespace hypark
