// Broken inputs and unwritable outputs at the command line: the real binary
// on broken copies of the shipped scenarios, TPCAP cases and logs. Each case
// checks the exit status (1 bad input, 2 no maneuver, 3 an output could not
// be written), that stderr is exactly one line, and that the line names the
// file and the field or value. Cases the other test files already cover are
// listed in the coverage table of the robustness issue, not repeated here.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/hypark_command.h"
#include "support/scratch_dir.h"
#include "support/tpcap_dir.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;
using test::CommandRun;
using test::fileText;
using test::runHypark;
using test::shippedScenario;
using test::tempPath;

/// Exit status `status`, exactly one line on stderr, holding every string of `names`.
void expectOneLineError(const CommandRun& r, int status, const std::vector<std::string>& names) {
  EXPECT_EQ(r.status, status) << r.err << r.out;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "not one line: " << r.err;
  EXPECT_TRUE(!r.err.empty() && r.err.back() == '\n') << r.err;
  for (const std::string& n : names) EXPECT_NE(r.err.find(n), std::string::npos) << r.err << "lacks: " << n;
}

/// A scratch folder, removed afterwards.
struct Scratch : test::ScratchDir {
  explicit Scratch(const std::string& name) : ScratchDir("hypark_bad_" + name) {}
};

/// A scratch copy of the shipped angled lot (files angled.sumocfg,
/// angled.net.xml, angled.add.xml, angled.rou.xml, scenario.pbtxt).
struct Lot : Scratch {
  Lot() : Scratch("lot") { fs::copy(shippedScenario("angled_lot"), dir(), fs::copy_options::recursive); }
  void replace(const std::string& f, const std::string& from, const std::string& to) const {
    std::string s = fileText(path(f));
    const auto at = s.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
    write(f, s);
  }
  void empty(const std::string& f) const { write(f, ""); }
  void makeDirectory(const std::string& f) const {
    fs::remove(path(f));
    fs::create_directories(path(f));
  }
  void truncate(const std::string& f) const { write(f, fileText(path(f)).substr(0, 300)); }
  CommandRun run(const std::string& flags = "") const { return runHypark("run " + dir() + " " + flags); }
};

// ---- sumocfg ------------------------------------------------------------

TEST(BadInput, EmptySumocfg) {
  Lot lot;
  lot.empty("angled.sumocfg");
  expectOneLineError(lot.run(), 1, {lot.path("angled.sumocfg"), "SUMO configuration"});
}

TEST(BadInput, SumocfgIsADirectory) {
  Lot lot;
  lot.makeDirectory("angled.sumocfg");
  expectOneLineError(lot.run(), 1, {lot.path("angled.sumocfg"), "is a directory"});
}

TEST(BadInput, MalformedSumocfg) {
  Lot lot;
  lot.replace("angled.sumocfg", "</configuration>", "");
  expectOneLineError(lot.run(), 1, {lot.path("angled.sumocfg"), "at byte"});
}

// ---- network ------------------------------------------------------------

TEST(BadInput, MissingNetwork) {
  Lot lot;
  fs::remove(lot.path("angled.net.xml"));
  expectOneLineError(lot.run(), 1, {lot.path("angled.sumocfg"), lot.path("angled.net.xml"), "No such file"});
}

TEST(BadInput, EmptyNetwork) {
  Lot lot;
  lot.empty("angled.net.xml");
  expectOneLineError(lot.run(), 1, {lot.path("angled.net.xml"), "network"});
}

TEST(BadInput, NetworkIsADirectory) {
  Lot lot;
  lot.makeDirectory("angled.net.xml");
  expectOneLineError(lot.run(), 1, {lot.path("angled.net.xml"), "is a directory"});
}

TEST(BadInput, MalformedNetwork) {
  Lot lot;
  lot.truncate("angled.net.xml");
  expectOneLineError(lot.run(), 1, {lot.path("angled.net.xml"), "network", "at byte"});
}

