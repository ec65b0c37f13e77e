#include "cli/roadmap_command.h"

#include <iostream>

#include "cli/planner_flags.h"
#include "io/exit_codes.h"
#include "io/input_error.h"
#include "io/output_file.h"
#include "io/roadmap_file.h"
#include "plan/maneuver_planner.h"
#include "plan/roadmap_library.h"

namespace hypark {

CLI::App* addRoadmapCommand(CLI::App& app, RoadmapBuildOptions& o) {
  CLI::App* cmd =
      app.add_subcommand("roadmap", "Build a lot's C-PRM roadmaps once, to plan on them again (no simulation)");
  cmd->require_subcommand(1);
  CLI::App* build = cmd->add_subcommand(
      "build", "Write the roadmaps a plan of the problem builds, with their keys, to a file (for plan --roadmap)");
  addProblemSourceFlags(build, o.plan);
  build->add_option("--seed", o.plan.seed, "random seed (the plan that loads the file must use the same)");
  addPlannerFlags(build, o.plan.planner);
  build->add_option("-o,--output", o.output_file, "the roadmap file to write")->required();
  return cmd;
}

int runRoadmapBuildCommand(const RoadmapBuildOptions& o) {
  PlanProblem problem;
  HybridConfig cfg;
  try {
    cfg = hybridConfigFrom(o.plan.planner, o.plan.seed);
    std::string note;
    problem = loadPlanProblem(o.plan, note);
    if (!note.empty()) std::cerr << "hypark roadmap build: " << note << "\n";
  } catch (const std::exception& e) {
    std::cerr << "hypark roadmap build: " << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    checkOutputWritable(o.output_file);
  } catch (const std::exception& e) {
    std::cerr << "hypark roadmap build: " << e.what() << "\n";
    return kExitOutputError;
  }
  RoadmapLibrary roadmaps;
  PlanResult result;
  try {
    result = planManeuver(problem, cfg, nullptr, &roadmaps);
  } catch (const std::invalid_argument& e) {
    std::cerr << "hypark roadmap build: " << problem.name << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    writeRoadmapFile(o.output_file, roadmaps, problem.name);
  } catch (const std::exception& e) {
    std::cerr << "hypark roadmap build: " << e.what() << "\n";
    return kExitOutputError;
  }
  // The plan's outcome is information: the roadmaps serve other starts too.
  std::cout << problem.name << ": " << roadmaps.size() << " roadmap(s), key "
            << firstRoadmapKey(problem, cfg).digest().substr(0, 16) << ", the plan "
            << (result.solved() ? "solved" : toString(result.status)) << " in " << result.plan_ms
            << " ms; roadmap: " << o.output_file << "\n";
  return kExitOk;
}

}  // namespace hypark
