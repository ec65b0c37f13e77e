#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "cli/plan_command.h"

namespace hypark {

/// Options of `hypark roadmap build`; in-class values are the defaults.
struct RoadmapBuildOptions {
  PlanOptions plan;  ///< the problem, seed and planner flags, as for `hypark plan`
  std::string output_file;
};

/// Registers `roadmap` (with its subcommand `build`) on the application.
CLI::App* addRoadmapCommand(CLI::App& app, RoadmapBuildOptions& options);

/// Runs `hypark roadmap build`: plans the problem once, keeping every roadmap
/// the plan builds (the k runs' and their denser rounds, at each collision
/// margin tried), and writes them with their keys to the output file.
/// Returns the process exit code (see exit_codes.h).
int runRoadmapBuildCommand(const RoadmapBuildOptions& options);

}  // namespace hypark
