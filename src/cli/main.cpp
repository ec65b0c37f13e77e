// hypark: car maneuver planning (C-PRM + gear-aware path hybridization) for SUMO.
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "cli/batch_command.h"
#include "cli/inspect_command.h"
#include "cli/plan_command.h"
#include "cli/render_command.h"
#include "cli/replay_command.h"
#include "cli/run_command.h"
#include "core/version.h"
#include "io/exit_codes.h"

int main(int argc, char** argv) {
  const std::vector<std::string> command_line(argv, argv + argc);
  CLI::App app{"hypark " + hypark::hyparkVersion() + ": parking and maneuvering planner for SUMO simulations"};
  app.set_version_flag("--version", hypark::hyparkVersion());
  app.require_subcommand(1);
  hypark::PlanOptions plan;
  hypark::InspectOptions inspect;
  hypark::RunOptions run;
  hypark::ReplayOptions replay;
  hypark::RenderOptions render;
  hypark::BatchCommandOptions batch;
  CLI::App* plan_cmd = hypark::addPlanCommand(app, plan);
  CLI::App* inspect_cmd = hypark::addInspectCommand(app, inspect);
  CLI::App* run_cmd = hypark::addRunCommand(app, run);
  CLI::App* replay_cmd = hypark::addReplayCommand(app, replay);
  CLI::App* render_cmd = hypark::addRenderCommand(app, render);
  CLI::App* batch_cmd = hypark::addBatchCommand(app, batch);
  CLI::App* merge_cmd = hypark::addMergeCommand(app, batch);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line naming the flag or value, and the bad-input status.
    std::cerr << "hypark: " << e.what() << " (see hypark --help)\n";
    return hypark::kExitBadInput;
  }
  if (plan_cmd->parsed()) return hypark::runPlanCommand(plan, command_line);
  if (run_cmd->parsed()) return hypark::runRunCommand(run, command_line);
  if (replay_cmd->parsed()) return hypark::runReplayCommand(replay);
  if (render_cmd->parsed()) return hypark::runRenderCommand(render);
  if (batch_cmd->parsed()) return hypark::runBatchCommand(batch);
  if (merge_cmd->parsed()) return hypark::runMergeCommand(batch);
  if (inspect_cmd->parsed()) return hypark::runInspectCommand(inspect);
  return hypark::kExitBadInput;
}
