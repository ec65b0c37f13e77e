// The parking-lot generator (src/generate/lot_generator.h): same parameters give
// the same files, bad parameters name themselves, the occupancy is what was
// asked for, and the generated folders run in `hypark run` (park in, park out,
// traffic, and an impossible one that ends without a plan rather than a crash).
#include "generate/lot_generator.h"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "io/input_error.h"
#include "io/scenario_reader.h"
#include "sumo/scenario_run.h"
#include "sumo/sumo_session.h"
#include "support/hypark_command.h"
#include "support/scratch_dir.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;
using test::runHypark;
using test::tempPath;

/// A scratch folder, removed afterwards, and in it the generator's output
/// folder `out`, which does not exist yet: the generator makes it.
struct TempDir : test::ScratchDir {
  std::string out;
  explicit TempDir(const std::string& name) : ScratchDir("lotgen_" + name), out(path("lot")) {}
};

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// family.txt as key -> value.
std::map<std::string, std::string> family(const std::string& dir) {
  std::map<std::string, std::string> out;
  std::istringstream in(readFile(fs::path(dir) / "family.txt"));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string value = line.substr(colon + 1);
    if (!value.empty() && value[0] == ' ') value.erase(0, 1);
    out[line.substr(0, colon)] = value;
  }
  return out;
}