// ---- additional file ----------------------------------------------------

TEST(BadInput, MissingAdditionalFile) {
  Lot lot;
  fs::remove(lot.path("angled.add.xml"));
  expectOneLineError(lot.run(), 1, {lot.path("angled.add.xml"), "No such file"});
}

TEST(BadInput, EmptyAdditionalFile) {
  Lot lot;
  lot.empty("angled.add.xml");
  expectOneLineError(lot.run(), 1, {lot.path("angled.add.xml"), "additional file"});
}

TEST(BadInput, AdditionalFileIsADirectory) {
  Lot lot;
  lot.makeDirectory("angled.add.xml");
  expectOneLineError(lot.run(), 1, {lot.path("angled.add.xml"), "is a directory"});
}

TEST(BadInput, MalformedAdditionalFile) {
  Lot lot;
  lot.truncate("angled.add.xml");
  expectOneLineError(lot.run(), 1, {lot.path("angled.add.xml"), "at byte"});
}

// ---- routes -------------------------------------------------------------

TEST(BadInput, MissingRoutesFile) {
  Lot lot;
  fs::remove(lot.path("angled.rou.xml"));
  expectOneLineError(lot.run(), 1, {lot.path("angled.rou.xml"), "No such file"});
}

TEST(BadInput, EmptyRoutesFile) {
  Lot lot;
  lot.empty("angled.rou.xml");
  expectOneLineError(lot.run(), 1, {lot.path("angled.rou.xml"), "routes file"});
}

TEST(BadInput, RoutesFileIsADirectory) {
  Lot lot;
  lot.makeDirectory("angled.rou.xml");
  expectOneLineError(lot.run(), 1, {lot.path("angled.rou.xml"), "is a directory"});
}

TEST(BadInput, MalformedRoutesFile) {
  Lot lot;
  lot.truncate("angled.rou.xml");
  expectOneLineError(lot.run(), 1, {lot.path("angled.rou.xml"), "at byte"});
}

// ---- scenario.pbtxt -----------------------------------------------------

TEST(BadInput, EmptyScenarioFile) {
  Lot lot;
  lot.empty("scenario.pbtxt");
  expectOneLineError(lot.run(), 1, {lot.path("scenario.pbtxt"), "sumocfg is missing"});
}

TEST(BadInput, ScenarioFileIsADirectory) {
  Lot lot;
  lot.makeDirectory("scenario.pbtxt");
  expectOneLineError(lot.run(), 1, {lot.path("scenario.pbtxt"), "Is a directory"});
}

// ---- batch spec ---------------------------------------------------------

TEST(BadInput, MissingBatchSpec) {
  Scratch s("spec_missing");
  expectOneLineError(runHypark("batch " + s.path("spec.pbtxt")), 1, {s.path("spec.pbtxt"), "No such file"});
}

TEST(BadInput, EmptyBatchSpec) {
  Scratch s("spec_empty");
  const std::string spec = s.write("spec.pbtxt", "");
  expectOneLineError(runHypark("batch " + spec + " --output " + s.path("out")), 1, {spec, "nothing to run"});
  EXPECT_FALSE(fs::exists(s.path("out"))) << "a refused spec creates no output folder";
}

TEST(BadInput, BatchSpecIsADirectory) {
  Scratch s("spec_dir");
  fs::create_directories(s.path("spec.pbtxt"));
  expectOneLineError(runHypark("batch " + s.path("spec.pbtxt")), 1, {s.path("spec.pbtxt"), "Is a directory"});
}

TEST(BadInput, NanInABatchFamily) {
  Scratch s("spec_nan");
  const std::string spec =
      s.write("spec.pbtxt", "families { name: \"f\" layout: \"perpendicular\" occupancy: 0.5 occupancy: nan }\n");
  expectOneLineError(runHypark("batch " + spec + " --output " + s.path("out")), 1,
                     {spec, "families[0]", "occupancy[1]", "not a finite number"});
}

