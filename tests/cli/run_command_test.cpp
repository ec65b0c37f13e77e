// End-to-end tests of `hypark run`: the real binary on the shipped scenarios
// and on broken copies of them; exit status, the outcome line and the
// one-line errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "support/hypark_command.h"
#include "support/scratch_dir.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;
using test::isOneLine;
using test::runHypark;
using test::shippedScenario;
using test::tempPath;

/// A scratch copy of a shipped scenario folder, removed afterwards.
struct ScenarioCopy : test::ScratchDir {
  explicit ScenarioCopy(const std::string& name) : ScratchDir("hypark_run_" + name) {
    fs::copy(shippedScenario(name), dir(), fs::copy_options::recursive);
  }
  void replace(const std::string& f, const std::string& from, const std::string& to) const {
    std::ifstream in(path(f));
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const auto at = s.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
    std::ofstream(path(f)) << s;
  }
};

TEST(RunCommand, ScenarioFolderWithJsonLogSvgAndFcd) {
  const std::string log = tempPath("run.log"), svg = tempPath("run.svg"), fcd = tempPath("run.fcd.xml");
  const auto r =
      runHypark("run " + shippedScenario("angled_lot") + " --json --log " + log + " --svg " + svg + " --fcd " + fcd);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "parked");
  for (const char* key :
       {"status", "reason", "plan_ms", "length_m", "cusps", "maneuver_s", "final_pos_err_m", "final_heading_err_deg",
        "min_clearance_m", "collisions", "yield_s", "replans", "lane_blocked_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["collisions"]["hypark"], 0);
  EXPECT_EQ(j["collisions"]["sumo"], 0);
  EXPECT_LE(j["final_pos_err_m"].get<double>(), 0.05);
  EXPECT_GT(fs::file_size(log), 0u);
  EXPECT_GT(fs::file_size(svg), 0u);
  std::ifstream in(fcd);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("<vehicle id=\"ego\""), std::string::npos);  // SUMO wrote the ego's trace
  for (const auto& f : {log, svg, fcd}) fs::remove(f);
}

TEST(RunCommand, FlagsOverrideTheScenarioFile) {
  // The same lot, a different goal given as a flag: the other free space.
  const auto r = runHypark("run " + shippedScenario("perpendicular_lot") + " --goal south_row:8 --k 2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "parked");
  // No space index: the first free lot of the area.
  const auto any = runHypark("run " + shippedScenario("perpendicular_lot") + " --goal north_row --k 2 --json");
  ASSERT_EQ(any.status, 0) << any.err;
  EXPECT_EQ(nlohmann::json::parse(any.out)["status"], "parked");
}

TEST(RunCommand, MissingOrMalformedFilesAreOneLineErrors) {
  auto r = runHypark("run /nonexistent/scenario_folder");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/scenario_folder"), std::string::npos) << r.err;

  ScenarioCopy sc("angled_lot");
  sc.replace("scenario.pbtxt", "ego: \"ego\"", "ego: \"ego\" speed_of_light: 3");
  r = runHypark("run " + sc.dir());
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("scenario.pbtxt:[0-9]+:[0-9]+:"))) << r.err;

  r = runHypark("run --sumocfg /nonexistent/x.sumocfg --ego ego --goal a:0");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/x.sumocfg"), std::string::npos) << r.err;
}

TEST(RunCommand, SumosOwnErrorTextIsShown) {
  ScenarioCopy sc("angled_lot");
  sc.replace("angled.net.xml", "<edge id=\"aisle\"", "<edge id=\"aisle\" from=\"no_such_node\"");
  const auto r = runHypark("run " + sc.dir());
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_EQ(r.err.find("Process Error"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Error"), std::string::npos) << r.err;
}

TEST(RunCommand, UnknownIdsAndBadGoalsAreOneLineErrors) {
  const std::string cfg = shippedScenario("perpendicular_lot/lot.sumocfg");
  for (const char* args :
       {"--ego nobody --goal north_row:7", "--ego ego --goal no_area:1", "--ego ego --goal north_row:42",
        "--ego ego --goal-pose 1,2", "--ego ego --goal-pose 1,2,north", "--ego ego --exit-to nolane_0:3",
        "--ego ego --exit-to aisle_0:9999", "--ego ego --goal north_row:7 --goal-pose 1,2,3"}) {
    const auto r = runHypark("run --sumocfg " + cfg + " " + std::string(args));
    EXPECT_EQ(r.status, 1) << args << ": " << r.err;
    EXPECT_TRUE(isOneLine(r.err)) << args << ": " << r.err;
  }
}

TEST(RunCommand, AnOccupiedGoalOrAStartInCollisionIsNoPlan) {
  auto r = runHypark("run " + shippedScenario("perpendicular_lot") + " --goal north_row:0 --json");
  EXPECT_EQ(r.status, 2) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "no_plan");
  EXPECT_NE(j["reason"].get<std::string>().find("occupied"), std::string::npos);

  // A pillar where the ego appears.
  ScenarioCopy sc("angled_lot");
  sc.replace("angled.add.xml", "<poly id=\"kerb_south\"",
             "<poly id=\"pillar\" type=\"pillar\" color=\"gray\" fill=\"1\" shape=\"18,-0.5 19,-0.5 19,0.5 18,0.5\"/>\n"
             "    <poly id=\"kerb_south\"");
  r = runHypark("run " + sc.dir() + " --json");
  EXPECT_EQ(r.status, 2) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "no_plan");
  EXPECT_NE(j["reason"].get<std::string>().find("start"), std::string::npos) << j["reason"];
}

}  // namespace
}  // namespace hypark
