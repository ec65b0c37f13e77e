// Faults under `hypark run`, end to end with the real binary and real SUMO:
// SIGINT and SIGTERM in the middle of a maneuver, SUMO failing in the middle
// of a run, the simulation ending before the maneuver does, and SUMO
// removing the ego mid-maneuver. Each must end the run with a clear outcome
// in the log, one line on stderr and its own exit status, never a crash or
// a hang.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "io/exit_codes.h"
#include "io/log_reader.h"
#include "io/run_log.h"
#include "support/hypark_command.h"
#include "support/scratch_dir.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;
using test::isOneLine;
using test::runHypark;
using test::shippedScenario;
using test::tempPath;

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A scratch copy of a shipped scenario folder, removed afterwards.
struct ScenarioCopy : test::ScratchDir {
  explicit ScenarioCopy(const std::string& name, const std::string& tag) : ScratchDir("hypark_faults_" + tag) {
    fs::copy(shippedScenario(name), dir(), fs::copy_options::recursive);
  }
  void replace(const std::string& f, const std::string& from, const std::string& to) const {
    std::string s = readText(path(f));
    const auto at = s.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
    std::ofstream(path(f)) << s;
  }
  void append(const std::string& f, const std::string& text) const { std::ofstream(path(f), std::ios::app) << text; }
};

/// The log's last record, read with hypark's own reader: it must be a whole
/// outcome record (no truncated tail).
void expectLogEndsWithOutcome(const std::string& log, const std::string& status) {
  const LogReadResult raw = readLog(log);
  EXPECT_FALSE(raw.truncated_tail) << raw.warning;
  ASSERT_FALSE(raw.records.empty());
  ASSERT_TRUE(raw.records.back().has_outcome()) << "the last record is not the outcome";
  EXPECT_EQ(raw.records.back().outcome().status(), status);
}

/// The same with the Python reader (tools/hypark_log.py): prints the last
/// record's kind and status, and whether the tail was truncated.
std::string pythonLastRecord(const std::string& log) {
  const std::string proto_py = (fs::path(HYPARK_BINARY).parent_path() / "generated" / "python").string();
  const std::string out = tempPath("hypark_faults_py.out");
  const std::string cmd = "HYPARK_PROTO_PY=" + proto_py +
                          " PYTHONDONTWRITEBYTECODE=1 /usr/bin/python3 -c '"
                          "import sys; sys.path.insert(0, \"" +
                          std::string(HYPARK_SOURCE_DIR) +
                          "/tools\"); "
                          "from hypark_log import read_log; l = read_log(sys.argv[1]); r = l.records[-1]; "
                          "print(r.WhichOneof(\"record\"), r.outcome.status, l.truncated_tail)' " +
                          log + " >" + out;
  const int st = std::system(cmd.c_str());
  const std::string text = readText(out);
  fs::remove(out);
  return st == 0 ? text : "python failed: " + text;
}

/// True when no process of the process group `pgid` is left.
bool groupGone(pid_t pgid) { return ::kill(-pgid, 0) == -1 && errno == ESRCH; }

// --- Signals --------------------------------------------------------------

class RunSignal : public ::testing::TestWithParam<int> {};

TEST_P(RunSignal, StopsAtAStepBoundaryWithAnInterruptedOutcome) {
  const int sig = GetParam();
  const std::string tag = std::to_string(sig);
  const std::string log = tempPath("hypark_faults_sig" + tag + ".log"),
                    fcd = tempPath("hypark_faults_sig" + tag + ".fcd.xml");
  const std::string scenario = shippedScenario("angled_lot");
  // 20 ms of wall time after every step: the ~200 steps of the maneuver last
  // seconds, so the signal lands in the middle of it.
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setpgid(0, 0);  // its own group: the test can see whether anything of it is left
    ::freopen("/dev/null", "w", stdout);
    ::freopen("/dev/null", "w", stderr);
    ::execl(HYPARK_BINARY, HYPARK_BINARY, "run", scenario.c_str(), "--log", log.c_str(), "--fcd", fcd.c_str(),
            "--test-step-delay-ms", "20", static_cast<char*>(nullptr));
    _exit(127);
  }
  ::setpgid(pid, pid);
  // Wait until the run has driven a few steps (its LOG.partial is readable while it grows).
  std::size_t steps = 0;
  for (int i = 0; i < 1200 && steps < 5; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    try {
      if (fs::exists(log + ".partial")) steps = readRunLog(log + ".partial").steps.size();
    } catch (const std::exception&) {
      // the header is not written yet
    }
  }
  ::kill(pid, sig);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_GE(steps, 5u) << "the run never got to its steps";
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), kExitSignalBase + sig);
  EXPECT_TRUE(groupGone(pid)) << "a process of the run is still there";

  // The interrupted run has its outcome: its log is complete, under LOG.
  EXPECT_FALSE(fs::exists(log + ".partial"));
  const RunRecord run = readRunLog(log);
  EXPECT_FALSE(run.truncated_tail) << run.warning;
  ASSERT_TRUE(run.outcome.has_value());
  EXPECT_EQ(run.outcome->status, RunStatus::Interrupted);
  const std::string name = sig == SIGINT ? "SIGINT" : "SIGTERM";
  EXPECT_EQ(run.outcome->reason.rfind(name + " at t = ", 0), 0u) << run.outcome->reason;
  EXPECT_GE(run.steps.size(), 5u);
  EXPECT_EQ(run.outcome->steps, static_cast<int>(run.steps.size()));  // every commanded step is in the log
  expectLogEndsWithOutcome(log, "interrupted");
  EXPECT_EQ(pythonLastRecord(log), "outcome interrupted False\n");
  // SUMO was closed, not abandoned: it finished its FCD file.
  const std::string trace = readText(fcd);
  EXPECT_NE(trace.find("</fcd-export>"), std::string::npos)
      << trace.substr(trace.size() > 200 ? trace.size() - 200 : 0);
  fs::remove(log);
  fs::remove(fcd);
}