// ---- TPCAP CSV ----------------------------------------------------------

TEST(BadInput, EmptyTpcapFile) {
  Scratch s("tpcap_empty");
  const std::string csv = s.write("Case.csv", "");
  expectOneLineError(runHypark("plan --tpcap " + csv), 1, {csv, "empty"});
}

TEST(BadInput, TpcapFileIsADirectory) {
  Scratch s("tpcap_dir");
  fs::create_directories(s.path("Case.csv"));
  expectOneLineError(runHypark("plan --tpcap " + s.path("Case.csv")), 1, {s.path("Case.csv"), "Is a directory"});
}

TEST(BadInput, TpcapFileUnderARegularFile) {
  Scratch s("tpcap_notdir");
  const std::string file = s.write("file", "x");
  expectOneLineError(runHypark("plan --tpcap " + file + "/Case.csv"), 1, {file + "/Case.csv", "Not a directory"});
}

TEST(BadInput, EndlessDeviceAsTpcapFileIsRefusedNotReadForever) {
  expectOneLineError(runHypark("plan --tpcap /dev/zero"), 1, {"/dev/zero", "larger than 256 MiB"});
}

TEST(BadInput, TpcapObstacleCountLargerThanTheNumbers) {
  Scratch s("tpcap_count");
  // Two obstacles of 4 vertices declared, the vertices of one given.
  const std::string csv = s.write("Case.csv", "0,0,0,5,0,0,2,4,4,1,1,2,1,2,2,1,2\n");
  expectOneLineError(runHypark("plan --tpcap " + csv), 1,
                     {csv, "expected 25 numbers for 2 obstacles, found 17", "V[18] (obstacle_2 vertex 1 x)"});
}

TEST(BadInput, TpcapInfinity) {
  Scratch s("tpcap_inf");
  const std::string csv = s.write("Case.csv", "0,0,0,5,0,-inf,0\n");
  expectOneLineError(runHypark("plan --tpcap " + csv), 1, {csv, "V[6]", "'-inf'"});
}

TEST(BadInput, TpcapSelfIntersectingObstacle) {
  Scratch s("tpcap_bow");
  const std::string csv = s.write("Case.csv", "0,0,0,5,0,0,1,4,10,0,12,2,12,0,10,2\n");
  expectOneLineError(runHypark("plan --tpcap " + csv), 1, {csv, "obstacle_1", "self-intersecting"});
}

// ---- log ----------------------------------------------------------------

TEST(BadInput, EmptyLog) {
  Scratch s("log_empty");
  const std::string log = s.write("run.log", "");
  for (const std::string& cmd :
       std::vector<std::string>{"inspect ", "replay ", "render --svg " + s.path("x.svg") + " "})
    expectOneLineError(runHypark(cmd + log), 1, {log, "log is empty"});
  EXPECT_FALSE(fs::exists(s.path("x.svg")));
}

TEST(BadInput, LogIsADirectory) {
  Scratch s("log_dir");
  fs::create_directories(s.path("run.log"));
  expectOneLineError(runHypark("inspect " + s.path("run.log")), 1, {s.path("run.log"), "Is a directory"});
}

TEST(BadInput, MissingLogForReplay) {
  Scratch s("log_missing");
  expectOneLineError(runHypark("replay " + s.path("run.log")), 1, {s.path("run.log"), "No such file"});
}

// ---- numbers ------------------------------------------------------------

TEST(BadInput, NanVTypeLengthIsRefusedBeforeSumoAbortsOnIt) {
  Lot lot;
  lot.replace("angled.rou.xml", "length=\"4.5\"", "length=\"nan\"");
  expectOneLineError(lot.run(), 1, {lot.path("angled.rou.xml"), "<vType id=\"parked_car\">", "length=\"nan\""});
}