int countOf(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

LotFamilyParams params(const std::string& layout, double occupancy, const std::string& maneuver, std::uint64_t seed) {
  LotFamilyParams p;
  p.layout = layout;
  p.occupancy = occupancy;
  p.maneuver = maneuver;
  p.seed = seed;
  if (layout == "parallel") {  // the lot length along the kerb, and the strip's depth
    p.space_width_m = 6.5;
    p.space_length_m = 2.4;
  }
  return p;
}

nlohmann::json runJson(const std::string& dir) {
  const auto r = runHypark("run " + dir + " --json");
  // 0: solved, 2: not solved (src/io/exit_codes.h); 1 would be broken input.
  EXPECT_TRUE(r.status == 0 || r.status == 2) << "exit " << r.status << ": " << r.err;
  const auto start = r.out.find('{');
  if (start == std::string::npos) {
    ADD_FAILURE() << "no JSON line: " << r.out << r.err;
    return {};
  }
  return nlohmann::json::parse(r.out.substr(start));
}

TEST(LotGenerator, SameParametersGiveIdenticalFiles) {
  for (const char* layout : {"perpendicular", "angled", "parallel", "parallel_same"}) {
    SCOPED_TRACE(layout);
    const bool same = std::string(layout) == "parallel_same";
    LotFamilyParams p = params(same ? "parallel" : layout, 0.6, "park_out", 7);
    p.traffic_per_hour = 90;
    if (same) p.traffic_direction = "same";
    TempDir a(std::string(layout) + "_a"), b(std::string(layout) + "_b");
    const GeneratedScenario ga = generateLotScenario(p, a.out);
    const GeneratedScenario gb = generateLotScenario(p, b.out + "/nested");
    EXPECT_EQ(ga.name, gb.name);
    EXPECT_EQ(ga.expected_solvable, gb.expected_solvable);
    int files = 0;
    for (const auto& e : fs::directory_iterator(a.out)) {
      ++files;
      const fs::path other = fs::path(b.out) / "nested" / e.path().filename();
      ASSERT_TRUE(fs::exists(other)) << other;
      EXPECT_EQ(readFile(e.path()), readFile(other)) << e.path().filename();
    }
    EXPECT_EQ(files, 9);  // nod, edg, netccfg, net, add, rou, sumocfg, scenario.pbtxt, family.txt
    EXPECT_EQ(std::distance(fs::directory_iterator(fs::path(b.out) / "nested"), fs::directory_iterator()), files);
    // Another seed is another lot.
    p.seed = 8;
    TempDir c(std::string(layout) + "_c");
    const GeneratedScenario gc = generateLotScenario(p, c.out);
    EXPECT_NE(gc.name, ga.name);
    EXPECT_NE(readFile(fs::path(c.out) / "lot.rou.xml"), readFile(fs::path(a.out) / "lot.rou.xml"));
  }
}

TEST(LotGenerator, BadParametersNameThemselves) {
  struct Case {
    const char* param;
    void (*set)(LotFamilyParams&);
  };
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  static double bad_double;
  const std::vector<Case> cases = {
      {"layout", [](LotFamilyParams& p) { p.layout = "diagonal"; }},
      {"layout", [](LotFamilyParams& p) { p.layout = ""; }},
      {"rows", [](LotFamilyParams& p) { p.rows = 0; }},
      {"rows", [](LotFamilyParams& p) { p.rows = 3; }},
      {"spaces_per_row", [](LotFamilyParams& p) { p.spaces_per_row = 1; }},
      {"spaces_per_row", [](LotFamilyParams& p) { p.spaces_per_row = -4; }},
      {"space_width_m", [](LotFamilyParams& p) { p.space_width_m = 0.0; }},
      {"space_width_m", [](LotFamilyParams& p) { p.space_width_m = bad_double; }},
      {"space_length_m", [](LotFamilyParams& p) { p.space_length_m = -5.3; }},
      {"space_length_m", [](LotFamilyParams& p) { p.space_length_m = bad_double; }},
      {"aisle_width_m", [](LotFamilyParams& p) { p.aisle_width_m = 0.0; }},
      {"aisle_width_m", [](LotFamilyParams& p) { p.aisle_width_m = bad_double; }},
      {"occupancy", [](LotFamilyParams& p) { p.occupancy = -0.1; }},
      {"occupancy", [](LotFamilyParams& p) { p.occupancy = 1.5; }},
      {"occupancy", [](LotFamilyParams& p) { p.occupancy = bad_double; }},
      {"goal_space", [](LotFamilyParams& p) { p.goal_space = -2; }},
      {"goal_space", [](LotFamilyParams& p) { p.goal_space = 20; }},  // 2 rows x 10: 0..19
      {"maneuver", [](LotFamilyParams& p) { p.maneuver = "park"; }},
      {"traffic_per_hour", [](LotFamilyParams& p) { p.traffic_per_hour = -1.0; }},
      {"traffic_per_hour", [](LotFamilyParams& p) { p.traffic_per_hour = bad_double; }},
      {"traffic_direction", [](LotFamilyParams& p) { p.traffic_direction = "sideways"; }},
      {"traffic_direction", [](LotFamilyParams& p) { p.traffic_direction = ""; }},
      // An aisle has one lane: there is no lane beside the ego for it.
      {"traffic_direction", [](LotFamilyParams& p) { p.traffic_direction = "same"; }},
  };
  for (const double v : {nan, inf}) {
    bad_double = v;
    for (const Case& c : cases) {
      LotFamilyParams p;
      c.set(p);
      TempDir dir(std::string("bad_") + c.param);
      try {
        generateLotScenario(p, dir.out);
        ADD_FAILURE() << c.param << ": no error";
      } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_EQ(msg.rfind(std::string(c.param) + ": ", 0), 0u) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      }
      EXPECT_FALSE(fs::exists(dir.out)) << c.param << ": a folder was written";
    }
  }
  // The message names the value it refuses.
  LotFamilyParams sideways = params("parallel", 0.5, "park_in", 1);
  sideways.traffic_direction = "sideways";
  try {
    validateLotFamilyParams(sideways);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "traffic_direction: \"sideways\" is not opposite or same");
  }
  LotFamilyParams same_aisle = params("angled", 0.5, "park_in", 1);
  same_aisle.traffic_direction = "same";
  try {
    validateLotFamilyParams(same_aisle);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("\"same\" is for layout parallel (the angled aisle"), std::string::npos)
        << e.what();
  }
  // The edges of the ranges are fine.
  LotFamilyParams ok;
  ok.rows = 1;
  ok.spaces_per_row = 2;
  ok.occupancy = 1.0;
  ok.goal_space = 1;
  EXPECT_NO_THROW(validateLotFamilyParams(ok));
  ok.occupancy = 0.0;
  ok.goal_space = -1;
  EXPECT_NO_THROW(validateLotFamilyParams(ok));
}

