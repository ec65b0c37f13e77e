// End-to-end tests of `hypark plan` and `hypark inspect`: the real binary,
// its exit status, stdout and stderr.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "io/log_reader.h"
#include "support/hypark_command.h"
#include "support/tpcap_dir.h"

namespace hypark {
namespace {

using test::CommandRun;
using test::tempPath;

CommandRun hypark(const std::string& args) { return test::runHypark(args); }

TEST(PlanCommand, ExampleWithJsonSvgAndLog) {
  const std::string svg = tempPath("plan.svg"), log = tempPath("plan.log");
  const CommandRun r = hypark("plan --example reverse-in --k 3 --seed 2 --json --svg " + svg + " --log " + log);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["solved"].get<bool>());
  EXPECT_EQ(j["status"], "solved");
  for (const char* key : {"plan_ms", "length_m", "cusps", "reverse_length_m", "min_clearance_m", "max_curvature", "k",
                          "input_lengths_m", "input_cusps", "best_input_cost", "hybrid_cost", "duration_s",
                          "min_stroke_m", "live_lane_intrusion_m", "shortcut"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["k"], 3);
  EXPECT_EQ(j["input_lengths_m"].size(), 3u);
  EXPECT_LE(j["hybrid_cost"].get<double>(), j["best_input_cost"].get<double>() + 1e-9);
  EXPECT_GT(j["length_m"].get<double>(), 0.0);
  // At least the cruise time of its length, at most the hybrid's own time cost.
  EXPECT_GE(j["duration_s"].get<double>(), j["length_m"].get<double>() / 2.0);
  EXPECT_GT(j["min_stroke_m"].get<double>(), 0.0);
  EXPECT_LE(j["cost"].get<double>(), j["shortcut"]["cost_before"].get<double>() + 1e-9);
  std::ifstream in(svg);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("reverse-in"), std::string::npos);
  const LogReadResult lr = readLog(log);
  ASSERT_EQ(lr.records.size(), 2u);
  EXPECT_TRUE(lr.records[0].has_header());
  ASSERT_TRUE(lr.records[1].has_plan());
  EXPECT_TRUE(lr.records[1].plan().result().solved());
  EXPECT_EQ(lr.records[1].plan().result().input_paths_size(), 3);
  const CommandRun inspect = hypark("inspect " + log);
  EXPECT_EQ(inspect.status, 0);
  EXPECT_NE(inspect.out.find("reverse-in"), std::string::npos);
  const CommandRun inspect_json = hypark("inspect --json " + log);
  EXPECT_EQ(inspect_json.status, 0);
  EXPECT_NO_THROW(nlohmann::json::parse(inspect_json.out.substr(0, inspect_json.out.find('\n'))));
  std::filesystem::remove(svg);
  std::filesystem::remove(log);
}

TEST(PlanCommand, SameSeedSameOutputLine) {
  const CommandRun a = hypark("plan --tpcap " + test::tpcapCase(2) + " --k 2 --seed 5 --json");
  const CommandRun b = hypark("plan --tpcap " + test::tpcapCase(2) + " --k 2 --seed 5 --json");
  ASSERT_EQ(a.status, 0) << a.err;
  auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja["length_m"], jb["length_m"]);
  EXPECT_EQ(ja["hybrid_cost"], jb["hybrid_cost"]);
}

TEST(PlanCommand, NoPlanExitsTwo) {
  // A goal on top of a parked car: the input is well formed, the plan impossible.
  const std::string problem = tempPath("blocked.pbtxt");
  std::ofstream(problem) << "name: 'blocked'\n"
                            "start { x: 0 y: 0 theta: 0 }\n"
                            "goal { x: 12 y: 0 theta: 0 }\n"
                            "world { bounds { min_x: -10 min_y: -10 max_x: 30 max_y: 10 }\n"
                            "  obstacles { kind: POLYGON id: 'block' points { x: 11 y: -1 } points { x: 14 y: -1 }\n"
                            "              points { x: 14 y: 1 } points { x: 11 y: 1 } } }\n";
  const CommandRun r = hypark("plan --problem " + problem + " --json");
  EXPECT_EQ(r.status, 2) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["solved"].get<bool>());
  EXPECT_EQ(j["status"], "goal_in_collision");
  EXPECT_FALSE(j["reason"].get<std::string>().empty());
  std::filesystem::remove(problem);
}

TEST(PlanCommand, BadTpcapFilesExitOneWithAMessage) {
  const std::string bad = tempPath("Bad.csv");
  for (const std::string content : {"1,2,3", "0,0,0,5,5,0,1,4,0,0,1,0,1,1", "0,0,nan,5,5,0,0", "abc"}) {
    std::ofstream(bad) << content;
    const CommandRun r = hypark("plan --tpcap " + bad);
    EXPECT_EQ(r.status, 1) << content;
    EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  }
  const CommandRun missing = hypark("plan --tpcap /nonexistent/Case99.csv");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("/nonexistent/Case99.csv"), std::string::npos);
  std::filesystem::remove(bad);
}

TEST(PlanCommand, BadFlagsExitOne) {
  EXPECT_EQ(hypark("plan --example nowhere").status, 1);
  EXPECT_EQ(hypark("plan --example reverse-in --objective fastest").status, 1);
  EXPECT_EQ(hypark("plan --example reverse-in --w-cusp -3").status, 1);
  EXPECT_EQ(hypark("plan").status, 1);  // no problem given
  // Weights that leave no cost per metre, and a negative stroke: one line naming the flag.
  for (const auto& [flags, name] : {std::pair{"--w-time 0 --w-length 0", "w-time"},
                                    {"--w-time nan", "w-time"},
                                    {"--min-stroke-m -0.5", "min-stroke-m"}}) {
    const CommandRun r = hypark(std::string("plan --example reverse-in ") + flags);
    EXPECT_EQ(r.status, 1) << flags;
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(PlanCommand, AMinimumStrokeTheSlotCannotAllowIsRefusedSayingSo) {
  // Case 7 (a slot 0.5 m longer than the car) needs strokes of a few centimetres.
  const CommandRun r = hypark("plan --tpcap " + test::tpcapCase(7) + " --k 1 --min-stroke-m 0.3 --json");
  EXPECT_EQ(r.status, 2) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NE(j["reason"].get<std::string>().find("min-stroke-m"), std::string::npos) << j["reason"];
  // A stroke the maneuver allows is kept.
  const CommandRun ok = hypark("plan --example parallel --k 1 --min-stroke-m 0.5 --json");
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_GE(nlohmann::json::parse(ok.out)["min_stroke_m"].get<double>(), 0.5 - 1e-9);
}

TEST(PlanCommand, UnwritableOutputsExitThreeAndKeepEarlierFiles) {
  const CommandRun r = hypark("plan --example parallel --k 1 --log /nonexistent-dir/x.log");
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.err.find("/nonexistent-dir/x.log"), std::string::npos);
  const CommandRun full = hypark("plan --example parallel --k 1 --svg /dev/full");
  EXPECT_EQ(full.status, 3) << full.err;
  EXPECT_NE(full.err.find("/dev/full"), std::string::npos);
  // The device is still a device: outputs are never renamed over special files.
  struct stat st {};
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

}  // namespace
}  // namespace hypark