TEST(BadInput, ZeroEgoWidth) {
  Lot lot;
  lot.replace("angled.rou.xml", "width=\"1.942\"", "width=\"0\"");
  expectOneLineError(lot.run(), 1, {lot.path("angled.rou.xml"), "<vType id=\"ego_car\">", "width=\"0\"", "> 0"});
}

TEST(BadInput, NegativeEgoWheelbase) {
  Lot lot;
  lot.replace("angled.rou.xml", "value=\"2.8\"", "value=\"-2.8\"");
  expectOneLineError(lot.run(), 1, {lot.path("angled.rou.xml"), "hypark.wheelbase", "-2.8"});
}

TEST(BadInput, MaximumSteeringAngleZero) {
  Lot lot;
  lot.replace("angled.rou.xml", "value=\"43\"", "value=\"0\"");
  expectOneLineError(lot.run(), 1,
                     {lot.path("angled.rou.xml"), "hypark.maxSteerAngle", "value=\"0\"", "[10, 80] degrees"});
}

TEST(BadInput, MaximumSteeringAngleNinety) {
  Lot lot;
  lot.replace("angled.rou.xml", "value=\"43\"", "value=\"90\"");
  expectOneLineError(lot.run(), 1,
                     {lot.path("angled.rou.xml"), "hypark.maxSteerAngle", "value=\"90\"", "[10, 80] degrees"});
}

TEST(BadInput, ProblemFileSteeringNinetyDegrees) {
  Scratch s("problem_steer");
  const std::string problem = s.write("p.pbtxt",
                                      "start { x: 0 y: 0 } goal { x: 5 y: 0 }\n"
                                      "vehicle { wheelbase_m: 2.8 width_m: 1.9 max_steer_rad: 1.5707963267948966 }\n");
  expectOneLineError(runHypark("plan --problem " + problem), 1, {problem, "vehicle.max_steer_rad"});
}

TEST(BadInput, ProblemFileZeroWidth) {
  Scratch s("problem_width");
  const std::string problem = s.write("p.pbtxt",
                                      "start { x: 0 y: 0 } goal { x: 5 y: 0 }\n"
                                      "vehicle { wheelbase_m: 2.8 width_m: 0 max_steer_rad: 0.6 }\n");
  expectOneLineError(runHypark("plan --problem " + problem), 1, {problem, "vehicle.width_m"});
}

TEST(BadInput, NanInAGoalPoseFlag) {
  expectOneLineError(runHypark("run " + shippedScenario("angled_lot") + " --goal-pose 30,nan,90"), 1,
                     {"--goal-pose", "\"nan\"", "not a finite number"});
}

TEST(BadInput, NanInASumoPolygon) {
  Lot lot;
  lot.replace("angled.add.xml", "<poly id=\"kerb_south\"",
              "<poly id=\"pillar\" type=\"pillar\" color=\"gray\" fill=\"1\" shape=\"30,-7 nan,-7 31,-6\"/>\n"
              "    <poly id=\"kerb_south\"");
  expectOneLineError(lot.run(), 1, {lot.path("angled.add.xml"), "<poly id=\"pillar\">", "nan,-7"});
}

TEST(BadInput, SelfIntersectingFilledSumoPolygon) {
  Lot lot;
  lot.replace("angled.add.xml", "<poly id=\"kerb_south\"",
              "<poly id=\"bow_tie\" type=\"pillar\" color=\"gray\" fill=\"1\" shape=\"30,-7 31,-6 31,-7 30,-6\"/>\n"
              "    <poly id=\"kerb_south\"");
  expectOneLineError(lot.run(), 1, {lot.path("angled.add.xml"), "<poly id=\"bow_tie\">", "crosses itself"});
}

