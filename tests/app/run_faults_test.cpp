// Faults under `hypark run`, end to end with the real binary and real SUMO:
// SIGINT and SIGTERM in the middle of a maneuver must end the run with a
// clear outcome in the log and its own exit status, never a crash or a hang.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "app/exit_codes.h"
#include "io/log_reader.h"
#include "io/run_log.h"
#include "support/hypark_command.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;
using test::shippedScenario;
using test::tempPath;

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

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
  const std::string cmd = "HYPARK_PROTO_PY=" + proto_py + " PYTHONDONTWRITEBYTECODE=1 /usr/bin/python3 -c '"
                          "import sys; sys.path.insert(0, \"" + std::string(HYPARK_SOURCE_DIR) + "/tools\"); "
                          "from hypark_log import read_log; l = read_log(sys.argv[1]); r = l.records[-1]; "
                          "print(r.WhichOneof(\"record\"), r.outcome.status, l.truncated_tail)' " + log + " >" + out;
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
  const std::string log = tempPath("hypark_faults_sig" + tag + ".log"), fcd = tempPath("hypark_faults_sig" + tag + ".fcd.xml");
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
  // Wait until the run has driven a few steps (the log is readable while it grows).
  std::size_t steps = 0;
  for (int i = 0; i < 1200 && steps < 5; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    try {
      if (fs::exists(log)) steps = readRunLog(log).steps.size();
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
  EXPECT_NE(trace.find("</fcd-export>"), std::string::npos) << trace.substr(trace.size() > 200 ? trace.size() - 200 : 0);
  fs::remove(log);
  fs::remove(fcd);
}

INSTANTIATE_TEST_SUITE_P(Faults, RunSignal, ::testing::Values(SIGTERM, SIGINT),
                         [](const auto& info) { return std::string(info.param == SIGINT ? "SIGINT" : "SIGTERM"); });

}  // namespace
}  // namespace hypark