INSTANTIATE_TEST_SUITE_P(Faults, RunSignal, ::testing::Values(SIGTERM, SIGINT),
                         [](const auto& info) { return std::string(info.param == SIGINT ? "SIGINT" : "SIGTERM"); });

// --- SUMO failing mid-run --------------------------------------------------

TEST(RunFaults, ASumoErrorMidRunIsAnErrorOutcomeWithSumosMessage) {
  // A car due at 10 s whose route names an edge the network does not have.
  // SUMO reads routes 1 s ahead (--route-steps 1), so it finds the broken
  // route only once the ego is being driven, and fails in that step.
  ScenarioCopy sc("angled_lot", "sumo_error");
  sc.replace("angled.rou.xml", "</routes>",
             "    <vehicle id=\"lost\" type=\"traffic_car\" depart=\"10.0\"><route edges=\"no_such_edge\"/></vehicle>\n"
             "</routes>");
  sc.append("scenario.pbtxt", "sumo_args: \"--route-steps\" sumo_args: \"1\"\n");
  const std::string log = tempPath("hypark_faults_sumo_error.log");
  const auto r = runHypark("run " + sc.dir() + " --json --log " + log);
  EXPECT_EQ(r.status, kExitSimulationError) << r.out << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "error");
  const std::string reason = j["reason"];
  EXPECT_NE(reason.find("SUMO failed in the step from t = "), std::string::npos) << reason;
  EXPECT_NE(reason.find("The edge 'no_such_edge' within the route for vehicle 'lost' is not known."), std::string::npos)
      << reason;
  EXPECT_EQ(reason.find('\n'), std::string::npos);
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("no_such_edge"), std::string::npos) << r.err;

  const RunRecord run = readRunLog(log);
  ASSERT_TRUE(run.outcome.has_value());
  EXPECT_EQ(run.outcome->status, RunStatus::Error);
  EXPECT_EQ(run.outcome->reason, reason);
  ASSERT_TRUE(run.take_over.has_value());  // mid-run: the ego was taken over and driven
  ASSERT_FALSE(run.steps.empty());
  EXPECT_GT(run.steps.back().t_s, run.take_over->t_s);
  expectLogEndsWithOutcome(log, "error");
  fs::remove(log);
}

// --- The simulation ends first ---------------------------------------------

TEST(RunFaults, TheSimulationEndingBeforeTheManeuverIsAnErrorOutcome) {
  // The ego is taken over at 2.1 s; its maneuver takes about 15 s more.
  ScenarioCopy cfg_end("angled_lot", "end_cfg");
  cfg_end.replace("angled.sumocfg", "<end value=\"120\"/>", "<end value=\"8\"/>");
  ScenarioCopy flag_end("angled_lot", "end_flag");
  flag_end.append("scenario.pbtxt", "sumo_args: \"--end\" sumo_args: \"8\"\n");
  for (const ScenarioCopy* sc : {&cfg_end, &flag_end}) {
    const std::string log = tempPath("hypark_faults_end.log");
    const auto r = runHypark("run " + sc->dir() + " --json --log " + log);
    EXPECT_EQ(r.status, kExitSimulationError) << sc->dir() << ": " << r.out << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["status"], "error");
    EXPECT_EQ(j["reason"], "the simulation ends at t = 8.000000 s (SUMO's end time) before the maneuver finished");
    EXPECT_TRUE(isOneLine(r.err)) << r.err;
    const RunRecord run = readRunLog(log);
    ASSERT_TRUE(run.outcome.has_value());
    EXPECT_EQ(run.outcome->reason, j["reason"]);
    ASSERT_FALSE(run.steps.empty());
    EXPECT_LE(run.steps.back().t_s, 8.0 + 1e-9);  // no step past SUMO's end
    expectLogEndsWithOutcome(log, "error");
    fs::remove(log);
  }
}

