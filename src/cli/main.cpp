// hypark: car maneuver planning (C-PRM + gear-aware path hybridization) for SUMO.
// This is the front: the commands that need no simulation run here, in a
// process that never loads libsumo; every other command line (run, replay,
// batch, merge, --help, --version, a mistake) goes to hypark-sumo, which
// knows every command, so the command line is one.
#include <string>
#include <string_view>
#include <vector>

#include "cli/command_line.h"
#include "cli/inspect_command.h"
#include "cli/plan_command.h"
#include "cli/render_command.h"
#include "cli/roadmap_command.h"
#include "cli/sumo_handover.h"
#include "io/exit_codes.h"

namespace {

bool runsWithoutSumo(int argc, char** argv) {
  if (argc < 2) return false;
  const std::string_view command = argv[1];
  return command == "plan" || command == "inspect" || command == "render" || command == "roadmap";
}

}  // namespace

int main(int argc, char** argv) {
  if (!runsWithoutSumo(argc, argv)) return hypark::handOverToSumoCommands(argv);
  const std::vector<std::string> command_line(argv, argv + argc);
  const auto app = hypark::makeHyparkApp();
  hypark::PlanOptions plan;
  hypark::InspectOptions inspect;
  hypark::RenderOptions render;
  hypark::RoadmapBuildOptions roadmap;
  CLI::App* plan_cmd = hypark::addPlanCommand(*app, plan);
  CLI::App* inspect_cmd = hypark::addInspectCommand(*app, inspect);
  CLI::App* render_cmd = hypark::addRenderCommand(*app, render);
  CLI::App* roadmap_cmd = hypark::addRoadmapCommand(*app, roadmap);
  if (const auto status = hypark::parseHyparkCommandLine(*app, argc, argv)) return *status;
  if (plan_cmd->parsed()) return hypark::runPlanCommand(plan, command_line);
  if (render_cmd->parsed()) return hypark::runRenderCommand(render);
  if (inspect_cmd->parsed()) return hypark::runInspectCommand(inspect);
  if (roadmap_cmd->parsed()) return hypark::runRoadmapBuildCommand(roadmap);
  return hypark::kExitBadInput;
}
