// hypark-sumo: every hypark command, including those that run SUMO (run,
// replay, batch, merge). The `hypark` front execs it for those, with the same
// arguments, so that plan, inspect and render start without libsumo.
#include <string>
#include <vector>

#include "cli/command_line.h"
#include "cli/inspect_command.h"
#include "cli/plan_command.h"
#include "cli/render_command.h"
#include "cli/roadmap_command.h"
#include "io/exit_codes.h"
#include "sumo_commands/batch_command.h"
#include "sumo_commands/replay_command.h"
#include "sumo_commands/run_command.h"

int main(int argc, char** argv) {
  const std::vector<std::string> command_line(argv, argv + argc);
  const auto app = hypark::makeHyparkApp();
  hypark::PlanOptions plan;
  hypark::InspectOptions inspect;
  hypark::RunOptions run;
  hypark::ReplayOptions replay;
  hypark::RenderOptions render;
  hypark::RoadmapBuildOptions roadmap;
  hypark::BatchCommandOptions batch;
  CLI::App* plan_cmd = hypark::addPlanCommand(*app, plan);
  CLI::App* inspect_cmd = hypark::addInspectCommand(*app, inspect);
  CLI::App* run_cmd = hypark::addRunCommand(*app, run);
  CLI::App* replay_cmd = hypark::addReplayCommand(*app, replay);
  CLI::App* render_cmd = hypark::addRenderCommand(*app, render);
  CLI::App* roadmap_cmd = hypark::addRoadmapCommand(*app, roadmap);
  CLI::App* batch_cmd = hypark::addBatchCommand(*app, batch);
  CLI::App* merge_cmd = hypark::addMergeCommand(*app, batch);
  if (const auto status = hypark::parseHyparkCommandLine(*app, argc, argv)) return *status;
  if (plan_cmd->parsed()) return hypark::runPlanCommand(plan, command_line);
  if (run_cmd->parsed()) return hypark::runRunCommand(run, command_line);
  if (replay_cmd->parsed()) return hypark::runReplayCommand(replay);
  if (render_cmd->parsed()) return hypark::runRenderCommand(render);
  if (batch_cmd->parsed()) return hypark::runBatchCommand(batch);
  if (merge_cmd->parsed()) return hypark::runMergeCommand(batch);
  if (inspect_cmd->parsed()) return hypark::runInspectCommand(inspect);
  if (roadmap_cmd->parsed()) return hypark::runRoadmapBuildCommand(roadmap);
  return hypark::kExitBadInput;
}
