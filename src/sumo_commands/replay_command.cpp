#include "sumo_commands/replay_command.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "io/exit_codes.h"
#include "io/input_error.h"
#include "io/log_compare.h"
#include "io/log_writer.h"
#include "io/run_log.h"
#include "sumo/lot_run.h"
#include "sumo/parking_area_xml.h"
#include "sumo/run_replay.h"
#include "sumo/sumo_session.h"
#include "sumo_commands/run_recorder.h"

namespace hypark {

CLI::App* addReplayCommand(CLI::App& app, ReplayOptions& o) {
  CLI::App* cmd = app.add_subcommand("replay", "Re-drive a logged hypark run in SUMO and check that it reproduces");
  cmd->add_option("log", o.log_file, "the log of a hypark run (--log)")->required();
  cmd->add_flag("--replan", o.replan, "also plan every logged query again and check the plans are identical");
  cmd->add_flag("--gui", o.gui, "show the replay in sumo-gui (needs a display)");
  return cmd;
}

namespace {

/// A folder of its own for the replay's log, removed when done.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "hypark-replay-XXXXXX").string();
    if (!::mkdtemp(pattern.data()))
      throw OutputError("cannot make a temporary folder for the replay's log in " +
                        std::filesystem::temp_directory_path().string());
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// A whole-lot log is replayed by running the lot again from the logged
/// scenario and seed (every car plans and drives as it did) and comparing
/// the two logs record by record, bit for bit but for wall-clock times: the
/// lot's cars react to each other, so their logged commands alone could not
/// be sent back without the planning that chose them.
int replayLot(const ReplayOptions& o, const RunRecord& log) {
  if (o.gui) {
    std::cerr << "hypark replay: " << o.log_file
              << ": --gui replays one-ego logs only (a whole-lot log is run again)\n";
    return kExitBadInput;
  }
  ScenarioSpec spec = *log.header.scenario;
  spec.seed = log.header.seed;
  try {
    const ScratchFolder scratch;
    const std::string replayed = scratch.path() + "/replay.log";
    const std::vector<std::string> command_line{"hypark", "replay", o.log_file};
    LotOutcome lot;
    {
      LogWriter writer(replayed);
      RunRecorder recorder(&writer, spec, command_line);
      lot = runLot(spec, RunOutputs{}, recorder);
      if (!recorder.error().empty()) {
        std::cerr << "hypark replay: cannot write the replay's log: " << recorder.error() << "\n";
        return kExitOutputError;
      }
      writer.finish();
    }
    if (lot.status == RunStatus::Error) {
      std::cerr << "hypark replay: " << o.log_file << ": the lot did not run again: " << lot.reason << "\n";
      return kExitSimulationError;
    }
    const LogComparison compared = compareRunLogs(o.log_file, replayed);
    if (!compared.first_difference.empty()) {
      std::cout << "replay: diverged: " << compared.first_difference << "\n";
      return kExitNotSolved;
    }
    std::cout << "replay: reproduced " << compared.records_compared << " records of " << log.vehicles.size()
              << " cars (the lot run again, every plan and step the same)\n";
    if (o.replan) std::cout << "replan: every plan was made again in the replay, and each is identical\n";
    return kExitOk;
  } catch (const InputError& e) {
    std::cerr << "hypark replay: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const OutputError& e) {
    std::cerr << "hypark replay: " << e.what() << "\n";
    return kExitOutputError;
  }
}

}  // namespace

int runReplayCommand(const ReplayOptions& o) {
  RunRecord log;
  try {
    log = readRunLog(o.log_file);
  } catch (const InputError& e) {
    std::cerr << "hypark replay: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (log.truncated_tail) std::cerr << "hypark replay: warning: " << log.warning << "\n";
  const bool lot_log = !log.vehicles.empty() && log.header.scenario;
  if (o.gui && !lot_log) {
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
    if (lot_log) return replayLot(o, log);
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