TEST(BadInput, AZeroAreaFilledSumoPolygonIsAWallTheEgoPlansAround) {
  // A kerb drawn as a filled polygon on a line: not an error, and not ignored.
  // Right across the aisle, between the ego and its space, it blocks the way.
  Lot lot;
  lot.replace("angled.add.xml", "<poly id=\"kerb_south\"",
              "<poly id=\"line\" type=\"kerb\" color=\"gray\" fill=\"1\" lineWidth=\"0.2\" "
              "shape=\"25,-10.4 25,0 25,4.4\"/>\n    <poly id=\"kerb_south\"");
  const CommandRun r = lot.run("--json --k 1 --budget-ms 3000");
  EXPECT_EQ(r.status, 2) << r.err << r.out;
  EXPECT_EQ(r.err, "");
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "no_plan") << r.out;
  EXPECT_EQ(j["reason"].get<std::string>().rfind("no_path", 0), 0u) << "blocked by the wall, not refused: " << r.out;
}

TEST(BadInput, SelfIntersectingScenarioBoundary) {
  Lot lot;
  lot.replace(
      "scenario.pbtxt",
      "boundary { x: 12 y: -10.5 } boundary { x: 53 y: -10.5 } boundary { x: 53 y: 4.5 } boundary { x: 12 y: 4.5 }",
      "boundary { x: 12 y: -10.5 } boundary { x: 53 y: 4.5 } boundary { x: 53 y: -10.5 } boundary { x: 12 y: 4.5 }");
  expectOneLineError(lot.run(), 1, {lot.path("scenario.pbtxt"), "boundary is self-intersecting"});
}

TEST(BadInput, ATpcapCaseFarFromTheOriginPlansAsNearIt) {
  // Case 2 moved by 1e10 m in x and y (the planner works in a local frame):
  // same status and cusps, the same length to 1e-6 relative.
  Scratch s("tpcap_far");
  std::string text = fileText(test::tpcapCase(2));
  std::vector<double> v;
  for (std::stringstream in(text); std::getline(in, text, ',');) v.push_back(std::stod(text));
  std::vector<bool> is_coord(v.size(), false);
  is_coord[0] = is_coord[1] = is_coord[3] = is_coord[4] = true;
  std::size_t at = 7 + static_cast<std::size_t>(v[6]);
  for (std::size_t i = 0; i < static_cast<std::size_t>(v[6]); ++i)
    for (std::size_t k = 0; k < 2 * static_cast<std::size_t>(v[7 + i]); ++k) is_coord[at++] = true;
  ASSERT_EQ(at, v.size());
  std::ostringstream far;
  far.precision(17);
  for (std::size_t i = 0; i < v.size(); ++i) far << (i ? "," : "") << (is_coord[i] ? v[i] + 1e10 : v[i]);
  const std::string far_csv = s.write("Case2.csv", far.str() + "\n");
  const CommandRun a = runHypark("plan --tpcap " + test::tpcapCase(2) + " --k 2 --seed 3 --json");
  const CommandRun b = runHypark("plan --tpcap " + far_csv + " --k 2 --seed 3 --json");
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja["status"], jb["status"]);
  EXPECT_EQ(ja["cusps"], jb["cusps"]);
  EXPECT_NEAR(jb["length_m"].get<double>(), ja["length_m"].get<double>(), 1e-6 * ja["length_m"].get<double>());
}

// ---- semantics ----------------------------------------------------------

TEST(BadInput, StartInCollisionIsNoManeuverNamingTheStart) {
  Scratch s("start_hit");
  const std::string problem =
      s.write("hit.pbtxt",
              "start { x: 0 y: 0 theta: 0 } goal { x: 12 y: 0 theta: 0 }\n"
              "world { bounds { min_x: -10 min_y: -10 max_x: 30 max_y: 10 }\n"
              "  obstacles { kind: POLYGON id: 'post' points { x: 1 y: -0.2 } points { x: 1.4 y: -0.2 }\n"
              "              points { x: 1.4 y: 0.2 } points { x: 1 y: 0.2 } } }\n");
  const CommandRun r = runHypark("plan --problem " + problem);
  // An outcome, not an error: one line on stdout, nothing on stderr.
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find("hit: start_in_collision"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("start pose (0.000000, 0.000000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("overlaps obstacle \"post\""), std::string::npos) << r.out;
}

