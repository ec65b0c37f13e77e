// The speed SUMO holds a moveToXY to, read the way hypark reads it
// (egoMaxSpeed_mps), checked against SUMO itself: a bumper moved at that
// speed passes, one moved 15 % faster makes SUMO warn.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "sumo/ego_car.h"
#include "sumo/scenario_files.h"
#include "sumo/sumo_bridge.h"
#include "support/lot_scenario.h"
#include "support/scratch_dir.h"

namespace hypark {
namespace {

// Three egos on the test road: one whose vType sets desiredMaxSpeed (1.5
// m/s, times its fixed speedFactor 1.2: 1.8 m/s, below its maxSpeed 3), one
// with maxSpeed 2, one of the plain test car (SUMO's default 200 km/h).
const char* kEgos =
    "<vType id='slow' length='4.689' width='1.942' maxSpeed='3.0' desiredMaxSpeed='1.5' speedFactor='1.2' "
    "speedDev='0'/>\n"
    "<vType id='capped' length='4.689' width='1.942' maxSpeed='2.0'/>\n"
    "<vehicle id='ego' type='slow' depart='6' departPos='150'><route edges='ab'/></vehicle>\n"
    "<vehicle id='ego2' type='capped' depart='6' departPos='120'><route edges='ab'/></vehicle>\n"
    "<vehicle id='ego3' type='car' depart='6' departPos='90'><route edges='ab'/></vehicle>\n";

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// SUMO's arguments for `sc` with its warnings written to `log` (not silenced).
std::vector<std::string> argsLoggingWarnings(const test::LotScenario& sc, const std::string& log) {
  std::vector<std::string> args = sc.sumoArgs();
  const auto quiet = std::find(args.begin(), args.end(), "--no-warnings");
  if (quiet != args.end()) args.erase(quiet, quiet + 2);
  args.insert(args.end(), {"--error-log", log});
  return args;
}

/// Starts SUMO on `sc`, waits for the egos, and moves "ego" east along its
/// lane with moveToXY at `factor` times egoMaxSpeed_mps for 2 s; returns
/// that speed. SUMO's warnings go to `log` (written when SUMO closes).
double driveEgo(const test::LotScenario& sc, const std::string& log, double factor) {
  SumoBridge sumo(argsLoggingWarnings(sc, log));
  for (int i = 0; i < 200 && !(sumo.hasVehicle("ego") && sumo.hasVehicle("ego3")); ++i) sumo.step();
  EXPECT_TRUE(sumo.hasVehicle("ego") && sumo.hasVehicle("ego3"));
  const double limit = egoMaxSpeed_mps(sumo, "ego", readVTypeDesiredMaxSpeeds({.route_files = {sc.routes}}));
  SumoPose at = sumo.pose("ego");
  for (int i = 0; i < 20; ++i) {
    at.x += factor * limit * sumo.stepLength_s();
    sumo.setSpeedMode("ego", 0);
    sumo.moveToXY("ego", at);
    sumo.setSpeed("ego", factor * limit);
    sumo.step();
  }
  return limit;
}

TEST(EgoMaxSpeed, IsTheVTypesMaxSpeedOrItsDesiredMaxSpeedTimesTheSpeedFactor) {
  const test::LotScenario sc = test::makeLotScenario("", kEgos);
  const std::map<std::string, double> desired = readVTypeDesiredMaxSpeeds({.route_files = {sc.routes}});
  EXPECT_EQ(desired, (std::map<std::string, double>{{"slow", 1.5}}));
  SumoBridge sumo(sc.sumoArgs());
  for (int i = 0; i < 200 && !sumo.hasVehicle("ego3"); ++i) sumo.step();
  ASSERT_TRUE(sumo.hasVehicle("ego") && sumo.hasVehicle("ego2") && sumo.hasVehicle("ego3"));
  EXPECT_NEAR(egoMaxSpeed_mps(sumo, "ego", desired), 1.5 * 1.2, 1e-12);
  EXPECT_NEAR(egoMaxSpeed_mps(sumo, "ego", {}), 3.0, 1e-12);  // without the files' desiredMaxSpeed
  EXPECT_NEAR(egoMaxSpeed_mps(sumo, "ego2", desired), 2.0, 1e-12);
  EXPECT_NEAR(egoMaxSpeed_mps(sumo, "ego3", desired), 200.0 / 3.6, 1e-9);  // 200 km/h
}

TEST(EgoMaxSpeed, IsWhatSumoHoldsAMoveToXYTo) {
  const test::LotScenario sc = test::makeLotScenario("", kEgos);
  test::ScratchDir logs("ego_max_speed");
  EXPECT_NEAR(driveEgo(sc, logs.path("at_limit.log"), 1.0), 1.8, 1e-12);
  EXPECT_EQ(readText(logs.path("at_limit.log")), "");
  driveEgo(sc, logs.path("faster.log"), 1.15);
  const std::string warnings = readText(logs.path("faster.log"));
  EXPECT_NE(warnings.find("Vehicle 'ego' moved by TraCI"), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("exceeding maximum speed 1.80"), std::string::npos) << warnings;
}

}  // namespace
}  // namespace hypark
