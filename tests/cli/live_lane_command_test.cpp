// `hypark plan` with live lanes: a problem file lists them under
// `live_lanes`, --json reports how deep the maneuver reaches into them,
// --w-live-lane sets (or, at 0, turns off) their price, and a broken lane or
// weight is a one-line error naming it.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>

#include "support/hypark_command.h"

namespace hypark {
namespace {

// The roadside slot of sumo_scenarios/street_parallel, with its oncoming lane.
std::string roadside(const std::string& lanes) {
  return "name: 'roadside'\n"
         "start { x: 30.24 y: -1.6 theta: 0 }\n"
         "goal { x: 50.24 y: -4.4 theta: 0 }\n"
         "world { bounds { min_x: 25 min_y: -7.5 max_x: 75 max_y: 4 }\n"
         "  obstacles { kind: CAR id: 'parked_0' points { x: 42.5 y: -5.3 } points { x: 47 y: -5.3 }\n"
         "              points { x: 47 y: -3.5 } points { x: 42.5 y: -3.5 } }\n"
         "  obstacles { kind: CAR id: 'parked_2' points { x: 56.2 y: -5.35 } points { x: 61 y: -5.35 }\n"
         "              points { x: 61 y: -3.45 } points { x: 56.2 y: -3.45 } }\n"
         "  obstacles { kind: WALL id: 'kerb' points { x: 20 y: -5.67 } points { x: 80 y: -5.67 } width_m: 0.15 } }\n" +
         lanes;
}

const std::string kWestbound =
    "live_lanes { id: 'westbound_0' centreline { x: 100 y: 1.6 } centreline { x: 0 y: 1.6 } half_width_m: 1.6 }\n";

TEST(LiveLaneCommand, TheProblemsLiveLanesArePricedAndTheReachReported) {
  const test::ScratchDir dir("live_lane_command");
  const std::string problem = dir.write("roadside.pbtxt", roadside(kWestbound));
  const test::CommandRun with = test::runHypark("plan --problem " + problem + " --k 1 --seed 4 --json");
  const test::CommandRun without =
      test::runHypark("plan --problem " + problem + " --k 1 --seed 4 --w-live-lane 0 --json");
  ASSERT_EQ(with.status, 0) << with.err;
  ASSERT_EQ(without.status, 0) << without.err;
  const double a = nlohmann::json::parse(with.out)["live_lane_intrusion_m"].get<double>();
  const double b = nlohmann::json::parse(without.out)["live_lane_intrusion_m"].get<double>();
  EXPECT_GT(b, 1.0);
  EXPECT_LT(a, b - 0.5);
  // Without live lanes nothing is reported and the weight changes nothing.
  const std::string plain = dir.write("plain.pbtxt", roadside(""));
  const test::CommandRun p1 = test::runHypark("plan --problem " + plain + " --k 1 --seed 4 --json");
  const test::CommandRun p0 = test::runHypark("plan --problem " + plain + " --k 1 --seed 4 --w-live-lane 0 --json");
  ASSERT_EQ(p1.status, 0) << p1.err;
  const auto j1 = nlohmann::json::parse(p1.out), j0 = nlohmann::json::parse(p0.out);
  EXPECT_EQ(j1["live_lane_intrusion_m"].get<double>(), 0.0);
  EXPECT_EQ(j1["cost"], j0["cost"]);
  EXPECT_EQ(j1["length_m"], j0["length_m"]);
}

TEST(LiveLaneCommand, ABrokenLaneOrWeightIsOneLineNamingIt) {
  const test::ScratchDir dir("live_lane_command_bad");
  const std::string problem =
      dir.write("bad.pbtxt", roadside("live_lanes { id: 'stub' centreline { x: 40 y: 2 } half_width_m: 1.6 }\n"));
  const test::CommandRun r = test::runHypark("plan --problem " + problem);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(
      r.err.find(problem + ": live_lanes[0]: lane \"stub\": the centreline needs at least 2 distinct points, got 1"),
      std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const std::string narrow = dir.write(
      "narrow.pbtxt",
      roadside("live_lanes { id: 'w' centreline { x: 0 y: 1 } centreline { x: 9 y: 1 } half_width_m: -2 }\n"));
  const test::CommandRun n = test::runHypark("plan --problem " + narrow);
  EXPECT_EQ(n.status, 1);
  EXPECT_NE(n.err.find("live_lanes[0]: lane \"w\": half_width_m must be a finite number > 0, got -2"),
            std::string::npos)
      << n.err;
  const test::CommandRun w = test::runHypark("plan --example parallel --w-live-lane -1");
  EXPECT_EQ(w.status, 1);
  EXPECT_NE(w.err.find("w-live-lane"), std::string::npos) << w.err;
  EXPECT_EQ(std::count(w.err.begin(), w.err.end(), '\n'), 1) << w.err;
}

}  // namespace
}  // namespace hypark