TEST(LotGenerator, UnwritableFolderIsARuntimeErrorNamingIt) {
  const std::string file = tempPath("lotgen_plain_file");
  std::ofstream(file) << "x";
  try {
    generateLotScenario(LotFamilyParams{}, file + "/lot");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    ADD_FAILURE() << "an InputError: " << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
  fs::remove(file);
}

TEST(LotGenerator, OccupiedCountMatchesOccupancy) {
  for (const char* layout : {"perpendicular", "angled", "parallel"})
    for (const double occupancy : {0.0, 0.3, 0.55, 1.0})
      for (const int rows : {1, 2}) {
        SCOPED_TRACE(std::string(layout) + " occupancy " + std::to_string(occupancy) + " rows " + std::to_string(rows));
        LotFamilyParams p = params(layout, occupancy, "park_in", 3);
        p.rows = rows;
        p.spaces_per_row = 7;
        const int spaces = rows * 7;
        const int expected = static_cast<int>(std::llround(occupancy * (spaces - 1)));
        TempDir dir("occ");
        generateLotScenario(p, dir.out);
        const auto fam = family(dir.out);
        EXPECT_EQ(fam.at("occupied_count"), std::to_string(expected));
        const std::string rou = readFile(fs::path(dir.out) / "lot.rou.xml");
        EXPECT_EQ(countOf(rou, "<vehicle id=\"parked_"), expected);  // one parked car per taken space
        // The goal is none of the taken spaces.
        std::istringstream taken(fam.at("occupied_spaces"));
        for (std::string s; taken >> s;) EXPECT_NE(s, fam.at("chosen_goal_space"));
        const std::string add = readFile(fs::path(dir.out) / "lot.add.xml");
        if (std::string(layout) != "parallel") {
          EXPECT_EQ(countOf(add, "<space "), spaces);
        }
        EXPECT_EQ(countOf(add, "<parkingArea "), rows);
      }
}

TEST(LotGenerator, GoalSpaceAndTrafficAreAsAsked) {
  LotFamilyParams p = params("perpendicular", 0.8, "park_in", 2);
  p.goal_space = 13;  // the north row's fourth space
  p.traffic_per_hour = 120;
  TempDir dir("goal");
  const GeneratedScenario g = generateLotScenario(p, dir.out);
  EXPECT_EQ(g.name, "perpendicular_r2_s10_occ0.80_park_in_g13_t120_seed2");
  EXPECT_TRUE(g.expected_solvable) << g.why_unsolvable;
  const auto fam = family(dir.out);
  EXPECT_EQ(fam.at("chosen_goal_space"), "13");
  EXPECT_EQ(fam.at("goal_parking_area"), "north_row");
  const std::string sc = readFile(fs::path(dir.out) / "scenario.pbtxt");
  EXPECT_NE(sc.find("park_in { parking_area: \"north_row\" space_index: " + fam.at("goal_space_index") + " }"),
            std::string::npos)
      << sc;
  EXPECT_NE(sc.find("seed: 2\n"), std::string::npos);
  EXPECT_EQ(countOf(sc, "boundary {"), 4);
  const std::string rou = readFile(fs::path(dir.out) / "lot.rou.xml");
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(rou, m, std::regex("<flow id=\"traffic\"[^>]* begin=\"([0-9.]+)\"[^>]* vehsPerHour=\"120\"")))
      << rou;
  std::smatch e;
  ASSERT_TRUE(std::regex_search(rou, e, std::regex("<vehicle id=\"ego\"[^>]* depart=\"([0-9.]+)\"")));
  EXPECT_GE(std::stod(m[1]), std::stod(e[1]) + 2.0);
  // On the street the traffic uses the other lane.
  LotFamilyParams q = params("parallel", 0.5, "park_in", 2);
  q.goal_space = 1;  // the south row: the ego drives east
  q.traffic_per_hour = 60;
  TempDir street("street");
  generateLotScenario(q, street.out);
  const std::string srou = readFile(fs::path(street.out) / "lot.rou.xml");
  EXPECT_NE(srou.find("<route edges=\"westbound\"/>\n    </flow>"), std::string::npos) << srou;
}