TEST(BadInput, GoalFootprintOutOfTheBoundsIsNoManeuverSayingSo) {
  // The goal position is inside the bounds, the car at it is not.
  Scratch s("goal_edge");
  const std::string problem = s.write("edge.pbtxt",
                                      "start { x: 0 y: 0 } goal { x: 29 y: 0 }\n"
                                      "world { bounds { min_x: -10 min_y: -10 max_x: 30 max_y: 10 } }\n");
  const CommandRun r = runHypark("plan --problem " + problem);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("edge: goal_in_collision (goal pose (29.000000, 0.000000, 0.000000 rad) leaves the bounds)"),
            std::string::npos)
      << r.out;
}

TEST(BadInput, GoalOutsideTheProblemBounds) {
  Scratch s("goal_out");
  const std::string problem = s.write("out.pbtxt",
                                      "start { x: 0 y: 0 } goal { x: 45 y: 0 }\n"
                                      "world { bounds { min_x: -10 min_y: -10 max_x: 30 max_y: 10 } }\n");
  expectOneLineError(runHypark("plan --problem " + problem), 1, {problem, "goal (45, 0) is outside world.bounds"});
}

TEST(BadInput, GoalPoseOutsideTheScenarioBoundary) {
  expectOneLineError(runHypark("run " + shippedScenario("angled_lot") + " --goal-pose 100,100,0"), 1,
                     {shippedScenario("angled_lot") + ":", "goal_pose (100, 100)", "outside the boundary"});
}

TEST(BadInput, UnknownEgoNamesItAndTheRoutesFile) {
  Lot lot;
  expectOneLineError(lot.run("--ego nobody"), 1, {"\"nobody\"", lot.path("angled.rou.xml")});
}

TEST(BadInput, UnknownParkingAreaNamesItAndTheKnownOnes) {
  Lot lot;
  expectOneLineError(lot.run("--goal no_such_area:1"), 1, {"\"no_such_area\"", "angled_row"});
}

TEST(BadInput, UnknownSpaceNamesTheIndexAndTheRange) {
  Lot lot;
  expectOneLineError(lot.run("--goal angled_row:99"), 1, {"\"angled_row\"", "space index 99"});
}

TEST(BadInput, ASpaceIndexIsWrittenAsAWholeNumber) {
  // No SUMO needed: the flag is refused before the run starts.
  for (const char* index : {"", "1e1", "2.0", "-2", "-", "x1", "12345678"})
    expectOneLineError(runHypark(std::string("run ") + shippedScenario("angled_lot") + " --goal angled_row:" + index),
                       1, {"--goal \"angled_row:" + std::string(index) + "\"", "whole number >= 0, or -1"});
}

