// The live lanes hypark reads from a running SUMO network: on the shipped
// street the oncoming lane and nothing else; at a junction every lane a
// passenger car may use near the ego but its own lane and that lane's way
// across the junction (no sidewalk, no bus lane).
#include "sumo/live_lanes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "sumo/sumo_bridge.h"
#include "support/scratch_dir.h"
#include "support/shipped_scenario.h"

namespace hypark {
namespace {

std::set<std::string> idsOf(const std::vector<LaneStrip>& lanes) {
  std::set<std::string> ids;
  for (const LaneStrip& l : lanes) ids.insert(l.id);
  return ids;
}

bool stepUntilPresent(SumoBridge& sumo, const std::string& id, int max_steps) {
  for (int i = 0; i < max_steps && !sumo.hasVehicle(id); ++i) sumo.step();
  return sumo.hasVehicle(id);
}

TEST(LiveLanes, OnTheShippedStreetTheOncomingLaneIsLive) {
  SumoBridge sumo({"-c", test::shippedScenario("street_parallel") + "/street.sumocfg", "--no-step-log", "true",
                   "--no-warnings", "true"});
  ASSERT_TRUE(stepUntilPresent(sumo, "ego", 200));
  const std::string lane = sumo.laneID("ego");
  EXPECT_EQ(lane, "eastbound_0");
  const std::set<std::string> own = egoOwnLanes(sumo, {lane, ""});
  EXPECT_EQ(own, std::set<std::string>{"eastbound_0"});  // the street ends in dead ends: no junction lanes
  const SumoPose front = sumo.pose("ego");
  const std::vector<LaneStrip> live = liveLanesNear(sumo, {front.x, front.y}, 30.0, own);
  ASSERT_EQ(live.size(), 1u);
  EXPECT_EQ(live[0].id, "westbound_0");
  EXPECT_DOUBLE_EQ(live[0].half_width_m, 1.6);
  EXPECT_EQ(live[0].centreline, (std::vector<Point2>{{100.0, 1.6}, {0.0, 1.6}}));
  // Without the ego's own lane left out, both lanes.
  EXPECT_EQ(idsOf(liveLanesNear(sumo, {front.x, front.y}, 30.0, {})),
            (std::set<std::string>{"eastbound_0", "westbound_0"}));
  // Far from every lane, none.
  EXPECT_TRUE(liveLanesNear(sumo, {50.0, 500.0}, 30.0, own).empty());
}

// A junction "c" at (60, 0) where a two-way east-west street meets a two-way
// road from the south. The westbound approach "wc" has a sidewalk (lane 0)
// beside its driving lane; the road south ("cs") is for buses only.
struct Junction {
  test::ScratchDir dir{"live_lanes_junction"};
  std::string net;
  std::string routes;
  Junction() {
    dir.write("j.nod.xml",
              "<nodes><node id='w' x='0' y='0'/><node id='c' x='60' y='0' type='priority'/>"
              "<node id='e' x='120' y='0'/><node id='s' x='60' y='-60'/></nodes>\n");
    dir.write("j.edg.xml",
              "<edges>\n"
              "  <edge id='wc' from='w' to='c' numLanes='2' speed='13.9'>\n"
              "    <lane index='0' allow='pedestrian' width='2'/>\n"
              "  </edge>\n"
              "  <edge id='cw' from='c' to='w' numLanes='1' speed='13.9'/>\n"
              "  <edge id='ce' from='c' to='e' numLanes='1' speed='13.9'/>\n"
              "  <edge id='ec' from='e' to='c' numLanes='1' speed='13.9'/>\n"
              "  <edge id='cs' from='c' to='s' numLanes='1' speed='13.9' allow='bus'/>\n"
              "  <edge id='sc' from='s' to='c' numLanes='1' speed='13.9'/>\n"
              "</edges>\n");
    net = dir.path("j.net.xml");
    const std::string cmd = "netconvert --no-warnings -n " + dir.path("j.nod.xml") + " -e " + dir.path("j.edg.xml") +
                            " -o " + net + " > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("netconvert (Debian package sumo) failed");
    routes = dir.write("j.rou.xml",
                       "<routes><vType id='car' length='4.5' width='1.8'/>\n"
                       "<vehicle id='ego' type='car' depart='0' departPos='35' departSpeed='0'>"
                       "<route edges='wc ce'/><stop lane='wc_1' endPos='40' duration='100'/></vehicle>\n"
                       "</routes>\n");
  }
};

TEST(LiveLanes, AtAJunctionEveryCarLaneButTheEgosOwnWay) {
  const Junction j;
  SumoBridge sumo(
      {"-n", j.net, "-r", j.routes, "--step-length", "0.1", "--no-step-log", "true", "--no-warnings", "true"});
  ASSERT_TRUE(stepUntilPresent(sumo, "ego", 20));
  sumo.step();
  EXPECT_EQ(sumo.laneID("ego"), "wc_1");
  const std::set<std::string> own = egoOwnLanes(sumo, {"wc_1"});
  // The ego's lane and its ways across the junction (straight on, left, right, back).
  std::set<std::string> across;
  for (const SumoLaneLink& link : sumo.laneLinks("wc_1")) {
    ASSERT_FALSE(link.internal.empty()) << link.to_lane;
    across.insert(link.internal);
  }
  ASSERT_FALSE(across.empty());
  for (const std::string& l : across) EXPECT_EQ(own.count(l), 1u) << l;
  for (const std::string& l : own) EXPECT_TRUE(l == "wc_1" || l.front() == ':') << l;

  const SumoPose front = sumo.pose("ego");
  const std::set<std::string> live = idsOf(liveLanesNear(sumo, {front.x, front.y}, 40.0, own));
  for (const std::string& l : {"cw_0", "ce_0", "ec_0", "sc_0"}) EXPECT_EQ(live.count(l), 1u) << l;
  EXPECT_EQ(live.count("wc_0"), 0u) << "a sidewalk is no car lane";
  EXPECT_EQ(live.count("cs_0"), 0u) << "a bus lane is no car lane";
  for (const std::string& l : own) EXPECT_EQ(live.count(l), 0u) << l;
  // The other approaches' ways across the junction are live: cross traffic drives there.
  bool crossing = false;
  for (const SumoLaneLink& link : sumo.laneLinks("sc_0")) crossing = crossing || live.count(link.internal) == 1;
  EXPECT_TRUE(crossing);
}

}  // namespace
}  // namespace hypark