/// A roadside street of six 6.5 m lots whose goal is the south strip's
/// third, with 3.2 m lanes and `per_hour` vehicles of traffic in the ego's
/// direction.
LotFamilyParams sameDirectionStreet(double per_hour, std::uint64_t seed) {
  LotFamilyParams p = params("parallel", 0.5, "park_in", seed);
  p.rows = 1;
  p.spaces_per_row = 6;
  p.goal_space = 2;
  p.aisle_width_m = 6.4;
  p.traffic_per_hour = per_hour;
  p.traffic_direction = "same";
  return p;
}

TEST(LotGenerator, SameDirectionStreetHasASecondLaneForTheTrafficAndTheEgoStandsInLaneZero) {
  TempDir dir("same_street");
  const LotFamilyParams p = sameDirectionStreet(500, 3);
  const GeneratedScenario g = generateLotScenario(p, dir.out);
  EXPECT_EQ(g.name, "parallel_r1_s6_occ0.50_park_in_g2_t500_same_w6.5_l2.4_a6.4_seed3");
  EXPECT_TRUE(g.expected_solvable) << g.why_unsolvable;
  LotFamilyParams opposite = p;
  opposite.traffic_direction = "opposite";
  EXPECT_EQ(lotScenarioName(opposite), "parallel_r1_s6_occ0.50_park_in_g2_t500_w6.5_l2.4_a6.4_seed3");
  EXPECT_EQ(family(g.dir).at("traffic_direction"), "same");
  const std::string rou = readFile(fs::path(g.dir) / "lot.rou.xml");
  EXPECT_EQ(countOf(rou, "<flow "), 1) << rou;
  EXPECT_NE(rou.find("vehsPerHour=\"500\" departSpeed=\"max\" departLane=\"1\">\n"
                     "        <route edges=\"eastbound\"/>\n    </flow>"),
            std::string::npos)
      << rou;

  SumoSession sumo(
      {"-c", (fs::path(g.dir) / "lot.sumocfg").string(), "--no-step-log", "true", "--no-warnings", "true"});
  // Two 3.2 m eastbound lanes, lane 1 left (north) of lane 0, one westbound.
  EXPECT_EQ(libsumo::Edge::getLaneNumber("eastbound"), 2);
  EXPECT_EQ(libsumo::Edge::getLaneNumber("westbound"), 1);
  for (const char* lane : {"eastbound_0", "eastbound_1", "westbound_0"})
    EXPECT_NEAR(libsumo::Lane::getWidth(lane), 3.2, 1e-9) << lane;
  const double lane0_y = libsumo::Lane::getShape("eastbound_0").value.front().y;
  const double lane1_y = libsumo::Lane::getShape("eastbound_1").value.front().y;
  EXPECT_NEAR(lane0_y, -4.8, 1e-3);
  EXPECT_NEAR(lane1_y, -1.6, 1e-3);
  EXPECT_NEAR(libsumo::Lane::getShape("westbound_0").value.front().y, 1.6, 1e-3);
  // The strip is right of lane 0, and the kerb right of the strip.
  EXPECT_EQ(libsumo::ParkingArea::getLaneID("south_row"), "eastbound_0");
  const libsumo::TraCIPositionVector kerb = libsumo::Polygon::getShape("kerb_south");
  EXPECT_NEAR(kerb.value.front().y, -(6.4 + 2.4 + 0.075), 1e-3);
  // The goal lot starts at the strip's start plus its index times the lot length.
  const double goal_lot_start =
      libsumo::ParkingArea::getStartPos("south_row") +
      std::stoi(family(g.dir).at("goal_space_index")) * std::stod(family(g.dir).at("lot_length_m_used"));
  // The flow runs before the ego starts (steady traffic from the start), in lane 1 only.
  int traffic_before_ego = 0;
  bool ego_seen = false;
  for (int step = 0; step < 2000 && !ego_seen; ++step) {
    sumo.step();
    for (const std::string& id : libsumo::Vehicle::getIDList()) {
      if (id.rfind("traffic.", 0) == 0) {
        ++traffic_before_ego;
        EXPECT_EQ(libsumo::Vehicle::getLaneID(id), "eastbound_1") << id << " at " << sumo.time_s() << " s";
      }
      if (id == "ego") {
        ego_seen = true;
        EXPECT_EQ(libsumo::Vehicle::getLaneID(id), "eastbound_0");
        EXPECT_LT(libsumo::Vehicle::getLanePosition(id), goal_lot_start);
        EXPECT_EQ(libsumo::Vehicle::getSpeed(id), 0.0);
      }
    }
  }
  EXPECT_TRUE(ego_seen);
  EXPECT_GT(traffic_before_ego, 0);
}

