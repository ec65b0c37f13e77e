// `hypark merge` knows what it should contain: shards of real batches (the
// real binary, real SUMO runs) merged when complete, refused naming the
// missing shard and runs when not (unless --allow-partial), refused when a
// folder is of another spec or a run is given twice; and `hypark batch`
// refusing a folder that holds another spec's or shard's runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "batch/batch_csv.h"
#include "io/exit_codes.h"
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

/// Spec A (4 runs) in two shards, and shard 1/2 of spec B (another seed):
/// run once for every test of this file.
class Merge : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<test::ScratchDir>("hypark_merge");
    const std::string lot = shippedScenario("angled_lot");
    spec_a_ = dir_->write("a.pbtxt", "scenarios: \"" + lot +
                                         "\" seeds: 1 seeds: 2 seeds: 3 seeds: 4 configs { name: \"cprm\" planner { "
                                         "k: 1 } } jobs: 2 time_limit_s: 120\n");
    spec_b_ = dir_->write("b.pbtxt", "scenarios: \"" + lot +
                                         "\" seeds: 7 seeds: 8 configs { name: \"cprm\" planner { k: 1 } } "
                                         "time_limit_s: 120\n");
    for (const auto& [spec, shard, out] :
         {std::tuple{spec_a_, "0/2", path("s0")}, std::tuple{spec_a_, "1/2", path("s1")},
          std::tuple{spec_b_, "1/2", path("other")}}) {
      const CommandRun r = runHypark("batch " + spec + " --shard " + shard + " --output " + out);
      ASSERT_EQ(r.status, 0) << r.err;
    }
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static std::string path(const std::string& name) { return dir_->path(name); }
  /// A copy of shard folder `from`, named `name`.
  static std::string copy(const std::string& from, const std::string& name) {
    fs::remove_all(path(name));
    fs::copy(path(from), path(name), fs::copy_options::recursive);
    return path(name);
  }

  static inline std::unique_ptr<test::ScratchDir> dir_;
  static inline std::string spec_a_, spec_b_;
};

TEST_F(Merge, TheCompleteShardsMergeAndTheMergedFolderIsTheWholeBatch) {
  const std::string out = path("merged_whole");
  const CommandRun r = runHypark("merge " + path("s1") + " " + path("s0") + " --output " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "merge: 4 runs in " + out + "/results.csv\n");
  EXPECT_EQ(readCsvFile(out + "/results.csv").size(), 4u);
  EXPECT_EQ(fileText(out + "/summary.md").find("partial"), std::string::npos);
  const auto whole = nlohmann::json::parse(fileText(out + "/shard.json"));
  EXPECT_EQ(whole["shard"], "0/1");
  EXPECT_EQ(whole["run_indices"], nlohmann::json({0, 1, 2, 3}));
  // The digest the shards recorded is the spec's, as `batch --check` prints it.
  const auto s0 = nlohmann::json::parse(fileText(path("s0") + "/shard.json"));
  EXPECT_EQ(s0["shard"], "0/2");
  EXPECT_EQ(s0["runs_total"], 4);
  EXPECT_EQ(s0["run_indices"], nlohmann::json({0, 2}));
  const CommandRun check = runHypark("batch " + spec_a_ + " --check");
  ASSERT_EQ(check.status, 0) << check.err;
  EXPECT_EQ(check.out, spec_a_ + ": 4 runs, sha256 " + s0["spec_sha256"].get<std::string>() + "\n");
}

TEST_F(Merge, AShardThatNeverStartedIsNamedWithItsRunsAndNothingIsWritten) {
  const std::string out = path("merged_missing"), never = path("never_started");
  const CommandRun r = runHypark("merge " + path("s0") + " " + never + " --output " + out);
  EXPECT_EQ(r.status, kExitIncompleteMerge) << r.err;
  EXPECT_EQ(r.err,
            "hypark merge: 2 of 4 runs are missing: shard 1/2 (no folder of it): runs 1, 3; folders that do "
            "not exist: " +
                never + " (finish those shards, or merge with --allow-partial)\n");
  EXPECT_FALSE(fs::exists(out + "/results.csv"));
  EXPECT_FALSE(fs::exists(out + "/summary.md"));
}

