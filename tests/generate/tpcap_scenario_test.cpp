#include "generate/tpcap_scenario.h"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <variant>

#include "io/input_error.h"
#include "io/scenario_reader.h"
#include "io/tpcap_reader.h"
#include "sumo/sumo_pose.h"
#include "sumo/sumo_session.h"
#include "support/scratch_dir.h"
#include "support/tpcap_dir.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;

/// A fresh temporary folder, removed with everything in it at the end.
struct TempDir : test::ScratchDir {
  TempDir() : ScratchDir("hypark_tpcap_scenario") {}
};

class TpcapScenario : public ::testing::TestWithParam<int> {};

TEST_P(TpcapScenario, RunsInSumoWithTheStartPoseObstaclesAndCar) {
  const PlanProblem p = readTpcapFile(test::tpcapCase(GetParam()));
  const CarModel& car = p.car;
  TempDir tmp;
  const std::string out = tmp.path("scenario");  // created by the converter
  const TpcapScenarioFiles files = writeTpcapScenario(p, out);
  for (const char* f : {"tpcap.nod.xml", "tpcap.edg.xml", "tpcap.net.xml", "tpcap.add.xml", "tpcap.rou.xml",
                        "tpcap.sumocfg", "scenario.pbtxt"})
    EXPECT_TRUE(fs::is_regular_file(fs::path(out) / f)) << f;
  EXPECT_EQ(files.lane_id, "start_road_0");
  EXPECT_GE(files.depart_pos_m, 30.0);

  // scenario.pbtxt: what `hypark run` reads.
  const ScenarioSpec spec = readScenarioFile(out);
  EXPECT_EQ(spec.name, "tpcap_Case" + std::to_string(GetParam()));
  EXPECT_EQ(spec.ego, "ego");
  EXPECT_EQ(spec.seed, 1u);
  EXPECT_TRUE(fs::equivalent(fs::path(out) / spec.sumocfg, files.sumocfg_file)) << spec.sumocfg;
  const auto* goal = std::get_if<GoalPose>(&spec.goal);
  ASSERT_NE(goal, nullptr) << "goal_pose";
  const SumoPose expected_goal = sumoFromRearAxle(p.goal, car);
  EXPECT_EQ(goal->x, expected_goal.x) << "printed to round-trip";
  EXPECT_EQ(goal->y, expected_goal.y);
  EXPECT_EQ(goal->angle_deg, expected_goal.angle_deg);
  const Pose2 goal_back = rearAxleFromSumo({goal->x, goal->y, goal->angle_deg}, car);
  EXPECT_NEAR(goal_back.x, p.goal.x, 1e-9);
  EXPECT_NEAR(goal_back.y, p.goal.y, 1e-9);
  EXPECT_NEAR(normalizeAngle(goal_back.theta - p.goal.theta), 0.0, 1e-9);
  const Bounds& b = p.world.bounds;
  ASSERT_EQ(spec.boundary.size(), 4u);
  EXPECT_EQ(spec.boundary[0], (Point2{b.min_x, b.min_y}));
  EXPECT_EQ(spec.boundary[1], (Point2{b.max_x, b.min_y}));
  EXPECT_EQ(spec.boundary[2], (Point2{b.max_x, b.max_y}));
  EXPECT_EQ(spec.boundary[3], (Point2{b.min_x, b.max_y}));

  SumoSession sumo({"-c", files.sumocfg_file, "--no-step-log", "true"});
  EXPECT_NEAR(sumo.stepLength_s(), 0.1, 1e-12);
  sumo.step();
  const auto ids = libsumo::Vehicle::getIDList();
  ASSERT_NE(std::find(ids.begin(), ids.end(), "ego"), ids.end()) << "the ego is inserted in the first step";
  EXPECT_EQ(libsumo::Vehicle::getLaneID("ego"), "start_road_0");
  EXPECT_EQ(libsumo::Vehicle::getSpeed("ego"), 0.0);
  EXPECT_NEAR(libsumo::Vehicle::getLanePosition("ego"), files.depart_pos_m, 1e-9);

  // The ego stands with its rear axle on the TPCAP start.
  const libsumo::TraCIPosition front = libsumo::Vehicle::getPosition("ego");
  const Pose2 rear = rearAxleFromSumo({front.x, front.y, libsumo::Vehicle::getAngle("ego")}, car);
  const double pos_err = std::hypot(rear.x - p.start.x, rear.y - p.start.y);
  const double heading_err = std::abs(normalizeAngle(rear.theta - p.start.theta));
  std::printf("[ Case%d ] start pose error: %.3g m, %.3g rad\n", GetParam(), pos_err, heading_err);
  EXPECT_LT(pos_err, 1e-4);
  EXPECT_LT(heading_err, 1e-5);

  // One polygon per obstacle, same points (SUMO may close a filled polygon).
  const auto polys = libsumo::Polygon::getIDList();
  ASSERT_EQ(polys.size(), p.world.obstacles.size());
  for (std::size_t i = 0; i < p.world.obstacles.size(); ++i) {
    const std::string id = "obstacle_" + std::to_string(i + 1);
    const auto& points = p.world.obstacles[i].points;
    ASSERT_NE(std::find(polys.begin(), polys.end(), id), polys.end()) << id;
    EXPECT_EQ(libsumo::Polygon::getType(id), "tpcap_obstacle");
    EXPECT_TRUE(libsumo::Polygon::getFilled(id));
    auto shape = libsumo::Polygon::getShape(id).value;
    if (shape.size() == points.size() + 1 && shape.front().x == shape.back().x && shape.front().y == shape.back().y)
      shape.pop_back();
    ASSERT_EQ(shape.size(), points.size()) << id;
    for (std::size_t k = 0; k < points.size(); ++k) {
      EXPECT_NEAR(shape[k].x, points[k].x, 1e-6) << id << " point " << k;
      EXPECT_NEAR(shape[k].y, points[k].y, 1e-6) << id << " point " << k;
    }
  }

  // The TPCAP car, readable by `hypark run` from the vType.
  EXPECT_EQ(libsumo::Vehicle::getTypeID("ego"), "ego_car");
  EXPECT_NEAR(libsumo::VehicleType::getLength("ego_car"), car.length_m(), 1e-12);
  EXPECT_NEAR(libsumo::VehicleType::getWidth("ego_car"), car.width_m, 1e-12);
  auto param = [](const char* key) { return std::stod(libsumo::VehicleType::getParameter("ego_car", key)); };
  EXPECT_EQ(param("hypark.wheelbase"), car.wheelbase_m);
  EXPECT_EQ(param("hypark.frontOverhang"), car.front_overhang_m);
  EXPECT_EQ(param("hypark.rearOverhang"), car.rear_overhang_m);
  EXPECT_NEAR(param("hypark.maxSteerAngle") * std::numbers::pi / 180.0, car.max_steer_rad, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(TpcapCases, TpcapScenario, ::testing::Values(1, 4, 10),
                         [](const ::testing::TestParamInfo<int>& info) { return "Case" + std::to_string(info.param); });

bool oneLine(const std::string& s) { return !s.empty() && s.find('\n') == std::string::npos; }

TEST(TpcapScenarioErrors, MissingCaseFileNamesThePath) {
  TempDir tmp;
  const std::string missing = tmp.path("Case999.csv");
  try {
    writeTpcapScenario(readTpcapFile(missing), tmp.path("out"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(oneLine(e.what())) << e.what();
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(tmp.path("out")));
}

TEST(TpcapScenarioErrors, UnwritableOutputFolderNamesThePath) {
  const PlanProblem p = readTpcapFile(test::tpcapCase(1));
  TempDir tmp;
  const fs::path file = tmp.path("a_file");
  std::ofstream(file) << "not a folder\n";
  // Works as root too: nothing can be created below a regular file.
  for (const fs::path& out : {file / "scenario", file}) {
    try {
      writeTpcapScenario(p, out.string());
      FAIL() << "no error for " << out;
    } catch (const std::runtime_error& e) {
      EXPECT_TRUE(oneLine(e.what())) << e.what();
      EXPECT_NE(std::string(e.what()).find(out.string()), std::string::npos) << e.what();
    }
  }
}

TEST(TpcapScenarioErrors, NonFiniteProblemIsAnInputError) {
  PlanProblem p = readTpcapFile(test::tpcapCase(1));
  p.start.theta = std::nan("");
  TempDir tmp;
  try {
    writeTpcapScenario(p, tmp.path("out"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(oneLine(e.what())) << e.what();
    EXPECT_NE(std::string(e.what()).find("Case1: start heading"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hypark
