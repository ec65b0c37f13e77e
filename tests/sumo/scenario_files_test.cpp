#include "sumo/scenario_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "sumo/parking_area_xml.h"
#include "support/scratch_dir.h"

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
  const test::ScratchDir dir("hypark_cfg");
  const std::string cfg = dir.path("x.sumocfg");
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
  std::filesystem::remove(cfg);
  EXPECT_THROW(readSumoConfig(cfg), SumoInputError);
}

TEST(SumoConfigFiles, ADirectoryWhereAFileShouldBeSaysSo) {
  const test::ScratchDir dir("hypark_cfgdir");
  std::filesystem::create_directories(dir.path("x.sumocfg"));
  try {
    readSumoConfig(dir.path("x.sumocfg"));
    FAIL() << "no error";
  } catch (const SumoInputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

/// A copy of the shipped perpendicular lot with one file's text changed.
struct BrokenLot : test::ScratchDir {
  BrokenLot(const std::string& file, const std::string& from, const std::string& to) : ScratchDir("hypark_broken_lot") {
    std::filesystem::copy(std::filesystem::path(kLot).parent_path(), dir());
    std::ifstream in(path(file));
    std::stringstream text;
    text << in.rdbuf();
    std::string t = text.str();
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) t.replace(at, from.size(), to);
    in.close();
    std::ofstream(path(file)) << t;
  }
  /// checkSumoInputs' message, or "no error".
  std::string message() const {
    try {
      checkSumoInputs(readSumoConfig(path("lot.sumocfg")), "ego");
    } catch (const SumoInputError& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST(SumoConfigFiles, DesiredMaxSpeedsAreTheVTypesThatSetOne) {
  EXPECT_TRUE(readVTypeDesiredMaxSpeeds(readSumoConfig(kLot)).empty());
  const BrokenLot lot("lot.rou.xml", "minGap=\"1.0\"", "minGap=\"1.0\" desiredMaxSpeed=\"2.5\"");
  EXPECT_EQ(readVTypeDesiredMaxSpeeds(readSumoConfig(lot.path("lot.sumocfg"))),
            (std::map<std::string, double>{{"ego_car", 2.5}}));
}

TEST(CheckSumoInputs, TheShippedLotPasses) { EXPECT_NO_THROW(checkSumoInputs(readSumoConfig(kLot), "ego")); }

struct BadSumoInput {
  const char* what;
  std::string file, from, to;
  std::vector<std::string> must_contain;
};

class CheckSumoInputsRefuses : public testing::TestWithParam<BadSumoInput> {};

TEST_P(CheckSumoInputsRefuses, NamingTheFileTheElementAndTheValue) {
  const BadSumoInput& c = GetParam();
  const BrokenLot lot(c.file, c.from, c.to);
  const std::string msg = lot.message();
  EXPECT_NE(msg.find(lot.path(c.file)), std::string::npos) << msg;
  for (const std::string& s : c.must_contain) EXPECT_NE(msg.find(s), std::string::npos) << msg << "\nlacks: " << s;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

const std::string kPillar = "<poly id=\"pillar\" type=\"pillar\" color=\"gray\" fill=\"1\" shape=\"";

INSTANTIATE_TEST_SUITE_P(
    Cases, CheckSumoInputsRefuses,
    testing::Values(
        BadSumoInput{"malformed network", "lot.net.xml", "<net ", "<!-- <net ", {"cannot read network"}},
        BadSumoInput{"NaN vType length",
                     "lot.rou.xml",
                     "length=\"4.5\"",
                     "length=\"nan\"",
                     {"<vType id=\"parked_car\">", "length=\"nan\"", "not a finite number"}},
        BadSumoInput{"zero vType width",
                     "lot.rou.xml",
                     "width=\"1.942\"",
                     "width=\"0\"",
                     {"<vType id=\"ego_car\">", "width=\"0\"", "> 0"}},
        BadSumoInput{"negative vType length",
                     "lot.rou.xml",
                     "length=\"4.8\"",
                     "length=\"-4.8\"",
                     {"<vType id=\"parked_car_large\">", "length=\"-4.8\""}},
        BadSumoInput{"infinite minGap", "lot.rou.xml", "minGap=\"1.0\"", "minGap=\"inf\"", {"minGap=\"inf\""}},
        BadSumoInput{"NaN desiredMaxSpeed",
                     "lot.rou.xml",
                     "minGap=\"1.0\"",
                     "minGap=\"1.0\" desiredMaxSpeed=\"nan\"",
                     {"<vType id=\"ego_car\">", "desiredMaxSpeed=\"nan\"", "not a finite number"}},
        BadSumoInput{"steering 0",
                     "lot.rou.xml",
                     "value=\"43\"",
                     "value=\"0\"",
                     {"hypark.maxSteerAngle", "value=\"0\"", "[10, 80] degrees"}},
        BadSumoInput{"steering 90",
                     "lot.rou.xml",
                     "value=\"43\"",
                     "value=\"90\"",
                     {"hypark.maxSteerAngle", "value=\"90\"", "[10, 80] degrees"}},
        BadSumoInput{"steering 120", "lot.rou.xml", "value=\"43\"", "value=\"120\"", {"value=\"120\""}},
        BadSumoInput{"steering in radians",
                     "lot.rou.xml",
                     "value=\"43\"",
                     "value=\"0.6\"",
                     {"hypark.maxSteerAngle", "[10, 80] degrees", "0.6 looks like radians, 34.4 degrees"}},
        BadSumoInput{"steering 5 degrees", "lot.rou.xml", "value=\"43\"", "value=\"5\"", {"value=\"5\"", "[10, 80]"}},
        BadSumoInput{"misspelled hypark key",
                     "lot.rou.xml",
                     "key=\"hypark.maxSteerAngle\"",
                     "key=\"hypark.maxSteer\"",
                     {"<vType id=\"ego_car\">", "unknown <param key=\"hypark.maxSteer\">", "hypark.maxSteerAngle"}},
        BadSumoInput{"key without the hypark prefix",
                     "lot.rou.xml",
                     "key=\"hypark.wheelbase\"",
                     "key=\"wheelbase\"",
                     {"<param key=\"wheelbase\"> is read only as hypark.wheelbase"}},
        BadSumoInput{"NaN steering",
                     "lot.rou.xml",
                     "value=\"43\"",
                     "value=\"nan\"",
                     {"hypark.maxSteerAngle", "not a finite number"}},
        BadSumoInput{"negative wheelbase",
                     "lot.rou.xml",
                     "value=\"2.8\"",
                     "value=\"-2.8\"",
                     {"hypark.wheelbase", "value=\"-2.8\"", "> 0"}},
        BadSumoInput{"zero wheelbase", "lot.rou.xml", "value=\"2.8\"", "value=\"0\"", {"hypark.wheelbase", "> 0"}},
        BadSumoInput{
            "negative overhang", "lot.rou.xml", "value=\"0.96\"", "value=\"-0.96\"", {"hypark.frontOverhang", ">= 0"}},
        BadSumoInput{"lengths do not add up",
                     "lot.rou.xml",
                     "value=\"0.96\"",
                     "value=\"1.96\"",
                     {"<vType id=\"ego_car\">", "do not add up"}},
        BadSumoInput{"NaN in a polygon",
                     "lot.add.xml",
                     "<additional>",
                     "<additional>" + kPillar + "1,2 nan,2 2,3\"/>",
                     {"<poly id=\"pillar\">", "nan,2"}},
        BadSumoInput{"self-intersecting filled polygon",
                     "lot.add.xml",
                     "<additional>",
                     "<additional>" + kPillar + "0,0 2,2 2,0 0,2\"/>",
                     {"<poly id=\"pillar\">", "crosses itself"}},
        BadSumoInput{"one distinct point",
                     "lot.add.xml",
                     "<additional>",
                     "<additional>" + kPillar + "1,1 1,1 1,1\"/>",
                     {"<poly id=\"pillar\">", "shape has 1 distinct point, an obstacle needs at least 2"}}),
    [](const testing::TestParamInfo<BadSumoInput>& info) {
      std::string name;
      for (const char ch : std::string(info.param.what))
        name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return name;
    });

TEST(CheckSumoInputs, RepeatedPointsAreOneNotePerFileNotAnError) {
  // A repeat inside and SUMO's closing point (filled), a doubled point in a
  // wall (unfilled, back to its start: that point stays), and a marking the
  // run ignores, whose repeats are not counted.
  const BrokenLot lot("lot.add.xml", "<additional>",
                      "<additional>" + kPillar +
                          "0,0 1,0 1,0 1,1 0,1 0,0\"/>"
                          "<poly id=\"wall\" type=\"kerb\" color=\"gray\" fill=\"0\" shape=\"5,5 5,5 9,5 5,5\"/>"
                          "<poly id=\"mark\" type=\"marking\" color=\"white\" fill=\"0\" shape=\"7,7 7,7 8,8\"/>");
  const SumoConfigFiles files = readSumoConfig(lot.path("lot.sumocfg"));
  const std::string add = lot.path("lot.add.xml");
  EXPECT_EQ(checkSumoInputs(files, "ego", {"marking"}),
            std::vector<std::string>{add + ": 3 repeated vertices dropped in 2 polygons"});
  EXPECT_EQ(checkSumoInputs(files, "ego"),
            std::vector<std::string>{add + ": 4 repeated vertices dropped in 3 polygons"});
  EXPECT_TRUE(checkSumoInputs(readSumoConfig(kLot), "ego").empty()) << "the shipped lot has no repeats";
}

TEST(CheckSumoInputs, AnEgoVTypeWithoutHyparkParamsIsOneNoteWithTheDefaults) {
  std::string params;
  for (const char* line : {"        <param key=\"hypark.wheelbase\" value=\"2.8\"/>\n",
                           "        <param key=\"hypark.frontOverhang\" value=\"0.96\"/>\n",
                           "        <param key=\"hypark.rearOverhang\" value=\"0.929\"/>\n",
                           "        <param key=\"hypark.maxSteerAngle\" value=\"43\"/>\n"})
    params += line;
  const BrokenLot lot("lot.rou.xml", params, "");
  const std::vector<std::string> notes = checkSumoInputs(readSumoConfig(lot.path("lot.sumocfg")), "ego");
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find(lot.path("lot.rou.xml")), std::string::npos) << notes[0];
  EXPECT_NE(notes[0].find("has no hypark.* params: default geometry used"), std::string::npos) << notes[0];
  EXPECT_NE(notes[0].find("maximum steering angle 40.0 degrees"), std::string::npos) << notes[0];
}

TEST(CheckSumoInputs, AFilledLineAndAnUnfilledCrossingAreFine) {
  // Zero area: a wall along the points (see extractWorld). Unfilled: a wall
  // along the polyline, which may cross itself.
  EXPECT_EQ(BrokenLot("lot.add.xml", "<additional>", "<additional>" + kPillar + "0,0 1,0 2,0\"/>").message(),
            "no error");
  EXPECT_EQ(BrokenLot("lot.add.xml", "<additional>",
                      "<additional><poly id=\"x\" color=\"red\" fill=\"0\" shape=\"0,0 2,2 2,0 0,2\"/>")
                .message(),
            "no error");
}

}  // namespace
}  // namespace hypark
