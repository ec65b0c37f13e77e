// hypark run in whole-lot mode from the command line: --lot is read, and
// what it cannot do is one line.
#include <gtest/gtest.h>

#include <string>

#include "support/hypark_command.h"

namespace hypark {
namespace {

using test::isOneLine;
using test::runHypark;
using test::shippedScenario;

// --lot replaces the scenario file's ego: an area the additional files do
// not have is named, with the ones they do have, before SUMO starts.
TEST(LotCommand, AnUnknownAreaIsNamedInOneLine) {
  const test::CommandRun r = runHypark("run " + shippedScenario("perpendicular_lot") + " --lot west_row");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("\"west_row\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("north_row"), std::string::npos) << r.err;
}

// One ego and a whole lot at once are two meanings: refused, naming both.
TEST(LotCommand, AnEgoAndALotAreRefused) {
  const test::CommandRun r = runHypark("run " + shippedScenario("perpendicular_lot") + " --lot north_row --ego ego");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("managed_parking_areas"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\"ego\""), std::string::npos) << r.err;
}

// The lot's cars all stand parked for the whole run: nothing to drive, the
// run goes to SUMO's end and says so in its JSON line.
TEST(LotCommand, ALotWithNobodyComingOrGoingRunsToTheEnd) {
  const test::CommandRun r =
      runHypark("run " + shippedScenario("perpendicular_lot") + " --lot north_row --lot south_row --json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"maneuvers\":[]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"maneuvers_done\":0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"simulated_s\":"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace hypark