TEST(BadInput, SpaceIndexMinusOneIsTheFirstFreeLotAsInScenarioFiles) {
  const CommandRun r = runHypark("run " + shippedScenario("angled_lot") + " --goal angled_row:-1 --json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("space index"), std::string::npos) << r.err;
}

TEST(BadInput, AnOccupiedGoalIsNoPlanWhetherAskedAsAnAreaOrAsALot) {
  // Without its two free lots the row's seven lots are all taken.
  Lot lot;
  lot.replace(
      "angled.add.xml",
      "<space x=\"34.46\" y=\"-7.67\" angle=\"45\" width=\"2.6\" length=\"5.3\"/> <!-- lot 7: space 4, free -->", "");
  lot.replace(
      "angled.add.xml",
      "<space x=\"45.49\" y=\"-7.67\" angle=\"45\" width=\"2.6\" length=\"5.3\"/> <!-- lot 8: space 7, free -->", "");
  lot.replace("scenario.pbtxt", "space_index: 7", "space_index: 0");
  const CommandRun area = lot.run("--goal angled_row --json");
  const CommandRun index = lot.run("--goal angled_row:0 --json");
  for (const CommandRun* r : {&area, &index}) {
    EXPECT_EQ(r->status, 2) << r->err << r->out;  // an outcome (no_plan), as with any goal no maneuver reaches
    EXPECT_EQ(r->err, "");
    EXPECT_EQ(nlohmann::json::parse(r->out)["status"], "no_plan") << r->out;
  }
  EXPECT_EQ(nlohmann::json::parse(area.out)["reason"],
            "parking area \"angled_row\" has no free lot: occupied are lot 0 by \"parked_0\", 1 by \"parked_1\", 2 "
            "by \"parked_2\", 3 by \"parked_3\", 4 by \"parked_5\", 5 by \"parked_6\", 6 by \"parked_8\"");
  EXPECT_EQ(nlohmann::json::parse(index.out)["reason"], "the goal space angled_row:0 is occupied by \"parked_0\"");
}

TEST(BadInput, AGoalPoseFarOutsideTheNetworkIsRefusedNamingThePoseAndTheBounds) {
  // Without a boundary polygon nothing else limits the area a goal pose
  // would grow it to.
  Lot lot;
  lot.replace("scenario.pbtxt",
              "boundary { x: 12 y: -10.5 } boundary { x: 53 y: -10.5 } boundary { x: 53 y: 4.5 } boundary { x: 12 y: "
              "4.5 }",
              "");
  expectOneLineError(lot.run("--goal-pose 4000,-7.67,135"), 1,
                     {"goal_pose (4000, -7.67) lies ", " m outside the network and its obstacles (x ",
                      "at most 200 m beyond is accepted"});
  // Within the margin it is planned for (here: a free space of the row).
  const CommandRun near = lot.run("--goal-pose 34.46,-7.67,135 --json");
  EXPECT_NE(near.status, 1) << near.err;
  EXPECT_EQ(near.err.find("outside the network"), std::string::npos) << near.err;
}

// ---- outputs ------------------------------------------------------------

TEST(BadOutput, PlanLogToAFullDevice) {
  expectOneLineError(runHypark("plan --example parallel --k 1 --log /dev/full"), 3, {"/dev/full"});
}

TEST(BadOutput, PlanLogUnderARegularFile) {
  Scratch s("plan_log_notdir");
  const std::string file = s.write("file", "x");
  expectOneLineError(runHypark("plan --example parallel --k 1 --log " + file + "/x.log"), 3,
                     {file + "/x.log", "Not a directory"});
  EXPECT_EQ(fileText(file), "x");
}

TEST(BadOutput, PlanLogInProc) {
  expectOneLineError(runHypark("plan --example parallel --k 1 --log /proc/hypark.log"), 3, {"/proc/hypark.log"});
}

TEST(BadOutput, RunLogToAFullDevice) {
  const CommandRun r = runHypark("run " + shippedScenario("angled_lot") + " --k 1 --log /dev/full");
  expectOneLineError(r, 3, {"cannot write log /dev/full"});
}

TEST(BadOutput, RunLogUnderARegularFileFailsBeforeSumoStarts) {
  Scratch s("run_log_notdir");
  const std::string file = s.write("file", "x");
  const CommandRun r = runHypark("run " + shippedScenario("angled_lot") + " --log " + file + "/run.log");
  expectOneLineError(r, 3, {file + "/run.log", "Not a directory"});
  EXPECT_EQ(r.out, "") << "no outcome: the run did not start";
}

TEST(BadOutput, RunFcdUnderARegularFileFailsBeforeSumoStarts) {
  Scratch s("run_fcd_notdir");
  const std::string file = s.write("file", "x");
  const CommandRun r = runHypark("run " + shippedScenario("angled_lot") + " --fcd " + file + "/fcd.xml");
  expectOneLineError(r, 3, {file + "/fcd.xml", "Not a directory"});
  EXPECT_EQ(r.err.find("Process Error"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "") << "no outcome: the run did not start";
}

TEST(BadOutput, RunSvgInProcFailsBeforeSumoStarts) {
  const CommandRun r = runHypark("run " + shippedScenario("angled_lot") + " --svg /proc/hypark.svg");
  expectOneLineError(r, 3, {"/proc/hypark.svg"});
  EXPECT_EQ(r.out, "") << "no outcome: the run did not start";
}

TEST(BadOutput, AnEarlierLogSurvivesARunRefusedAfterTheLogWasOpened) {
  // The log opens before the SUMO files are read; the missing network is
  // found after that, and the earlier log must still be there, whole.
  Scratch s("log_kept");
  const std::string log = s.path("run.log");
  ASSERT_EQ(runHypark("plan --example parallel --k 1 --log " + log).status, 0);
  const std::string before = fileText(log);
  ASSERT_FALSE(before.empty());
  Lot lot;
  fs::remove(lot.path("angled.net.xml"));
  expectOneLineError(lot.run("--log " + log), 1, {lot.path("angled.net.xml")});
  EXPECT_EQ(fileText(log), before);
  EXPECT_EQ(runHypark("inspect " + log).status, 0);
}

TEST(BadOutput, BatchOutputToAFullDevice) {
  Scratch s("batch_full");
  const std::string spec = s.write("spec.pbtxt", "scenarios: \"" + shippedScenario("angled_lot") + "\"\n");
  expectOneLineError(runHypark("batch " + spec + " --output /dev/full"), 3, {"/dev/full", "output folder"});
}

TEST(BadOutput, BatchOutputUnderARegularFile) {
  Scratch s("batch_notdir");
  const std::string spec = s.write("spec.pbtxt", "scenarios: \"" + shippedScenario("angled_lot") + "\"\n");
  const std::string file = s.write("file", "x");
  expectOneLineError(runHypark("batch " + spec + " --output " + file + "/out"), 3, {file + "/out", "Not a directory"});
}

TEST(BadOutput, MergeOutputUnderARegularFile) {
  Scratch s("merge_notdir");
  const std::string file = s.write("file", "x");
  expectOneLineError(runHypark("merge " + s.dir() + " --output " + file + "/out"), 3,
                     {file + "/out", "Not a directory"});
}

TEST(BadOutput, AFinishedBatchKeepsItsResultsWhenALaterWriteFails) {
  // A finished one-run batch, run again: nothing to redo, the results are
  // rewritten. results.pb cannot be (a folder is in its place): exit 3
  // naming it, and results.csv still holds the finished row, whole.
  Scratch s("batch_kept");
  const std::string spec =
      s.write("spec.pbtxt", "scenarios: \"" + shippedScenario("angled_lot") +
                                "\"\nseeds: 1\nconfigs { name: \"c\" planner { k: 1 } }\njobs: 1\n");
  const std::string out = s.path("out");
  ASSERT_EQ(runHypark("batch " + spec + " --output " + out).status, 0);
  const std::string csv = fileText(out + "/results.csv");
  ASSERT_NE(csv.find("parked"), std::string::npos) << csv;
  const std::string summary = fileText(out + "/summary.md");
  fs::remove(out + "/results.pb");
  fs::create_directories(out + "/results.pb/blocked");
  const CommandRun r = runHypark("batch " + spec + " --output " + out);
  expectOneLineError(r, 3, {out + "/results.pb"});
  EXPECT_EQ(fileText(out + "/results.csv"), csv);
  EXPECT_EQ(fileText(out + "/summary.md"), summary);
  EXPECT_TRUE(fs::is_directory(out + "/results.pb/blocked"));
}

}  // namespace
}  // namespace hypark
