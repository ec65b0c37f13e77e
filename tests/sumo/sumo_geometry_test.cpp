// The SUMO conventions hypark relies on, checked against SUMO itself:
// front-bumper/navigation-angle poses and where parked cars stand in
// roadside lots and <space> lots.
#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "sumo/parking_area_xml.h"
#include "sumo/sumo_pose.h"
#include "sumo/sumo_session.h"
#include "support/lot_scenario.h"

namespace hypark {
namespace {

TEST(SumoPose, NavigationAnglesAndMathHeadings) {
  EXPECT_NEAR(mathHeadingFromNavigation(0.0), std::numbers::pi / 2, 1e-12);  // north
  EXPECT_NEAR(mathHeadingFromNavigation(90.0), 0.0, 1e-12);                  // east
  EXPECT_NEAR(mathHeadingFromNavigation(180.0), -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(std::abs(mathHeadingFromNavigation(270.0)), std::numbers::pi, 1e-12);  // west
  for (double a = 0.0; a < 360.0; a += 7.5)
    EXPECT_NEAR(navigationFromMathHeading(mathHeadingFromNavigation(a)), a, 1e-9);
}

TEST(SumoPose, FrontBumperAndRearAxleRoundTrip) {
  const CarModel car;
  const SumoPose front{100.0, 50.0, 90.0};  // heading east
  const Pose2 rear = rearAxleFromSumo(front, car);
  EXPECT_NEAR(rear.x, 100.0 - 3.76, 1e-12);
  EXPECT_NEAR(rear.y, 50.0, 1e-12);
  const SumoPose back = sumoFromRearAxle(rear, car);
  EXPECT_NEAR(back.x, front.x, 1e-9);
  EXPECT_NEAR(back.y, front.y, 1e-9);
  EXPECT_NEAR(back.angle_deg, front.angle_deg, 1e-9);
}

TEST(ParkingAreaXml, BadFilesNameTheFileAndElement) {
  const auto dir = std::filesystem::temp_directory_path() / ("hypark_pa_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string f = (dir / "bad.add.xml").string();
  std::ofstream(f) << "<additional><parkingArea id='p' lane='a_0' startPos='x1'/></additional>";
  try {
    readParkingAreas(f);
    FAIL();
  } catch (const SumoInputError& e) {
    EXPECT_NE(std::string(e.what()).find(f), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("startPos"), std::string::npos);
  }
  std::ofstream(f) << "<additional><parkingArea id='p'/></additional>";
  EXPECT_THROW(readParkingAreas(f), SumoInputError);
  std::ofstream(f) << "<additional><parkingArea";
  EXPECT_THROW(readParkingAreas(f), SumoInputError);
  EXPECT_THROW(readParkingAreas((dir / "missing.xml").string()), SumoInputError);
  std::filesystem::remove_all(dir);
}

// A straight road with a roadside parking area of four lots and one with two
// <space> lots; six cars park; every SUMO-reported pose must be one of the
// lot poses hypark computes from the XML.
TEST(ParkingAreaXml, LotPosesMatchWhereSumoParksTheCars) {
  const test::LotScenario sc = test::makeLotScenario();
  SumoSession sumo(sc.sumoArgs());
  const std::vector<std::string>& cars = sc.parked_cars;
  ASSERT_TRUE(test::stepUntilParked(sumo, sc)) << "not every car parked";

  const std::string& add = sc.additional;
  const std::vector<ParkingAreaXml> areas = readParkingAreas(add);
  ASSERT_EQ(areas.size(), 2u);
  LaneGeometry lane;
  for (const auto& p : libsumo::Lane::getShape("ab_0").value) lane.shape.push_back({p.x, p.y});
  lane.width_m = libsumo::Lane::getWidth("ab_0");
  std::vector<SumoPose> lots;
  for (const ParkingAreaXml& a : areas)
    for (int i = 0; i < a.lotCount(); ++i) lots.push_back(parkedFrontPose(a, i, lane));
  std::vector<int> used(lots.size(), 0);
  for (const std::string& id : cars) {
    const auto pos = libsumo::Vehicle::getPosition(id);
    const double angle = libsumo::Vehicle::getAngle(id);
    bool matched = false;
    for (std::size_t k = 0; k < lots.size() && !matched; ++k) {
      const double dang = std::remainder(angle - lots[k].angle_deg, 360.0);
      if (std::hypot(pos.x - lots[k].x, pos.y - lots[k].y) < 1e-3 && std::abs(dang) < 1e-3) {
        matched = true;
        ++used[k];
      }
    }
    EXPECT_TRUE(matched) << id << " parked at (" << pos.x << ", " << pos.y << ", " << angle << "°), no lot there";
  }
  for (int u : used) EXPECT_EQ(u, 1);
}

}  // namespace
}  // namespace hypark
