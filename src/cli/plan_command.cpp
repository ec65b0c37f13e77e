#include "cli/plan_command.h"

#include <algorithm>
#include <fstream>
#include <iostream>

#include "cli/planner_flags.h"
#include "cli/sumo_build_version.h"
#include "core/polygon.h"
#include "core/version.h"
#include "io/exit_codes.h"
#include "io/input_error.h"
#include "io/log_writer.h"
#include "io/output_file.h"
#include "io/plan_report.h"
#include "io/problem_reader.h"
#include "io/roadmap_file.h"
#include "io/tpcap_reader.h"
#include "plan/maneuver_planner.h"
#include "plan/roadmap_library.h"
#include "problems/example_problems.h"
#include "render/svg_picture.h"

namespace hypark {

void addProblemSourceFlags(CLI::App* cmd, PlanOptions& o) {
  auto* src = cmd->add_option_group("problem", "where the problem comes from");
  src->add_option("--tpcap", o.tpcap_file, "a TPCAP benchmark case (CaseN.csv)");
  src->add_option("--problem", o.problem_file, "a plan request in protobuf text format (.pbtxt)");
  src->add_option("--example", o.example, "a built-in example: reverse-in, forward-in, parallel");
  src->require_option(1);
}

CLI::App* addPlanCommand(CLI::App& app, PlanOptions& o) {
  CLI::App* cmd = app.add_subcommand("plan", "Plan a maneuver for one problem (no simulation)");
  addProblemSourceFlags(cmd, o);
  cmd->add_option("--seed", o.seed, "random seed (same seed, same plan)");
  addPlannerFlags(cmd, o.planner);
  cmd->add_option("--roadmap", o.roadmap_file,
                  "plan on the roadmaps of this file (hypark roadmap build); refused when its key does not match");
  cmd->add_option("--log", o.log_file, "write a protobuf log of the run here");
  cmd->add_option("--svg", o.svg_file, "write an SVG picture of the maneuver here");
  cmd->add_flag("--json", o.json, "print one JSON line with the outcome on stdout");
  return cmd;
}

namespace {

HybridConfig configFrom(const PlanOptions& o) { return hybridConfigFrom(o.planner, o.seed); }

}  // namespace

PlanProblem loadPlanProblem(const PlanOptions& o, std::string& note) {
  DroppedVertices dropped;
  PlanProblem p;
  if (!o.tpcap_file.empty()) {
    p = readTpcapFile(o.tpcap_file, &dropped);
    note = droppedVerticesNote(o.tpcap_file, dropped);
  } else if (!o.problem_file.empty()) {
    p = readProblemFile(o.problem_file, &dropped);
    note = droppedVerticesNote(o.problem_file, dropped);
  } else {
    p = exampleProblem(o.example);
  }
  return p;
}

int runPlanCommand(const PlanOptions& o, const std::vector<std::string>& command_line) {
  PlanProblem problem;
  HybridConfig cfg;
  RoadmapLibrary roadmaps;
  try {
    cfg = configFrom(o);
    std::string note;
    problem = loadPlanProblem(o, note);
    // Cleaned input is still good input: one line on stderr, the plan goes on.
    if (!note.empty()) std::cerr << "hypark plan: " << note << "\n";
    if (!o.roadmap_file.empty()) {
      readRoadmapFile(o.roadmap_file, roadmaps);
      requireRoadmapFor(roadmaps, firstRoadmapKey(problem, cfg), o.roadmap_file);
    }
  } catch (const std::exception& e) {  // InputError or invalid_argument: both are the user's input
    std::cerr << "hypark plan: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::optional<LogWriter> log;
  PlanResult result;
  try {
    if (!o.log_file.empty()) {
      log.emplace(o.log_file);
      log->writeHeader(command_line, hyparkVersion(), sumoBuildVersion());
    }
  } catch (const std::exception& e) {
    std::cerr << "hypark plan: " << e.what() << "\n";
    return kExitOutputError;
  }
  try {
    result = planManeuver(problem, cfg, nullptr, o.roadmap_file.empty() ? nullptr : &roadmaps);
  } catch (const std::invalid_argument& e) {
    std::cerr << "hypark plan: " << problem.name << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    if (log) {
      log->writePlan(problem, cfg, result);
      log->finish();
    }
    if (!o.svg_file.empty()) writeOutputFile(o.svg_file, renderManeuverSvg(problem, result));
  } catch (const std::exception& e) {
    std::cerr << "hypark plan: " << e.what() << "\n";
    return kExitOutputError;
  }
  if (o.json) {
    std::cout << planJsonLine(result, cfg) << std::endl;
  } else {
    std::cout << planSummaryLine(problem.name, result) << "\n";
    if (log) std::cout << "log: " << o.log_file << "\n";
    if (!o.svg_file.empty()) std::cout << "svg: " << o.svg_file << "\n";
  }
  return result.solved() ? kExitOk : kExitNotSolved;
}

}  // namespace hypark
