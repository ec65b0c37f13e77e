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
  const auto dir = std::filesystem::temp_directory_path() / ("hypark_lots_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "n.nod.xml") << "<nodes><node id='a' x='0' y='0'/><node id='b' x='200' y='0'/></nodes>\n";
  std::ofstream(dir / "e.edg.xml") << "<edges><edge id='ab' from='a' to='b' numLanes='1' speed='13.9'/></edges>\n";
  const std::string add = (dir / "lots.add.xml").string();
  std::ofstream(add) << "<additional>\n"
                        "  <parkingArea id='road' lane='ab_0' startPos='20' endPos='60' roadsideCapacity='4'/>\n"
                        "  <parkingArea id='lot' lane='ab_0' startPos='100' endPos='140' roadsideCapacity='0'>\n"
                        "    <space x='110' y='-12' angle='90' width='2.5' length='5'/>\n"
                        "    <space x='115' y='-12' angle='90' width='2.5' length='5'/>\n"
                        "  </parkingArea>\n"
                        "</additional>\n";
  {
    std::ofstream r(dir / "r.rou.xml");
    r << "<routes><vType id='car' length='4.5' width='1.8'/>\n";
    for (int i = 0; i < 4; ++i)
      r << "<vehicle id='r" << i << "' type='car' depart='" << i << "' departPos='stop'><route edges='ab'/>"
        << "<stop parkingArea='road' parking='true' duration='1000'/></vehicle>\n";
    for (int i = 0; i < 2; ++i)
      r << "<vehicle id='s" << i << "' type='car' depart='" << 4 + i << "' departPos='stop'><route edges='ab'/>"
        << "<stop parkingArea='lot' parking='true' duration='1000'/></vehicle>\n";
    r << "</routes>\n";
  }
  const std::string netconvert = "netconvert --no-warnings -n " + (dir / "n.nod.xml").string() + " -e " +
                                 (dir / "e.edg.xml").string() + " -o " + (dir / "net.xml").string() +
                                 " > /dev/null 2>&1";
  ASSERT_EQ(std::system(netconvert.c_str()), 0);
  libsumo::Simulation::start({"sumo", "-n", (dir / "net.xml").string(), "-a", add, "-r", (dir / "r.rou.xml").string(),
                              "--step-length", "0.1", "--no-step-log", "true", "--no-warnings", "true"});
  const std::vector<std::string> cars{"r0", "r1", "r2", "r3", "s0", "s1"};
  auto parked = [&](const std::string& id) {
    const auto ids = libsumo::Vehicle::getIDList();
    return std::find(ids.begin(), ids.end(), id) != ids.end() && (libsumo::Vehicle::getStopState(id) & 2) != 0;
  };
  for (int step = 0; step < 200 && !std::all_of(cars.begin(), cars.end(), parked); ++step) libsumo::Simulation::step();
  ASSERT_TRUE(std::all_of(cars.begin(), cars.end(), parked)) << "not every car parked";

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
  libsumo::Simulation::close();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hypark