TEST(RunFaults, TheSimulationEndingBeforeTheEgoArrivesAfterTheHandBackIsAnErrorOutcome) {
  // The garage: handed back at about 18.7 s, the ego arrives at 31.5 s.
  ScenarioCopy sc("garage", "end_hand_back");
  sc.append("scenario.pbtxt", "sumo_args: \"--end\" sumo_args: \"25\"\n");
  const std::string log = tempPath("hypark_faults_end_hand_back.log");
  const auto r = runHypark("run " + sc.dir() + " --json --log " + log);
  EXPECT_EQ(r.status, kExitSimulationError) << r.out << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "error");
  EXPECT_EQ(j["reason"],
            "the simulation ends at t = 25.000000 s (SUMO's end time) before the ego arrived after the hand-back");
  const RunRecord run = readRunLog(log);
  ASSERT_FALSE(run.steps.empty());
  EXPECT_TRUE(run.steps.back().sumo_driven);  // it was handed back
  EXPECT_LE(run.steps.back().t_s, 25.0 + 1e-9);
  expectLogEndsWithOutcome(log, "error");
  fs::remove(log);
}

TEST(RunFaults, AnEgoDepartingAfterTheEndNeverAppearsAndSumoIsNotSteppedPastItsEnd) {
  // The ego departs at 2 s: after the sumocfg's end of 1.5 s, and after --end 1.
  ScenarioCopy late("angled_lot", "late_ego");
  late.replace("angled.sumocfg", "<end value=\"120\"/>", "<end value=\"1.5\"/>");
  ScenarioCopy early_end("angled_lot", "early_end");
  early_end.append("scenario.pbtxt", "sumo_args: \"--end\" sumo_args: \"1\"\n");
  for (const auto& [sc, reason] :
       {std::pair{&late,
                  "the ego \"ego\" never appeared before the end (t = 1.5 s, SUMO's end time; it departs at "
                  "t = 2 s)"},
        std::pair{&early_end,
                  "the ego \"ego\" never appeared before the end (t = 1 s, SUMO's end time; it departs at t = 2 s)"}}) {
    const std::string log = tempPath("hypark_faults_late_ego.log");
    const auto r = runHypark("run " + sc->dir() + " --json --log " + log);
    EXPECT_EQ(r.status, kExitSimulationError) << sc->dir() << ": " << r.out << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["status"], "error");
    EXPECT_EQ(j["reason"], reason);
    EXPECT_TRUE(isOneLine(r.err)) << r.err;
    const RunRecord run = readRunLog(log);
    EXPECT_FALSE(run.take_over.has_value());  // never taken over: no step of SUMO past its end
    ASSERT_TRUE(run.outcome.has_value());
    EXPECT_EQ(run.outcome->reason, reason);
    expectLogEndsWithOutcome(log, "error");
    fs::remove(log);
  }
}

// --- SUMO removing the ego --------------------------------------------------

TEST(RunFaults, AnEgoVaporizedAfterTheHandBackIsAnErrorNotAnArrival) {
  // Park out of the garage: SUMO's driver takes the ego to the door, where a
  // vaporizer on the exit edge removes it. SUMO lists it as arrived; it did
  // not get to the end of its route.
  ScenarioCopy sc("garage", "vaporized");
  sc.replace("garage.add.xml", "</additional>",
             "    <vaporizer id=\"garage_exit\" begin=\"0\" end=\"1000\"/>\n</additional>");
  const std::string log = tempPath("hypark_faults_vaporized.log");
  const auto r = runHypark("run " + sc.dir() + " --json --log " + log);
  EXPECT_EQ(r.status, kExitSimulationError) << r.out << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "error");
  const std::string reason = j["reason"];
  EXPECT_EQ(reason.rfind("the ego \"ego\" left the simulation at t = ", 0), 0u) << reason;
  EXPECT_NE(reason.find("on edge \"garage_aisle\", short of the end of its route"), std::string::npos) << reason;
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  const RunRecord run = readRunLog(log);
  ASSERT_TRUE(run.outcome.has_value());
  EXPECT_EQ(run.outcome->reason, reason);
  for (const RunStep& s : run.steps) EXPECT_FALSE(s.arrived) << "t = " << s.t_s;
  expectLogEndsWithOutcome(log, "error");
  fs::remove(log);
  // The same garage without the vaporizer exits.
  EXPECT_EQ(runHypark("run " + shippedScenario("garage") + " --json").status, kExitOk);
}

}  // namespace
}  // namespace hypark
