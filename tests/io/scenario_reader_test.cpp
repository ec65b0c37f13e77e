#include "io/scenario_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/input_error.h"
#include "support/scratch_dir.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;

/// A scenario's scratch folder; writeScenario puts a scenario.pbtxt (or `name`) in it.
struct ScenarioDir : test::ScratchDir {
  ScenarioDir() : ScratchDir("hypark_scenario") {}
  std::string writeScenario(const std::string& text, const std::string& name = "scenario.pbtxt") const {
    return write(name, text);
  }
};

TEST(ScenarioReader, ReadsEveryFieldAndResolvesTheSumocfg) {
  ScenarioDir d;
  d.writeScenario(R"(sumocfg: "lot.sumocfg" ego: "car7"
park_in { parking_area: "north" space_index: 3 }
take_over_at_s: 12.5 seed: 9
planner { k: 3 objective: "shortest" w_cusp: 20 }
execution { forward_speed_mps: 1.5 yield_horizon_s: 4 max_replans: 1 }
ignore_polygon_types: "marking"
boundary { x: 0 y: 0 } boundary { x: 10 y: 0 } boundary { x: 10 y: 10 }
sumo_args: "--seed" sumo_args: "4")");
  const ScenarioSpec s = readScenarioFile(d.dir());
  EXPECT_EQ(s.name, fs::path(d.dir()).filename().string());
  EXPECT_EQ(s.sumocfg, d.path("lot.sumocfg"));
  EXPECT_EQ(s.ego, "car7");
  ASSERT_TRUE(std::holds_alternative<ParkInGoal>(s.goal));
  EXPECT_EQ(std::get<ParkInGoal>(s.goal).space_index, 3);
  EXPECT_EQ(s.take_over_at_s, 12.5);
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.planner.k, 3);
  EXPECT_EQ(s.planner.objective, "shortest");
  EXPECT_EQ(s.planner.w_cusp, 20.0);
  EXPECT_FALSE(s.planner.w_length.has_value());
  EXPECT_EQ(s.execution.limits.forward_speed_mps, 1.5);
  EXPECT_EQ(s.execution.limits.reverse_speed_mps, ExecutionSettings{}.limits.reverse_speed_mps);  // default kept
  EXPECT_EQ(s.execution.max_replans, 1);
  EXPECT_EQ(s.boundary.size(), 3u);
  EXPECT_EQ(s.sumo_args, (std::vector<std::string>{"--seed", "4"}));
  // The text form reads back to the same spec.
  const std::string again = d.writeScenario(scenarioText(s), "again.pbtxt");
  const ScenarioSpec t = readScenarioFile(again);
  EXPECT_EQ(t.sumocfg, s.sumocfg);
  EXPECT_EQ(t.execution.limits.forward_speed_mps, 1.5);
  EXPECT_EQ(t.planner.w_cusp, 20.0);
}

TEST(ScenarioReader, ErrorsNameTheFileAndTheField) {
  ScenarioDir d;
  auto message = [&](const std::string& text) {
    try {
      readScenarioFile(d.writeScenario(text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("sumocfg: \"a\" ego: \"e\" wheels: 4").find("scenario.pbtxt:1:"), std::string::npos);
  EXPECT_NE(message("ego: \"e\" goal_pose { x: 1 }").find("sumocfg is missing"), std::string::npos);
  EXPECT_NE(message("sumocfg: \"a\" ego: \"e\"").find("no goal"), std::string::npos);
  // Whole-lot mode: no ego, no goal; both given is two meanings.
  EXPECT_NE(message("sumocfg: \"a\" ego: \"e\" managed_parking_areas: \"lot\"").find("give one"), std::string::npos);
  EXPECT_NE(message("sumocfg: \"a\" managed_parking_areas: \"lot\" goal_pose {}").find("a goal and managed"),
            std::string::npos);
  EXPECT_NE(message("sumocfg: \"a\" managed_parking_areas: \"lot\" take_over_distance_m: 0")
                .find("take_over_distance_m must be > 0"),
            std::string::npos);
  EXPECT_EQ(message("sumocfg: \"a\" managed_parking_areas: \"lot\""), "no error");
  EXPECT_NE(message("sumocfg: \"a\" ego: \"e\" exit_to { lane: \"\" }").find("exit_to.lane"), std::string::npos);
  EXPECT_NE(message("sumocfg: \"a\" ego: \"e\" goal_pose { x: nan }").find("goal_pose.x"), std::string::npos);
  EXPECT_NE(message("sumocfg: \"a\" ego: \"e\" goal_pose {} execution { accel_mps2: -1 }").find("execution.accel_mps2"),
            std::string::npos);
  EXPECT_NE(message("sumocfg: \"a\" ego: \"e\" goal_pose {} planner { objective: \"fast\" }").find("planner.objective"),
            std::string::npos);
  EXPECT_NE(message("sumocfg: \"a\" ego: \"e\" goal_pose {} boundary { x: 0 } boundary { x: 1 } boundary { x: 2 }")
                .find("boundary"),
            std::string::npos);
  const std::string square =
      "boundary { x: 0 y: 0 } boundary { x: 10 y: 0 } boundary { x: 10 y: 10 } boundary { x: 0 y: 10 }";
  EXPECT_NE(message("sumocfg: \"a\" ego: \"e\" goal_pose { x: 20 y: 5 } " + square)
                .find("goal_pose (20, 5) lies outside the boundary"),
            std::string::npos);
  EXPECT_EQ(message("sumocfg: \"a\" ego: \"e\" goal_pose { x: 10 y: 5 } " + square), "no error") << "on the outline";
  EXPECT_NE(message("sumocfg: \"a\" ego: \"e\" goal_pose {} boundary { x: 0 y: 0 } boundary { x: 2 y: 2 } "
                    "boundary { x: 2 y: 0 } boundary { x: 0 y: 2 }")
                .find("boundary is self-intersecting"),
            std::string::npos);
  EXPECT_THROW(readScenarioFile(d.path("missing.pbtxt")), InputError);
}

}  // namespace
}  // namespace hypark
