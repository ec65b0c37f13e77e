#include "sumo/scenario_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "sumo/parking_area_xml.h"

namespace hypark {
namespace {

const std::string kLot = std::string(HYPARK_SOURCE_DIR) + "/sumo_scenarios/perpendicular_lot/lot.sumocfg";

TEST(SumoConfigFiles, ResolvesTheListedFilesAgainstTheConfigFolder) {
  const SumoConfigFiles c = readSumoConfig(kLot);
  EXPECT_TRUE(std::filesystem::is_regular_file(c.net_file)) << c.net_file;
  ASSERT_EQ(c.route_files.size(), 1u);
  ASSERT_EQ(c.additional_files.size(), 1u);
  EXPECT_TRUE(std::filesystem::path(c.additional_files[0]).is_absolute());
  ASSERT_TRUE(c.step_length_s.has_value());
  EXPECT_DOUBLE_EQ(*c.step_length_s, 0.1);
}

TEST(SumoConfigFiles, RouteVehiclesKnowWhoParks) {
  const SumoConfigFiles c = readSumoConfig(kLot);
  const auto vehicles = readRouteVehicles(c.route_files);
  int parked = 0;
  bool ego = false;
  for (const RouteVehicle& v : vehicles) {
    if (!v.parks_at.empty()) ++parked;
    if (v.id == "ego") {
      ego = true;
      EXPECT_TRUE(v.parks_at.empty());
      EXPECT_DOUBLE_EQ(v.depart_s, 3.0);
    }
  }
  EXPECT_TRUE(ego);
  EXPECT_GE(parked, 10);
  // A car that parks only briefly is not expected to stand in its space later.
  const auto street = readRouteVehicles(
      readSumoConfig(std::string(HYPARK_SOURCE_DIR) + "/sumo_scenarios/street_parallel/street.sumocfg").route_files);
  for (const RouteVehicle& v : street) {
    if (v.id == "gap_keeper") {
      EXPECT_NEAR(v.parked_until_s, 1.1, 1e-9);
    }
  }
}

TEST(SumoConfigFiles, BrokenFilesNameThemselves) {
  const auto dir = std::filesystem::temp_directory_path() / ("hypark_cfg_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string cfg = (dir / "x.sumocfg").string();
  auto message = [&](const std::string& text) {
    std::ofstream(cfg) << text;
    try {
      readSumoConfig(cfg);
    } catch (const SumoInputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("<configuration><input>").find(cfg), std::string::npos);
  EXPECT_NE(message("<configuration/>").find("net-file"), std::string::npos);
  EXPECT_NE(message("<configuration><net-file value='gone.net.xml'/></configuration>").find("gone.net.xml"),
            std::string::npos);
  EXPECT_NE(message("<other/>").find("not a SUMO configuration"), std::string::npos);
  std::filesystem::remove_all(dir);
  EXPECT_THROW(readSumoConfig(cfg), SumoInputError);
}

}  // namespace
}  // namespace hypark
