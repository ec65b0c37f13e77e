#include "sumo_commands/replay_command.h"

#include <cstdlib>
#include <iostream>

#include "io/exit_codes.h"
#include "io/input_error.h"
#include "io/run_log.h"
#include "sumo/parking_area_xml.h"
#include "sumo/run_replay.h"
#include "sumo/sumo_session.h"

namespace hypark {

CLI::App* addReplayCommand(CLI::App& app, ReplayOptions& o) {
  CLI::App* cmd = app.add_subcommand("replay", "Re-drive a logged hypark run in SUMO and check that it reproduces");
  cmd->add_option("log", o.log_file, "the log of a hypark run (--log)")->required();
  cmd->add_flag("--replan", o.replan, "also plan every logged query again and check the plans are identical");
  cmd->add_flag("--gui", o.gui, "show the replay in sumo-gui (needs a display)");
  return cmd;
}

int runReplayCommand(const ReplayOptions& o) {
  RunRecord log;
  try {
    log = readRunLog(o.log_file);
  } catch (const InputError& e) {
    std::cerr << "hypark replay: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (log.truncated_tail) std::cerr << "hypark replay: warning: " << log.warning << "\n";
  if (o.gui) {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!display || !*display) && (!wayland || !*wayland)) {
      std::cerr << "hypark replay: --gui needs a display, and neither DISPLAY nor WAYLAND_DISPLAY is set "
                   "(replay without --gui, or render the run: hypark render LOG --svg FILE)\n";
      return kExitBadInput;
    }
  }
  bool ok = true;
  try {
    const ReplayReport r = replayRun(log, o.gui);
    if (r.reproduced) {
      std::cout << "replay: reproduced " << r.steps_compared << " steps (largest difference " << r.max_position_err_m
                << " m, " << r.max_angle_err_rad << " rad)\n";
    } else {
      std::cout << "replay: diverged after " << r.steps_compared << " steps: " << r.first_divergence << "\n";
      ok = false;
    }
  } catch (const SumoInputError& e) {
    std::cerr << "hypark replay: " << o.log_file << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const SumoError& e) {
    std::cerr << "hypark replay: " << o.log_file << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  if (o.replan) {
    try {
      const std::string diff = replanDifference(log);
      if (diff.empty()) {
        std::cout << "replan: " << log.plans.size() << " plan(s) identical\n";
      } else {
        std::cout << "replan: differs: " << diff << "\n";
        ok = false;
      }
    } catch (const std::invalid_argument& e) {
      std::cerr << "hypark replay: " << o.log_file << ": a logged plan request is unusable: " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  return ok ? kExitOk : kExitNotSolved;
}

}  // namespace hypark
