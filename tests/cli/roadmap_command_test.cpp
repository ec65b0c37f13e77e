// End-to-end tests of `hypark roadmap build` and `hypark plan --roadmap`:
// the real binary, its exit status, stdout and stderr.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "io/exit_codes.h"
#include "support/hypark_command.h"

namespace hypark {
namespace {

using test::CommandRun;

TEST(RoadmapCommand, BuildThenPlanOnTheFileGivesThePlanOfABuildingRun) {
  const test::ScratchDir dir("roadmap_command");
  const std::string file = dir.path("reverse_in.pb");
  const CommandRun build = test::runHypark("roadmap build --example reverse-in --k 3 --seed 2 -o " + file);
  ASSERT_EQ(build.status, kExitOk) << build.err;
  EXPECT_NE(build.out.find("roadmap(s)"), std::string::npos) << build.out;
  EXPECT_NE(build.out.find(file), std::string::npos) << build.out;
  EXPECT_GT(test::fileText(file).size(), 1000u);
  const CommandRun loaded = test::runHypark("plan --example reverse-in --k 3 --seed 2 --json --roadmap " + file);
  ASSERT_EQ(loaded.status, kExitOk) << loaded.err;
  const CommandRun fresh = test::runHypark("plan --example reverse-in --k 3 --seed 2 --json");
  ASSERT_EQ(fresh.status, kExitOk) << fresh.err;
  const auto a = nlohmann::json::parse(loaded.out), b = nlohmann::json::parse(fresh.out);
  for (const char* key : {"cost", "length_m", "cusps", "duration_s", "min_clearance_m", "input_lengths_m"})
    EXPECT_EQ(a[key], b[key]) << key;
}

TEST(RoadmapCommand, AFileOfAnotherSeedIsRefusedInOneLineNamingTheKeyPart) {
  const test::ScratchDir dir("roadmap_command_seed");
  const std::string file = dir.path("reverse_in.pb");
  ASSERT_EQ(test::runHypark("roadmap build --example reverse-in --k 1 --seed 2 -o " + file).status, kExitOk);
  const CommandRun r = test::runHypark("plan --example reverse-in --k 1 --seed 3 --roadmap " + file);
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_TRUE(test::isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("key part \"seed\" differs"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  const CommandRun lot = test::runHypark("plan --example parallel --k 1 --seed 2 --roadmap " + file);
  EXPECT_EQ(lot.status, kExitBadInput);
  EXPECT_TRUE(test::isOneLine(lot.err)) << lot.err;
  EXPECT_NE(lot.err.find("differs"), std::string::npos) << lot.err;
}

TEST(RoadmapCommand, ATruncatedFileIsOneLineAndExitOne) {
  const test::ScratchDir dir("roadmap_command_truncated");
  const std::string file = dir.path("reverse_in.pb");
  ASSERT_EQ(test::runHypark("roadmap build --example reverse-in --k 1 -o " + file).status, kExitOk);
  const std::string bytes = test::fileText(file);
  const std::string cut = dir.write("cut.pb", bytes.substr(0, bytes.size() * 2 / 3));
  const CommandRun r = test::runHypark("plan --example reverse-in --k 1 --roadmap " + cut);
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_TRUE(test::isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find(cut), std::string::npos) << r.err;
  const CommandRun missing = test::runHypark("plan --example reverse-in --roadmap " + dir.path("none.pb"));
  EXPECT_EQ(missing.status, kExitBadInput);
  EXPECT_TRUE(test::isOneLine(missing.err)) << missing.err;
  const CommandRun no_output = test::runHypark("roadmap build --example reverse-in");
  EXPECT_EQ(no_output.status, kExitBadInput);
  EXPECT_TRUE(test::isOneLine(no_output.err)) << no_output.err;
}

}  // namespace
}  // namespace hypark