/// Where the traffic vehicles were while they passed the ego: every step,
/// for each vehicle of the flow, its lane whenever it is beside the ego
/// (front bumpers less than a car length plus 2 m apart along x) and
/// whether it has been behind and then ahead of it.
struct PassingTraffic : RunObserver {
  std::map<std::string, std::string> beside_lanes;  // vehicle -> lanes seen beside the ego ("" when none)
  std::map<std::string, bool> was_behind, passed;
  int steps_with_traffic{0};
  void onStep(const RunStep& s) override {
    if (s.arrived) return;
    const double ego_x = libsumo::Vehicle::getPosition("ego").x;
    for (const std::string& id : libsumo::Vehicle::getIDList()) {
      if (id.rfind("traffic.", 0) != 0) continue;
      ++steps_with_traffic;
      const double dx = libsumo::Vehicle::getPosition(id).x - ego_x;
      const std::string lane = libsumo::Vehicle::getLaneID(id);
      if (std::abs(dx) < 6.5 && beside_lanes[id].find(lane) == std::string::npos) beside_lanes[id] += lane + " ";
      if (dx < -6.5) was_behind[id] = true;
      if (dx > 6.5 && was_behind[id]) passed[id] = true;
    }
  }
};

TEST(LotGenerator, SameDirectionTrafficPassesTheEgoInLaneOne) {
  // 500 veh/h: one car every 7.2 s comes up behind the ego and passes it in
  // lane 1 while the ego maneuvers from lane 0 (whatever the maneuver's outcome).
  TempDir dir("same_run");
  const GeneratedScenario g = generateLotScenario(sameDirectionStreet(500, 1), dir.out);
  const ScenarioSpec spec = readScenarioFile((fs::path(g.dir) / "scenario.pbtxt").string());
  PassingTraffic seen;
  const RunOutcome out = runScenario(spec, {}, seen);
  SCOPED_TRACE(std::string(toString(out.status)) + ": " + out.reason);
  EXPECT_GT(seen.steps_with_traffic, 0);
  int passed = 0;
  for (const auto& [id, lanes] : seen.beside_lanes) {
    EXPECT_EQ(lanes, "eastbound_1 ") << id << " beside the ego";
    passed += seen.passed[id] ? 1 : 0;
  }
  // At least one car per 7.2 s of the run (less the first one's way to the ego).
  EXPECT_GE(passed, 2);
  EXPECT_GE(passed, static_cast<int>(out.maneuver_s / 7.2) - 1) << out.maneuver_s << " s of maneuver";
  EXPECT_EQ(out.collisions_sumo, 0);
}

TEST(LotGenerator, GeneratedLotsRunInHypark) {
  struct Case {
    LotFamilyParams p;
    const char* status;
  };
  std::vector<Case> cases = {{params("perpendicular", 0.8, "park_in", 1), "parked"},
                             {params("angled", 0.8, "park_in", 2), "parked"},
                             {params("parallel", 0.8, "park_in", 3), "parked"},
                             {params("perpendicular", 0.8, "park_out", 2), "exited"},
                             {params("parallel", 0.5, "park_out", 1), "exited"}};
  cases[0].p.traffic_per_hour = 120;
  cases[2].p.traffic_per_hour = 120;
  for (const Case& c : cases) {
    TempDir dir("run");
    const GeneratedScenario g = generateLotScenario(c.p, dir.out);
    SCOPED_TRACE(g.name);
    ASSERT_TRUE(g.expected_solvable) << g.why_unsolvable;
    const nlohmann::json j = runJson(g.dir);
    if (j.is_null()) continue;
    EXPECT_EQ(j["status"], c.status) << j.dump();
    EXPECT_EQ(j["scenario"], g.name);
    EXPECT_EQ(j["collisions"]["hypark"], 0);
    EXPECT_EQ(j["collisions"]["sumo"], 0);
    EXPECT_EQ(j["goal"], c.p.maneuver == "park_out" ? "exit_to" : "park_in");
  }
}

