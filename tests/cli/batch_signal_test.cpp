// `hypark batch` stopped by SIGTERM while runs are in flight: every finished
// row is kept, the runs in flight are killed and are not rows, nothing of
// them is left running, and running the batch again finishes it with
// exactly the expected rows (none twice, none lost).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "batch/batch_csv.h"
#include "io/exit_codes.h"
#include "support/batch_rows.h"
#include "support/hypark_command.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;
using test::runHypark;
using test::shippedScenario;
using test::tempPath;

/// Processes whose command line mentions `text` (the batch's children name
/// its output folder in their --log argument).
int processesMentioning(const std::string& text) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string pid = entry.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos || pid == std::to_string(::getpid())) continue;
    std::ifstream in(entry.path() / "cmdline", std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    if (s.str().find(text) != std::string::npos) ++n;
  }
  return n;
}

TEST(BatchSignal, SigtermKeepsFinishedRowsDropsRunsInFlightAndTheBatchResumesExactly) {
  const std::string dir = tempPath("hypark_batch_sigterm");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string out = dir + "/out", spec = dir + "/spec.pbtxt";
  // 8 runs, two at a time; 10 ms of wall time after every simulation step
  // makes each run last a few seconds, so runs are in flight at the signal.
  std::ofstream(spec)
      << "scenarios: \"" << shippedScenario("angled_lot") << "\"\n"
      << "seeds: 1 seeds: 2 seeds: 3 seeds: 4 seeds: 5 seeds: 6 seeds: 7 seeds: 8\n"
      << "configs { name: \"cprm\" planner { k: 1 } extra_args: \"--test-step-delay-ms\" extra_args: \"10\" }\n"
      << "jobs: 2\n";
  const std::string csv = out + "/results.csv";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::freopen("/dev/null", "w", stderr);
    ::execl(HYPARK_BINARY, HYPARK_BINARY, "batch", spec.c_str(), "--output", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait for the first finished rows: the next two runs are then in flight.
  test::waitForBatchRows(csv, 2, 60);
  ::kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), kExitSignalBase + SIGTERM);
  EXPECT_EQ(processesMentioning(out), 0) << "a run of the stopped batch is still running";

  const std::vector<BatchRow> before = readCsvFile(csv);
  ASSERT_GE(before.size(), 2u);
  ASSERT_LT(before.size(), 8u) << "the batch finished before it could be stopped";
  for (const BatchRow& r : before)  // a killed run is not a result
    EXPECT_EQ(r.status(), "parked") << r.run_id << ": " << r.status() << " " << r.outcome.reason;

  const auto again = runHypark("batch " + spec + " --output " + out);
  ASSERT_EQ(again.status, kExitOk) << again.err;
  const std::vector<BatchRow> after = readCsvFile(csv);
  ASSERT_EQ(after.size(), 8u);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < after.size(); ++i) {
    EXPECT_EQ(after[i].index, static_cast<int>(i));
    EXPECT_TRUE(ids.insert(after[i].run_id).second) << "twice: " << after[i].run_id;
    EXPECT_EQ(after[i].status(), "parked") << after[i].run_id << ": " << after[i].outcome.reason;
    EXPECT_EQ(after[i].seed, i + 1);
    EXPECT_GT(after[i].max_rss_kb, 10 * 1024) << after[i].run_id;  // a run with SUMO takes tens of MiB
  }
  for (const BatchRow& b : before) {  // finished before the signal: kept, not run again
    ASSERT_LT(static_cast<std::size_t>(b.index), after.size());
    EXPECT_EQ(after[static_cast<std::size_t>(b.index)].run_id, b.run_id);
    EXPECT_EQ(after[static_cast<std::size_t>(b.index)].wall_s, b.wall_s) << b.run_id;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hypark
