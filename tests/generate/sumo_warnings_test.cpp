// SUMO's stderr stays clean when hypark drives the ego. SUMO warns "Vehicle
// 'ego' moved by TraCI ... exceeding maximum speed" when moveToXY moves the
// front bumper farther in a step than 1.1 times the vehicle's maxSpeed allows;
// in a turn the bumper outruns the rear axle, whose speed the trajectory's
// limits are, so an ego vType with maxSpeed="2.0" (a car that maneuvers at
// 2 m/s) used to get such warnings in every run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "generate/lot_generator.h"
#include "support/hypark_command.h"

namespace hypark {
namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Adds `attributes` (e.g. maxSpeed="2.0") to the `<vType id="TYPE"` of `file`.
void addToVType(const std::string& file, const std::string& type, const std::string& attributes) {
  std::string text = readText(file);
  const std::string tag = "<vType id=\"" + type + "\"";
  const auto at = text.find(tag);
  ASSERT_NE(at, std::string::npos) << file << " has no " << tag;
  text.insert(at + tag.size(), " " + attributes);
  std::ofstream(file) << text;
}

/// Runs `hypark run DIR --json`: stderr must be empty (no SUMO warning, no
/// hypark note) and the run end as `status`.
void expectCleanRun(const std::string& dir, const std::string& status) {
  const test::CommandRun r = test::runHypark("run " + dir + " --json");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.err.find("exceeding maximum speed"), std::string::npos);
  const auto json_at = r.out.find('{');
  ASSERT_NE(json_at, std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out.substr(json_at));
  EXPECT_EQ(j["status"], status) << j.dump();
  EXPECT_EQ(j["collisions"]["hypark"], 0);
  EXPECT_EQ(j["collisions"]["sumo"], 0);
}

TEST(SumoWarnings, AnEgoThatManeuversAtTwoMetresASecondGetsNoSpeedWarning) {
  // The street: a parallel parking maneuver with its tight turns, and traffic.
  test::ScratchDir scratch("sumo_warnings_street");
  const std::string dir = scratch.path("street_parallel");
  std::filesystem::copy(test::shippedScenario("street_parallel"), dir);
  addToVType(dir + "/street.rou.xml", "ego_car", "maxSpeed=\"2.0\"");
  expectCleanRun(dir, "parked");
}

TEST(SumoWarnings, AnEgoWithADesiredMaxSpeedGetsNoSpeedWarning) {
  // SUMO holds moveToXY to desiredMaxSpeed times the vehicle's speedFactor
  // when that is below maxSpeed; libsumo cannot tell it, the files do.
  test::ScratchDir scratch("sumo_warnings_desired");
  const std::string dir = scratch.path("street_parallel");
  std::filesystem::copy(test::shippedScenario("street_parallel"), dir);
  addToVType(dir + "/street.rou.xml", "ego_car", "desiredMaxSpeed=\"2.0\" speedFactor=\"0.9\" speedDev=\"0\"");
  expectCleanRun(dir, "parked");
}

TEST(SumoWarnings, GeneratedLotsWithASlowEgoAndTrafficRunWithoutWarnings) {
  struct Case {
    const char* layout;
    const char* maneuver;
    const char* status;
  };
  for (const Case c : {Case{"perpendicular", "park_in", "parked"}, Case{"perpendicular", "park_out", "exited"},
                       Case{"angled", "park_in", "parked"}}) {
    LotFamilyParams p;
    p.layout = c.layout;
    p.maneuver = c.maneuver;
    p.traffic_per_hour = 120;
    p.seed = 1;
    test::ScratchDir scratch(std::string("sumo_warnings_") + c.layout + "_" + c.maneuver);
    const GeneratedScenario g = generateLotScenario(p, scratch.path("lot"));
    SCOPED_TRACE(g.name);
    ASSERT_TRUE(g.expected_solvable) << g.why_unsolvable;
    std::string routes;
    for (const auto& f : std::filesystem::directory_iterator(g.dir))
      if (f.path().string().ends_with(".rou.xml")) routes = f.path().string();
    ASSERT_FALSE(routes.empty());
    addToVType(routes, "ego_car", "maxSpeed=\"2.0\"");
    expectCleanRun(g.dir, c.status);
  }
}

}  // namespace
}  // namespace hypark
