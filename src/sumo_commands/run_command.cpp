#include "sumo_commands/run_command.h"

#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <iostream>
#include <optional>
#include <thread>

#include "cli/planner_flags.h"
#include "core/version.h"
#include "io/exit_codes.h"
#include "io/input_error.h"
#include "io/log_writer.h"
#include "io/lot_outcome_json.h"
#include "io/outcome_json.h"
#include "io/output_file.h"
#include "io/roadmap_file.h"
#include "io/scenario_reader.h"
#include "render/svg_picture.h"
#include "sumo/lot_run.h"
#include "sumo/parking_area_xml.h"
#include "sumo/scenario_run.h"
#include "sumo/sumo_session.h"
#include "sumo/sumo_version.h"
#include "sumo_commands/run_recorder.h"

namespace hypark {

CLI::App* addRunCommand(CLI::App& app, RunOptions& o) {
  CLI::App* cmd = app.add_subcommand("run", "Run a SUMO scenario: take the ego over, plan its maneuver, drive it");
  cmd->add_option("scenario", o.scenario, "a scenario folder holding scenario.pbtxt, or a scenario .pbtxt file");
  cmd->add_option("--sumocfg", o.sumocfg, "the SUMO configuration (.sumocfg)");
  cmd->add_option("--ego", o.ego, "id of the vehicle hypark drives");
  auto* goal = cmd->add_option_group("goal", "one goal (overrides the scenario file's)");
  goal->add_option("--goal", o.goal, "park in: PARKING_AREA[:SPACE_INDEX] (no index or -1: the first free lot)");
  goal->add_option("--goal-pose", o.goal_pose, "X,Y,ANGLE_DEG: front bumper, net coordinates, navigation degrees");
  goal->add_option("--exit-to", o.exit_to, "park out: LANE_ID:POS, where the ego is handed back to SUMO's driver");
  goal->require_option(0, 1);
  cmd->add_option("--lot", o.lots,
                  "whole-lot mode (instead of --ego and a goal): hypark drives every car that parks in this "
                  "parkingArea, in and out (repeatable)");
  cmd->add_option("--take-over-at", o.take_over_at_s, "simulation time to take the ego over (default: when it appears)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", o.seed, "random seed (same seed, same plan)");
  addPlannerFlags(cmd, o.planner);
  cmd->add_option("--log", o.log_file, "write a protobuf log of the run here");
  cmd->add_option("--svg", o.svg_file, "write an SVG picture of the planned maneuver here");
  cmd->add_option("--fcd", o.fcd_file, "write SUMO's FCD output (every vehicle, every step) here");
  cmd->add_option("--roadmap", o.roadmap_file,
                  "plan on the roadmaps of this file (written by --write-roadmap for the same scenario, car, "
                  "roadmap settings and seed; another is refused) instead of building them");
  cmd->add_option("--write-roadmap", o.write_roadmap_file,
                  "after the run, write the roadmaps its plans used to this file (for --roadmap)");
  cmd->add_flag("--json", o.json, "print one JSON line with the outcome on stdout");
  // Hidden: how the batch tests make a run crash or overrun its time limit.
  cmd->add_flag("--test-crash", o.test_crash)->group("");
  cmd->add_option("--test-sleep-s", o.test_sleep_s)->group("");
  cmd->add_option("--test-step-delay-ms", o.test_step_delay_ms)->group("");
  return cmd;
}

namespace {

volatile std::sig_atomic_t g_run_stop_signal = 0;
std::atomic<bool> g_cancel_planning{false};  // lock-free, so a signal handler may set it
static_assert(std::atomic<bool>::is_always_lock_free);

// The first SIGINT or SIGTERM asks the run to stop at its next step boundary
// and cancels a plan in progress; both go back to their default action at
// once, so a second one kills the process (the log still ends with its last
// whole record).
extern "C" void onRunStopSignal(int sig) {
  g_run_stop_signal = sig;
  g_cancel_planning.store(true, std::memory_order_relaxed);
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  ::sigaction(SIGINT, &dfl, nullptr);
  ::sigaction(SIGTERM, &dfl, nullptr);
}

/// SIGINT and SIGTERM handling for the length of a run; the old handlers come back after it.
class StopSignals {
 public:
  StopSignals() {
    g_run_stop_signal = 0;
    g_cancel_planning = false;
    struct sigaction sa {};
    sa.sa_handler = onRunStopSignal;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGINT, &sa, &old_int_);
    ::sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    ::sigaction(SIGINT, &old_int_, nullptr);
    ::sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  int signal() const { return g_run_stop_signal; }
  /// "SIGTERM" once a stop signal came, "" before.
  static std::string stopReason() {
    const int sig = g_run_stop_signal;
    if (sig == 0) return "";
    const char* name = ::sigabbrev_np(sig);
    return name ? std::string("SIG") + name : "signal " + std::to_string(sig);
  }

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

// "A:B" split at the last colon (ids may contain colons, numbers do not).
std::pair<std::string, std::string> splitLast(const std::string& s) {
  const auto at = s.rfind(':');
  if (at == std::string::npos) return {s, ""};
  return {s.substr(0, at), s.substr(at + 1)};
}

double parseNumber(const std::string& text, const std::string& flag, const std::string& value) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw InputError(flag + " \"" + value + "\": \"" + text + "\" is not a finite number");
  return v;
}

ScenarioSpec specFrom(const RunOptions& o) {
  ScenarioSpec spec;
  if (!o.scenario.empty()) spec = readScenarioFile(o.scenario);
  if (!o.sumocfg.empty()) spec.sumocfg = o.sumocfg;
  if (!o.ego.empty()) spec.ego = o.ego;
  if (!o.lots.empty()) {
    spec.managed_parking_areas = o.lots;
    // One ego of the scenario file gives way to the lot.
    if (o.ego.empty()) {
      spec.ego.clear();
      spec.goal = {};
    }
  }
  if (spec.name.empty() && !spec.sumocfg.empty()) spec.name = std::filesystem::path(spec.sumocfg).stem().string();
  if (!o.goal.empty()) {
    const bool has_index = o.goal.find(':') != std::string::npos;
    const auto [area, index] = has_index ? splitLast(o.goal) : std::pair{o.goal, std::string()};
    ParkInGoal g{area, -1};
    if (has_index) {
      // An integer and nothing else, as scenario.pbtxt's space_index: "1e1"
      // or "2.0" is a typo, not lot 10 or 2; -1 is the first free lot there
      // and here. (from_chars takes no '+', no blanks.)
      int i = 0;
      const auto [end, ec] = std::from_chars(index.data(), index.data() + index.size(), i);
      if (ec != std::errc() || end != index.data() + index.size() || i < -1 || i > 1000000)
        throw InputError("--goal \"" + o.goal + "\": the space index must be a whole number >= 0, or -1 for " +
                         "the first free lot (got \"" + index + "\")");
      g.space_index = i;
    }
    spec.goal = g;
  }
  if (!o.goal_pose.empty()) {
    std::vector<std::string> parts;
    std::string item;
    std::istringstream in(o.goal_pose);
    while (std::getline(in, item, ',')) parts.push_back(item);
    if (parts.size() != 3) throw InputError("--goal-pose \"" + o.goal_pose + "\": expected X,Y,ANGLE_DEG");
    spec.goal =
        GoalPose{parseNumber(parts[0], "--goal-pose", o.goal_pose), parseNumber(parts[1], "--goal-pose", o.goal_pose),
                 parseNumber(parts[2], "--goal-pose", o.goal_pose)};
  }
  if (!o.exit_to.empty()) {
    const auto [lane, pos] = splitLast(o.exit_to);
    if (lane.empty() || pos.empty()) throw InputError("--exit-to \"" + o.exit_to + "\": expected LANE_ID:POS");
    spec.goal = ExitToLane{lane, parseNumber(pos, "--exit-to", o.exit_to)};
  }
  if (o.take_over_at_s) spec.take_over_at_s = o.take_over_at_s;
  if (o.seed) spec.seed = *o.seed;
  spec.planner = mergedPlannerSettings(spec.planner, o.planner);
  validateScenario(spec, o.scenario.empty() ? std::string("hypark run") : o.scenario);
  // Absolute, so a log replays from any folder.
  std::error_code ec;
  if (const auto abs = std::filesystem::absolute(spec.sumocfg, ec); !ec) spec.sumocfg = abs.lexically_normal().string();
  return spec;
}

/// Runs `run` (a scenario in SUMO): what it refuses before the simulation
/// runs (a file, id or setting) is one line on stderr and kExitBadInput;
/// none when it ran.
template <typename Run>
std::optional<int> refusedInput(const ScenarioSpec& spec, Run&& run) {
  try {
    run();
  } catch (const SumoInputError& e) {
    std::cerr << "hypark run: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const SumoError& e) {
    std::cerr << "hypark run: " << spec.sumocfg << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << "hypark run: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {  // the planner refusing what the scenario gave it
    std::cerr << "hypark run: " << spec.name << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  return std::nullopt;
}

/// Whole-lot mode: the run and its lot outcome; the exit status is 0 when
/// every maneuver succeeded, 2 when one did not.
int runLotCommand(const RunOptions& o, const ScenarioSpec& spec, RunRecorder& recorder, std::optional<LogWriter>& log,
                  const RunRoadmaps& roadmaps) {
  LotOutcome lot;
  const StopSignals stop_signals;
  if (const std::optional<int> refused = refusedInput(spec, [&] {
        lot = runLot(spec, RunOutputs{o.fcd_file}, recorder, RunStop{&StopSignals::stopReason, &g_cancel_planning},
                     roadmaps);
      }))
    return *refused;
  if (o.json) {
    std::cout << lotOutcomeJsonLine(lot, spec.name, spec.seed) << std::endl;
  } else {
    std::cout << spec.name << ": " << lot.maneuvers_done << " maneuvers done, " << lot.maneuvers_failed << " failed, "
              << lot.refused << " cars refused (no free lot); median maneuver " << lot.median_maneuver_s
              << " s, aisle blocked " << lot.aisle_blocked_s << " s, longest queue " << lot.max_queue << ", collisions "
              << lot.collisions_hypark << " (hypark) " << lot.collisions_sumo << " (SUMO)\n";
    for (const LotManeuver& m : lot.maneuvers)
      if (!succeeded(m.outcome.status))
        std::cout << "  " << m.vehicle << " " << m.kind << ": " << toString(m.outcome.status) << " ("
                  << m.outcome.reason << ")\n";
  }
  if (lot.status == RunStatus::Error || lot.status == RunStatus::Interrupted)
    std::cerr << "hypark run: " << spec.name << ": " << toString(lot.status) << ": " << lot.reason << "\n";
  try {
    if (!recorder.error().empty()) throw std::runtime_error(recorder.error());
    if (log) log->finish();
    if (!o.write_roadmap_file.empty()) writeRoadmapFile(o.write_roadmap_file, *roadmaps.library, spec.name);
  } catch (const std::exception& e) {
    std::cerr << "hypark run: " << e.what() << "\n";
    return kExitOutputError;
  }
  if (!o.json && log) std::cout << "log: " << o.log_file << "\n";
  if (lot.status == RunStatus::Interrupted && stop_signals.signal() != 0)
    return kExitSignalBase + stop_signals.signal();
  if (lot.status == RunStatus::Error) return kExitSimulationError;
  return lot.maneuvers_failed == 0 && lot.collisions_hypark == 0 && lot.collisions_sumo == 0 ? kExitOk : kExitNotSolved;
}

}  // namespace

int runRunCommand(const RunOptions& o, const std::vector<std::string>& command_line) {
  if (o.test_crash) std::raise(SIGSEGV);
  if (o.test_sleep_s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(o.test_sleep_s));
  ScenarioSpec spec;
  try {
    spec = specFrom(o);
    hybridConfigFrom(spec.planner, spec.seed, spec.execution.limits);  // weights checked before SUMO starts
  } catch (const std::exception& e) {
    std::cerr << "hypark run: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::optional<LogWriter> log;
  try {
    if (!o.log_file.empty()) log.emplace(o.log_file);  // opened now: an unwritable log fails before SUMO starts
    // SUMO would refuse an unwritable FCD file with only "Process Error"; a
    // picture that cannot be written should not wait for the run's end.
    for (const std::string* f : {&o.fcd_file, &o.svg_file, &o.write_roadmap_file})
      if (!f->empty()) checkOutputWritable(*f);
  } catch (const std::exception& e) {
    std::cerr << "hypark run: " << e.what() << "\n";
    return kExitOutputError;
  }
  // A roadmap file is read before SUMO starts: one that is missing or broken
  // fails at once; whether it fits the run, the run's first plan tells.
  RoadmapLibrary library;
  const RunRoadmaps roadmaps{&library, o.roadmap_file};
  try {
    if (!o.roadmap_file.empty()) readRoadmapFile(o.roadmap_file, library);
  } catch (const std::exception& e) {
    std::cerr << "hypark run: " << e.what() << "\n";
    return kExitBadInput;
  }
  RunRecorder recorder(log ? &*log : nullptr, spec, command_line, o.test_step_delay_ms);
  if (spec.managesLot()) return runLotCommand(o, spec, recorder, log, roadmaps);
  RunOutcome outcome;
  const StopSignals stop_signals;
  if (const std::optional<int> refused = refusedInput(spec, [&] {
        outcome = runScenario(spec, RunOutputs{o.fcd_file}, recorder,
                              RunStop{&StopSignals::stopReason, &g_cancel_planning}, roadmaps);
      }))
    return *refused;
  if (o.json) {
    std::cout << outcomeJsonLine(outcome, spec.name, spec.seed) << std::endl;
  } else {
    std::cout << spec.name << ": " << toString(outcome.status);
    if (succeeded(outcome.status))
      std::cout << ", length " << outcome.length_m << " m, " << outcome.cusps << " cusps, " << outcome.maneuver_s
                << " s, position error " << outcome.final_pos_err_m << " m";
    if (!outcome.reason.empty()) std::cout << " (" << outcome.reason << ")";
    std::cout << "\n";
  }
  // The run did not get to its end: say why on stderr too, in one line.
  if (outcome.status == RunStatus::Error || outcome.status == RunStatus::Interrupted)
    std::cerr << "hypark run: " << spec.name << ": " << toString(outcome.status) << ": " << outcome.reason << "\n";
  try {
    if (!recorder.error().empty()) throw std::runtime_error(recorder.error());
    // The run has its outcome, whatever it is: its log replaces an earlier one.
    if (log) log->finish();
    if (!o.write_roadmap_file.empty()) writeRoadmapFile(o.write_roadmap_file, library, spec.name);
    if (!o.svg_file.empty() && recorder.lastProblem())
      writeOutputFile(o.svg_file, renderManeuverSvg(*recorder.lastProblem(), recorder.lastResult()));
  } catch (const std::exception& e) {
    std::cerr << "hypark run: " << e.what() << "\n";
    return kExitOutputError;
  }
  if (!o.json) {
    if (log) std::cout << "log: " << o.log_file << "\n";
    if (!o.svg_file.empty()) std::cout << "svg: " << o.svg_file << "\n";
    if (!o.fcd_file.empty()) std::cout << "fcd: " << o.fcd_file << "\n";
  }
  if (outcome.status == RunStatus::Interrupted && stop_signals.signal() != 0)
    return kExitSignalBase + stop_signals.signal();
  if (outcome.status == RunStatus::Error) return kExitSimulationError;
  return succeeded(outcome.status) ? kExitOk : kExitNotSolved;
}

}  // namespace hypark
