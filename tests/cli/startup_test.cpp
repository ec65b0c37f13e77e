// The `hypark` front and hypark-sumo: plan, inspect and render run in a
// process that never loads libsumo (its ~220 shared libraries cost ~200 ms
// of start-up); every other command is handed over to hypark-sumo, and a
// front without it says so in one line.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "io/exit_codes.h"
#include "io/log_reader.h"
#include "sumo/sumo_version.h"
#include "support/hypark_command.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;
using test::CommandRun;
using test::runHypark;
using test::ScratchDir;

/// stdout of a shell command.
std::string outputOf(const std::string& command) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  ::pclose(p);
  return out;
}

/// Runs `hypark ARGS` with the dynamic loader listing every library it loads
/// (LD_DEBUG=libs, on stderr, set for hypark alone): the exit status, and in
/// `err` the loader's trace with hypark's own messages.
CommandRun runHyparkListingLibraries(const std::string& args) {
  const std::string marker = "hypark exit status: ";
  const std::string out = outputOf("LD_DEBUG=libs " + std::string(HYPARK_BINARY) + " " + args +
                                   " 2>&1 >/dev/null; echo \"" + marker + "$?\"");
  CommandRun r;
  const std::size_t at = out.rfind(marker);
  if (at == std::string::npos) return r;
  r.err = out.substr(0, at);
  r.status = std::stoi(out.substr(at + marker.size()));
  return r;
}

/// The loader's trace names each library it initialises ("calling init: PATH").
void expectNoLibsumoLoaded(const CommandRun& r, const std::string& what) {
  EXPECT_NE(r.err.find("calling init:"), std::string::npos) << what << ": LD_DEBUG gave no trace:\n" << r.err;
  EXPECT_EQ(r.err.find("libsumocpp"), std::string::npos) << what << " loaded libsumo";
}

TEST(Startup, FrontDoesNotLinkLibsumo) {
  const std::string libraries = outputOf("ldd " + std::string(HYPARK_BINARY));
  EXPECT_NE(libraries.find("libc.so"), std::string::npos) << libraries;
  EXPECT_EQ(libraries.find("libsumocpp"), std::string::npos) << libraries;
}

TEST(Startup, PlanInspectAndRenderNeverLoadLibsumo) {
  const ScratchDir scratch("startup");
  const std::string log = scratch.path("plan.log");
  const CommandRun plan = runHyparkListingLibraries("plan --example reverse-in --json --log " + log);
  ASSERT_EQ(plan.status, kExitOk) << plan.err;
  expectNoLibsumoLoaded(plan, "plan");
  const CommandRun inspect = runHyparkListingLibraries("inspect " + log);
  ASSERT_EQ(inspect.status, kExitOk) << inspect.err;
  expectNoLibsumoLoaded(inspect, "inspect");
  const CommandRun render = runHyparkListingLibraries("render " + log + " --svg " + scratch.path("plan.svg"));
  ASSERT_EQ(render.status, kExitOk) << render.err;
  expectNoLibsumoLoaded(render, "render");
  EXPECT_TRUE(fs::exists(scratch.path("plan.svg")));
}

TEST(Startup, PlanLogNamesTheSumoVersionLibsumoReports) {
  const ScratchDir scratch("startup_version");
  const std::string log = scratch.path("plan.log");
  ASSERT_EQ(runHypark("plan --example parallel --log " + log).status, kExitOk);
  const LogReadResult read = readLog(log);
  ASSERT_FALSE(read.records.empty());
  ASSERT_TRUE(read.records.front().has_header());
  EXPECT_EQ(read.records.front().header().sumo_version(), sumoVersion());
}

TEST(Startup, SumoCommandsAreHandedOverWithTheirHelpAndStatus) {
  const CommandRun help = runHypark("--help");
  ASSERT_EQ(help.status, kExitOk) << help.err;
  for (const char* command : {"plan", "inspect", "run", "replay", "render", "batch", "merge"})
    EXPECT_NE(help.out.find(std::string("\n  ") + command + " "), std::string::npos) << command << ":\n" << help.out;
  // A flag error of a SUMO command: hypark-sumo's one line and status, under the name it was called by.
  const CommandRun bad = runHypark("run --no-such-flag");
  EXPECT_EQ(bad.status, kExitBadInput);
  EXPECT_EQ(bad.err.rfind("hypark: ", 0), 0u) << bad.err;
  EXPECT_NE(bad.err.find("--no-such-flag"), std::string::npos) << bad.err;
  const CommandRun version = runHypark("--version");
  EXPECT_EQ(version.status, kExitOk);
  EXPECT_NE(version.out.find('.'), std::string::npos) << version.out;
}

TEST(Startup, FrontWithoutHyparkSumoSaysSoAndStillPlans) {
  const ScratchDir scratch("startup_alone");
  const std::string front = scratch.path("hypark");
  fs::copy_file(HYPARK_BINARY, front);
  const std::string err_file = scratch.path("err");
  const int status = std::system((front + " run " + test::shippedScenario("garage") + " 2>" + err_file).c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), kExitNotInstalled);
  const std::string err = outputOf("cat " + err_file);
  // The front looks where /proc/self/exe says it is: symlinks resolved.
  const fs::path dir = fs::canonical(scratch.dir());
  EXPECT_EQ(err,
            "hypark: the SUMO commands (run, replay, batch, merge) need hypark-sumo, which is not installed: "
            "looked for " +
                (dir / "hypark-sumo").string() + " and " + (dir.parent_path() / "libexec/hypark/hypark-sumo").string() +
                "\n");
  EXPECT_EQ(std::system((front + " plan --example forward-in >/dev/null").c_str()), 0);
}

}  // namespace
}  // namespace hypark