TEST_F(Merge, ACancelledShardIsNamedWithTheRunsItDidNotFinish) {
  const std::string cut = copy("s1", "s1_cancelled");
  // The shard was cancelled after its first run: its last row is not there.
  std::string csv = fileText(cut + "/results.csv");
  csv.erase(csv.rfind('\n', csv.size() - 2) + 1);
  std::ofstream(cut + "/results.csv", std::ios::binary) << csv;
  ASSERT_EQ(readCsvFile(cut + "/results.csv").size(), 1u);
  const CommandRun r = runHypark("merge " + path("s0") + " " + cut + " --output " + path("merged_cut"));
  EXPECT_EQ(r.status, kExitIncompleteMerge) << r.err;
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("1 of 4 runs are missing: shard 1/2 (" + cut + "): runs 3 "), std::string::npos) << r.err;
}

TEST_F(Merge, AllowPartialMergesWhatThereIsAndTheSummarySaysSo) {
  const std::string out = path("merged_partial");
  const CommandRun r = runHypark("merge " + path("s0") + " --allow-partial --output " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "merge: 2 runs in " + out + "/results.csv (partial: 2 of 4 runs)\n");
  EXPECT_EQ(readCsvFile(out + "/results.csv").size(), 2u);
  EXPECT_NE(fileText(out + "/summary.md").find("- partial: 2 of 4 runs"), std::string::npos);
  EXPECT_FALSE(fs::exists(out + "/shard.json"));  // not a whole batch
}

TEST_F(Merge, AShardOfAnotherSpecIsRefusedNamingTheFolder) {
  const CommandRun r = runHypark("merge " + path("s0") + " " + path("other") + " --output " + path("merged_mixed"));
  EXPECT_EQ(r.status, kExitBadInput) << r.err;
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_EQ(r.err.rfind("hypark merge: " + path("other") + " is a shard of another spec (" + spec_b_, 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(path("merged_mixed") + "/results.csv"));
  // With --spec the folders are held to the spec itself, the first one too.
  const CommandRun s =
      runHypark("merge --spec " + spec_a_ + " " + path("other") + " " + path("s0") + " --output " + path("m2"));
  EXPECT_EQ(s.status, kExitBadInput) << s.err;
  EXPECT_NE(s.err.find(path("other") + " is a shard of another spec"), std::string::npos) << s.err;
}

TEST_F(Merge, ARunInTwoFoldersIsRefused) {
  const std::string again = copy("s0", "s0_again");
  const CommandRun r =
      runHypark("merge " + path("s0") + " " + path("s1") + " " + again + " --output " + path("merged_twice"));
  EXPECT_EQ(r.status, kExitBadInput) << r.err;
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("run 0 ("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is in both " + path("s0") + " and " + again), std::string::npos) << r.err;
}

TEST_F(Merge, ABatchIntoAFolderOfAnotherSpecOrShardIsRefusedAndTheFolderKept) {
  const std::string folder = copy("s0", "s0_kept");
  const std::string before = fileText(folder + "/results.csv");
  const CommandRun other = runHypark("batch " + spec_b_ + " --shard 0/2 --output " + folder);
  EXPECT_EQ(other.status, kExitBadInput) << other.err;
  EXPECT_TRUE(isOneLine(other.err)) << other.err;
  EXPECT_NE(other.err.find(folder + " holds a batch of another spec (" + spec_a_), std::string::npos) << other.err;
  const CommandRun shard = runHypark("batch " + spec_a_ + " --shard 1/2 --output " + folder);
  EXPECT_EQ(shard.status, kExitBadInput) << shard.err;
  EXPECT_NE(shard.err.find(folder + " holds shard 0/2 of this spec, not 1/2"), std::string::npos) << shard.err;
  EXPECT_EQ(fileText(folder + "/results.csv"), before);
  // The same spec and shard again resumes: nothing to do, nothing changed.
  const CommandRun same = runHypark("batch " + spec_a_ + " --shard 0/2 --output " + folder);
  EXPECT_EQ(same.status, 0) << same.err;
  EXPECT_EQ(readCsvFile(folder + "/results.csv").size(), 2u);
}

}  // namespace
}  // namespace hypark
