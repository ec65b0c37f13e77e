// Two cars leaving facing spaces of one aisle at the same moment: the first
// out drives off and is handed back to SUMO while the second still backs
// out beside it. SUMO sees both as intervals of the aisle's one lane and
// reports them overlapping, whether or not they touch; hypark's own checker
// decides, as it does while both are maneuvering.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "io/run_log.h"
#include "support/hypark_command.h"
#include "support/managed_lot.h"

namespace hypark {
namespace {

const std::string kTwoLeaving =
    R"(    <vehicle id="parked_n0" type="parked_car_large" route="aisle" depart="0.0" departPos="stop">
        <stop parkingArea="north_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="out_n" type="ego_car" route="aisle" depart="0.1" departPos="stop">
        <stop parkingArea="north_row" parking="true" until="30"/>
    </vehicle>
    <vehicle id="parked_s0" type="parked_car" route="aisle" depart="0.2" departPos="stop">
        <stop parkingArea="south_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_s1" type="parked_car" route="aisle" depart="0.3" departPos="stop">
        <stop parkingArea="south_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="out_s" type="ego_car" route="aisle" depart="0.4" departPos="stop">
        <stop parkingArea="south_row" parking="true" until="30"/>
    </vehicle>
)";

TEST(LotDepartures, TwoCarsLeavingAtOnceBothExitWithoutACollision) {
  const test::ManagedLot lot(kTwoLeaving);
  const std::string log = lot.dir.path("two.hlog");
  const test::CommandRun r = test::runHypark("run " + lot.scenario + " --json --log " + log);
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["lot"]["maneuvers_done"], 2);
  EXPECT_EQ(j["lot"]["maneuvers_failed"], 0);
  EXPECT_EQ(j["collisions"]["hypark"], 0);
  EXPECT_EQ(j["collisions"]["sumo"], 0);
  // The situation under test did come about: SUMO reported the two in one
  // another's interval of the lane, and the first was handed back.
  const RunRecord rec = readRunLog(log);
  bool overlap = false, handed_back = false;
  for (const VehicleRecord& car : rec.vehicles)
    for (const RunStep& s : car.steps)
      for (const std::string& e : s.events) {
        overlap = overlap || e.rfind("sumo_lane_overlap", 0) == 0;
        handed_back = handed_back || e == "hand_back";
      }
  EXPECT_TRUE(overlap);
  EXPECT_TRUE(handed_back);
}

}  // namespace
}  // namespace hypark
