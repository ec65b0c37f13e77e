// How far hypark expects SUMO's drivers to come: a queue the ego holds up
// ends at the ego's rear. Two drivers stand queued behind a car standing on
// the shipped lot's aisle; the one at the back can come no farther than the
// gaps of the queue, and a driver with nobody ahead of it is unbounded.
#include "sumo/traffic_view.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sumo/sumo_bridge.h"
#include "support/scratch_dir.h"
#include "support/shipped_scenario.h"

namespace hypark {
namespace {

const MovingVehicle& byId(const std::vector<MovingVehicle>& vs, const std::string& id) {
  const auto it = std::find_if(vs.begin(), vs.end(), [&](const MovingVehicle& v) { return v.id == id; });
  if (it == vs.end()) throw std::runtime_error("no vehicle " + id);
  return *it;
}

TEST(VehiclesNear, ADriverAtTheBackOfAQueueBehindTheEgoComesNoFartherThanTheQueueLets) {
  test::ScratchDir dir("traffic_view");
  const std::string lot = test::shippedScenario("perpendicular_lot");
  dir.write("q.rou.xml", R"(<routes>
    <vType id="car" length="4.5" width="1.8" minGap="2.5"/>
    <route id="aisle" edges="aisle"/>
    <vehicle id="ego" type="car" route="aisle" depart="0" departPos="40" departSpeed="0">
        <stop lane="aisle_0" endPos="40.5" duration="1000"/>
    </vehicle>
    <vehicle id="q1" type="car" route="aisle" depart="0" departPos="5" departSpeed="3"/>
    <vehicle id="free" type="car" route="aisle" depart="0" departPos="55" departSpeed="0">
        <stop lane="aisle_0" endPos="65" duration="1000"/>
    </vehicle>
    <vehicle id="q2" type="car" route="aisle" depart="2" departPos="5" departSpeed="3"/>
</routes>
)");
  SumoBridge sumo({"-n", lot + "/lot.net.xml", "-r", dir.path("q.rou.xml"), "--step-length", "0.1", "--no-step-log",
                   "true", "--no-warnings", "true"});
  for (int i = 0; i < 300; ++i) sumo.step();  // 30 s: q1 and q2 stand queued behind the ego
  for (const std::string id : {"ego", "q1", "q2", "free"}) ASSERT_TRUE(sumo.hasVehicle(id)) << id;
  ASSERT_LT(sumo.speed("q2"), 0.1);
  const SumoPose ego = sumo.pose("ego");
  const std::vector<MovingVehicle> near = vehiclesNear(sumo, {ego.x, ego.y}, 60.0, "ego", {});
  const double gap_q1 = sumo.leader("q1", 60.0).second;
  const double gap_q2 = sumo.leader("q2", 60.0).second;
  EXPECT_EQ(sumo.leader("q2", 60.0).first, "q1");
  EXPECT_NEAR(byId(near, "q1").max_travel_m, std::max(0.0, gap_q1), 1e-9);
  EXPECT_NEAR(byId(near, "q2").max_travel_m, std::max(0.0, gap_q2) + std::max(0.0, gap_q1), 1e-9);
  EXPECT_LT(byId(near, "q2").max_travel_m, 10.0);
  EXPECT_TRUE(std::isinf(byId(near, "free").max_travel_m));  // ahead of the ego
}

}  // namespace
}  // namespace hypark