TEST(LotGenerator, ImpossibleLotIsExpectedUnsolvableAndEndsWithoutAPlan) {
  // Spaces of 1.8 m, all taken but the goal: the ego (1.942 m) cannot stand in it.
  LotFamilyParams narrow = params("perpendicular", 1.0, "park_in", 4);
  narrow.space_width_m = 1.8;
  // Parallel lots of 4.5 m after a taken one: the ego (4.689 m) does not fit.
  LotFamilyParams short_lot = params("parallel", 1.0, "park_in", 4);
  short_lot.space_width_m = 4.5;
  for (const LotFamilyParams& p : {narrow, short_lot}) {
    TempDir dir("impossible");
    const GeneratedScenario g = generateLotScenario(p, dir.out);
    SCOPED_TRACE(g.name);
    EXPECT_FALSE(g.expected_solvable);
    EXPECT_NE(g.why_unsolvable.find("overlaps the parked car"), std::string::npos) << g.why_unsolvable;
    const auto fam = family(g.dir);
    EXPECT_EQ(fam.at("expected_solvable"), "false");
    EXPECT_EQ(fam.at("why_unsolvable"), g.why_unsolvable);
    const nlohmann::json j = runJson(g.dir);
    if (j.is_null()) continue;
    EXPECT_TRUE(j["status"] == "no_plan" || j["status"] == "blocked") << j.dump();
  }
  // Tight but possible stays expected solvable.
  LotFamilyParams tight = params("perpendicular", 0.8, "park_in", 1);
  tight.aisle_width_m = 4.0;
  TempDir dir("tight");
  EXPECT_TRUE(generateLotScenario(tight, dir.out).expected_solvable);
}

TEST(LotGenerator, ToolWritesAFolderAndRejectsBadFlagsInOneLine) {
  const fs::path tool = fs::path(HYPARK_BINARY).parent_path() / "generate_lot";
  ASSERT_TRUE(fs::exists(tool)) << tool << " is not built";
  auto run = [&](const std::string& args) {
    const std::string cmd = tool.string() + " " + args + " 2>&1";
    FILE* pipe = ::popen(cmd.c_str(), "r");
    std::string out;
    std::array<char, 4096> buf{};
    while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
    const int st = ::pclose(pipe);
    return std::make_pair(WIFEXITED(st) ? WEXITSTATUS(st) : -1, out);
  };
  TempDir dir("tool");
  const auto ok = run("--layout angled --rows 1 --spaces-per-row 5 --occupancy 0.5 --seed 3 " + dir.out);
  EXPECT_EQ(ok.first, 0) << ok.second;
  EXPECT_TRUE(fs::exists(fs::path(dir.out) / "scenario.pbtxt"));
  EXPECT_EQ(family(dir.out).at("layout"), "angled");
  for (const std::string& bad :
       {std::string("--occupancy 2 "), std::string("--layout round "), std::string("--rows x "), std::string("")}) {
    const auto r = run(bad + (bad.empty() ? "" : dir.out + "_bad"));
    EXPECT_EQ(r.first, 1) << bad << r.second;
    EXPECT_EQ(countOf(r.second, "\n"), 1) << bad << r.second;
    EXPECT_NE(r.second.find("generate_lot: "), std::string::npos) << r.second;
  }
  const auto occ = run("--occupancy 2 " + dir.out + "_bad");
  EXPECT_NE(occ.second.find("occupancy"), std::string::npos) << occ.second;
  const auto direction = run("--layout parallel --traffic-direction left " + dir.out + "_bad");
  EXPECT_EQ(direction.first, 1) << direction.second;
  EXPECT_EQ(direction.second, "generate_lot: traffic_direction: \"left\" is not opposite or same\n");
  TempDir street("tool_street");
  const auto same =
      run("--layout parallel --rows 1 --spaces-per-row 4 --space-width 6.5 --space-length 2.4 "
          "--traffic-per-hour 300 --traffic-direction same " +
          street.out);
  EXPECT_EQ(same.first, 0) << same.second;
  EXPECT_EQ(family(street.out).at("traffic_direction"), "same");
}

}  // namespace
}  // namespace hypark
