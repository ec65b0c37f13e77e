#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scenario/planner_settings.h"

namespace hypark {

/// Options of `hypark run`; each flag overrides the scenario file's field.
struct RunOptions {
  std::string scenario;  ///< a folder with scenario.pbtxt, or a .pbtxt file
  std::string sumocfg;
  std::string ego;
  std::string goal;               ///< PARKING_AREA[:SPACE_INDEX]
  std::string goal_pose;          ///< X,Y,ANGLE_DEG (front bumper, navigation degrees)
  std::string exit_to;            ///< LANE_ID:POS
  std::vector<std::string> lots;  ///< whole-lot mode: the parkingAreas hypark manages
  std::optional<double> take_over_at_s;
  std::optional<std::uint64_t> seed;
  PlannerSettings planner;
  std::string log_file;
  std::string svg_file;
  std::string fcd_file;
  std::string roadmap_file;        ///< plan on the roadmaps of this file (hypark run --write-roadmap)
  std::string write_roadmap_file;  ///< write the run's roadmaps here after it
  bool json{false};
  /// Test hooks of the batch (hidden flags): die of SIGSEGV, or sleep, before running.
  bool test_crash{false};
  double test_sleep_s{0.0};
  /// Test hook of the signal tests (hidden flag): wall time to wait after each
  /// simulation step, so a run lasts long enough to be stopped mid-maneuver.
  double test_step_delay_ms{0.0};
};

/// Registers `run` and its flags on the application.
CLI::App* addRunCommand(CLI::App& app, RunOptions& options);

/// Runs `hypark run`; returns the process exit code (see exit_codes.h).
int runRunCommand(const RunOptions& options, const std::vector<std::string>& command_line);

}  // namespace hypark
