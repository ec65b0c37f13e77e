// The integrity of `hypark run --log` logs, end to end with the real binary:
// every record's CRC-32 catches a flipped byte, a log in use by another run
// is refused, and only a finished run replaces an earlier log (a refused run
// leaves it as it was, a killed one leaves LOG.partial).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "io/exit_codes.h"
#include "io/input_error.h"
#include "io/log_reader.h"
#include "io/run_log.h"
#include "support/hypark_command.h"
#include "support/scratch_dir.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;
using test::CommandRun;
using test::fileText;
using test::isOneLine;
using test::runHypark;
using test::shippedScenario;
using test::writeFileText;

/// parseLog's message for `bytes`, or "" when it reads them.
std::string errorOf(const std::string& bytes, const std::string& name) {
  try {
    parseLog(bytes, name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// `hypark run SCENARIO --log LOG` slowed to 20 ms of wall time per step, in
/// the background: the pid, to signal and wait for.
pid_t startSlowRun(const std::string& scenario, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::freopen("/dev/null", "w", stdout);
    ::freopen("/dev/null", "w", stderr);
    ::execl(HYPARK_BINARY, HYPARK_BINARY, "run", scenario.c_str(), "--log", log.c_str(), "--test-step-delay-ms", "20",
            static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

/// Waits until the run's LOG.partial holds `steps` steps; false after 30 s.
bool waitForSteps(const std::string& log, std::size_t steps) {
  for (int i = 0; i < 1200; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    try {
      if (fs::exists(log + ".partial") && readRunLog(log + ".partial").steps.size() >= steps) return true;
    } catch (const std::exception&) {
      // the header is not written yet
    }
  }
  return false;
}

class LogIntegrity : public testing::Test {
 protected:
  /// A finished run's log at `log`: its bytes.
  std::string runTo(const std::string& log, const std::string& scenario = "garage") {
    const CommandRun r = runHypark("run " + shippedScenario(scenario) + " --log " + log);
    EXPECT_EQ(r.status, 0) << r.err;
    return fileText(log);
  }
  test::ScratchDir dir_{"hypark_log_integrity"};
};

TEST_F(LogIntegrity, EveryFlippedByteOfARealLogsMiddleRecordIsACorruptRecordAtItsOffset) {
  const std::string log = dir_.path("garage.log"), bad = dir_.path("flipped.log");
  const std::string bytes = runTo(log);
  const LogReadResult read = readLog(log);
  const std::size_t k = read.records.size() / 2;
  ASSERT_TRUE(read.records[k].has_step());
  const std::size_t from = read.record_offsets[k], to = read.record_offsets[k + 1];
  const std::string want = bad + ": corrupt record at byte " + std::to_string(from) + " (";
  int flips = 0;
  for (std::size_t i = from; i < to; ++i) {
    for (const unsigned char mask : {0x01, 0x04, 0x20, 0x80, 0xFF}) {
      std::string b = bytes;
      b[i] = static_cast<char>(b[i] ^ mask);
      const std::string msg = errorOf(b, bad);
      ASSERT_EQ(msg.rfind(want, 0), 0u) << "byte " << i << " ^ " << int(mask) << ": " << msg;
      ++flips;
    }
  }
  EXPECT_EQ(flips, 5 * static_cast<int>(to - from));
  // Through the command line: a one-line error naming the file and the offset,
  // the exit status of a broken input, from inspect, replay and render alike.
  for (const std::size_t i : {from, from + 1, from + 5, (from + to) / 2, to - 1}) {
    std::string b = bytes;
    b[i] = static_cast<char>(b[i] ^ 0x01);
    writeFileText(bad, b);
    for (const std::string& command : {"inspect " + bad, "replay " + bad, "render " + bad + " --svg " + bad + ".svg"}) {
      const CommandRun r = runHypark(command);
      EXPECT_EQ(r.status, kExitBadInput) << command << ": " << r.err;
      EXPECT_TRUE(isOneLine(r.err)) << command << ": " << r.err;
      EXPECT_NE(r.err.find("corrupt record at byte " + std::to_string(from) + " ("), std::string::npos)
          << command << ": " << r.err;
    }
  }
}

TEST_F(LogIntegrity, ASecondRunOnALogInUseIsRefusedAndTheFirstFinishesIntact) {
  const std::string log = dir_.path("busy.log");
  const pid_t first = startSlowRun(shippedScenario("angled_lot"), log);
  ASSERT_GT(first, 0);
  ASSERT_TRUE(waitForSteps(log, 5)) << "the first run never got to its steps";
  const CommandRun second = runHypark("run " + shippedScenario("garage") + " --log " + log);
  EXPECT_EQ(second.status, kExitOutputError) << second.err;
  EXPECT_TRUE(isOneLine(second.err)) << second.err;
  EXPECT_NE(second.err.find("cannot write log " + log + ": another hypark is writing it"), std::string::npos)
      << second.err;
  EXPECT_EQ(second.out, "") << "the refused run must not start";
  int status = 0;
  ASSERT_EQ(::waitpid(first, &status, 0), first);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), kExitOk);
  const RunRecord run = readRunLog(log);
  EXPECT_FALSE(run.truncated_tail) << run.warning;
  ASSERT_TRUE(run.outcome.has_value());
  EXPECT_EQ(run.outcome->status, RunStatus::Parked);
  EXPECT_EQ(run.header.scenario->name, "angled_lot");
  EXPECT_FALSE(fs::exists(log + ".partial"));
}

TEST_F(LogIntegrity, ALockHeldByAnotherProcessIsRefusedAndTheEarlierLogKept) {
  const std::string log = dir_.path("held.log");
  const std::string before = runTo(log);
  // Another process's writer holds the lock: a child of this test.
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t holder = ::fork();
  ASSERT_GE(holder, 0);
  if (holder == 0) {
    const int fd = ::open((log + ".partial").c_str(), O_WRONLY | O_CREAT, 0644);
    if (fd < 0 || ::flock(fd, LOCK_EX) != 0) _exit(1);
    (void)!::write(ready[1], "x", 1);
    ::pause();  // until the test kills it
    _exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  const CommandRun r = runHypark("run " + shippedScenario("angled_lot") + " --log " + log);
  EXPECT_EQ(r.status, kExitOutputError) << r.err;
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find(log + ".partial is locked"), std::string::npos) << r.err;
  const CommandRun plan = runHypark("plan --example parallel --k 1 --log " + log);
  EXPECT_EQ(plan.status, kExitOutputError) << plan.err;
  EXPECT_EQ(fileText(log), before);
  // The lock dies with its holder, however it dies.
  ::kill(holder, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(holder, &status, 0), holder);
  ::close(ready[0]);
  ::close(ready[1]);
  EXPECT_EQ(runHypark("plan --example parallel --k 1 --log " + log).status, 0);
  EXPECT_NE(fileText(log), before);
  EXPECT_FALSE(fs::exists(log + ".partial"));
}

TEST_F(LogIntegrity, ARunRefusedAfterSumoStartedKeepsTheEarlierLog) {
  const std::string log = dir_.path("kept.log");
  const std::string before = runTo(log);
  // An unknown --exit-to lane, found once SUMO has started.
  CommandRun r = runHypark("run " + shippedScenario("garage") + " --exit-to nolane_0:3 --log " + log);
  EXPECT_EQ(r.status, kExitBadInput) << r.err;
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("nolane_0"), std::string::npos) << r.err;
  EXPECT_EQ(fileText(log), before);
  EXPECT_FALSE(fs::exists(log + ".partial"));
  // A parking area without lots as the goal.
  test::ScratchDir lot("hypark_log_integrity_lot");
  fs::copy(shippedScenario("angled_lot"), lot.dir(), fs::copy_options::recursive);
  std::string add = fileText(lot.path("angled.add.xml"));
  const std::string close = "</additional>";
  const auto at = add.rfind(close);
  ASSERT_NE(at, std::string::npos);
  add.insert(at,
             "    <parkingArea id=\"no_lots\" lane=\"aisle_0\" startPos=\"2\" endPos=\"8\" roadsideCapacity=\"0\"/>\n");
  lot.write("angled.add.xml", add);
  r = runHypark("run " + lot.dir() + " --goal no_lots --log " + log);
  EXPECT_EQ(r.status, kExitBadInput) << r.err << r.out;
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("no_lots"), std::string::npos) << r.err;
  EXPECT_EQ(fileText(log), before);
  EXPECT_FALSE(fs::exists(log + ".partial"));
  EXPECT_EQ(runHypark("inspect " + log).status, 0);
}

TEST_F(LogIntegrity, AKilledRunLeavesItsPartialLogAndTheEarlierLog) {
  const std::string log = dir_.path("killed.log");
  const std::string before = runTo(log, "garage");
  const pid_t pid = startSlowRun(shippedScenario("angled_lot"), log);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(waitForSteps(log, 5)) << "the run never got to its steps";
  ::kill(pid, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(fileText(log), before);
  const RunRecord partial = readRunLog(log + ".partial");
  EXPECT_GE(partial.steps.size(), 5u);
  EXPECT_FALSE(partial.outcome.has_value());
  EXPECT_EQ(partial.header.scenario->name, "angled_lot");
  // The next run takes the lock the dead one held and replaces both.
  runTo(log, "angled_lot");
  EXPECT_TRUE(readRunLog(log).outcome.has_value());
  EXPECT_FALSE(fs::exists(log + ".partial"));
}

}  // namespace
}  // namespace hypark
