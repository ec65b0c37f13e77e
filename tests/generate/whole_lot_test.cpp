// The whole-lot family of the lot generator (maneuver whole_lot: every car of
// the lot arrives, parks, stands and leaves; src/generate/lot_schedule.h):
// the same parameters give the same files, bad parameters name themselves,
// the schedule never has more cars than spaces, and the shipped lot
// (sumo_scenarios/whole_lot) is what its documented command writes and runs
// sound in plain SUMO: every arrival parks, every car due to leave reaches
// the exit, no teleport, no collision.
#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "generate/lot_generator.h"
#include "generate/lot_schedule.h"
#include "io/input_error.h"
#include "io/scenario_reader.h"
#include "sumo/sumo_session.h"
#include "support/scratch_dir.h"
#include "support/shipped_scenario.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// family.txt as key -> value.
std::map<std::string, std::string> family(const fs::path& dir) {
  std::map<std::string, std::string> out;
  std::istringstream in(readFile(dir / "family.txt"));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    out[line.substr(0, colon)] = colon + 2 <= line.size() ? line.substr(colon + 2) : "";
  }
  return out;
}

/// The shipped lot's parameters, as sumo_scenarios/README.md gives them to tools/generate_lot.
LotFamilyParams shippedParams() {
  LotFamilyParams p;
  p.maneuver = "whole_lot";
  p.rows = 2;
  p.spaces_per_row = 20;
  p.occupancy = 0.5;
  p.arrivals_per_hour = 120;
  p.simulated_s = 1200;
  p.mean_stay_s = 600;
  p.traffic_per_hour = 60;
  p.seed = 1;
  return p;
}

/// A car of lot.rou.xml: its id and whether its stop ends in the run
/// (a car standing to the end has the generator's 100000 s stop).
struct RouteCar {
  std::string id;
  bool leaves{false};
};

std::vector<RouteCar> routeCars(const fs::path& dir) {
  const std::string rou = readFile(dir / "lot.rou.xml");
  static const std::regex car(
      "<vehicle id=\"((park|arr)_[0-9]+)\"[^\\n]*\\n\\s*<stop parkingArea=\"lot\" "
      "parking=\"true\" duration=\"([0-9.]+)\"/>");
  std::vector<RouteCar> out;
  for (auto it = std::sregex_iterator(rou.begin(), rou.end(), car); it != std::sregex_iterator(); ++it)
    out.push_back({(*it)[1].str(), std::stod((*it)[3].str()) < 100000.0});
  return out;
}

TEST(WholeLot, SameParametersGiveIdenticalFilesAndAnotherSeedAnotherLot) {
  for (const char* layout : {"perpendicular", "angled"}) {
    SCOPED_TRACE(layout);
    LotFamilyParams p = shippedParams();
    p.layout = layout;
    p.spaces_per_row = 8;
    test::ScratchDir a(std::string("whole_same_a_") + layout), b(std::string("whole_same_b_") + layout);
    const GeneratedScenario ga = generateLotScenario(p, a.path("lot"));
    const GeneratedScenario gb = generateLotScenario(p, b.path("lot"));
    EXPECT_EQ(ga.name, std::string(layout) + "_r2_s8_occ0.50_whole_lot_arr120_sim1200_stay600_t60_seed1");
    EXPECT_EQ(ga.name, gb.name);
    int files = 0;
    for (const auto& e : fs::directory_iterator(ga.dir)) {
      ++files;
      EXPECT_EQ(readFile(e.path()), readFile(fs::path(gb.dir) / e.path().filename())) << e.path().filename();
    }
    EXPECT_EQ(files, 9);
    p.seed = 2;
    test::ScratchDir c(std::string("whole_same_c_") + layout);
    const GeneratedScenario gc = generateLotScenario(p, c.path("lot"));
    EXPECT_NE(gc.name, ga.name);
    EXPECT_NE(readFile(fs::path(gc.dir) / "lot.rou.xml"), readFile(fs::path(ga.dir) / "lot.rou.xml"));
    EXPECT_NE(readFile(fs::path(gc.dir) / "lot.add.xml"), readFile(fs::path(ga.dir) / "lot.add.xml"));
  }
}

TEST(WholeLot, BadParametersNameThemselves) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Case {
    const char* field;
    LotFamilyParams p;
  };
  std::vector<Case> cases;
  auto add = [&](const char* field, auto set) {
    LotFamilyParams p = shippedParams();
    set(p);
    cases.push_back({field, p});
  };
  for (const double bad : {nan, inf, -1.0, 3601.0})
    add("arrivals_per_hour", [bad](LotFamilyParams& p) { p.arrivals_per_hour = bad; });
  for (const double bad : {nan, -inf, 0.0, 299.0, 86401.0})
    add("simulated_s", [bad](LotFamilyParams& p) { p.simulated_s = bad; });
  for (const double bad : {nan, inf, 0.0, 9.0}) add("mean_stay_s", [bad](LotFamilyParams& p) { p.mean_stay_s = bad; });
  add("maneuver", [](LotFamilyParams& p) { p.layout = "parallel"; });
  add("goal_space", [](LotFamilyParams& p) { p.goal_space = 3; });
  // Another maneuver would ignore them: refused rather than two names for one lot.
  add("arrivals_per_hour", [](LotFamilyParams& p) { p = LotFamilyParams{}, p.arrivals_per_hour = 60; });
  add("simulated_s", [](LotFamilyParams& p) { p = LotFamilyParams{}, p.maneuver = "park_out", p.simulated_s = 600; });
  add("mean_stay_s", [](LotFamilyParams& p) { p = LotFamilyParams{}, p.mean_stay_s = 60; });
  for (const Case& c : cases) {
    test::ScratchDir dir(std::string("whole_bad_") + c.field);
    try {
      generateLotScenario(c.p, dir.path("lot"));
      ADD_FAILURE() << c.field << ": no error";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(std::string(c.field) + ": ", 0), 0u) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
    EXPECT_FALSE(fs::exists(dir.path("lot"))) << c.field << ": a folder was written";
  }
  LotFamilyParams p = shippedParams();
  p.arrivals_per_hour = -5;
  try {
    validateLotFamilyParams(p);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "arrivals_per_hour: -5 is not in [0, 3600]");
  }
  p = LotFamilyParams{};
  p.mean_stay_s = 60;
  try {
    validateLotFamilyParams(p);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "mean_stay_s: 60 is for maneuver whole_lot (park_in has one ego and no arrivals)");
  }
}

TEST(LotSchedule, NeverMoreCarsThanSpaces) {
  int dropped = 0;
  for (const double per_hour : {60.0, 120.0, 180.0, 600.0, 3600.0})
    for (const int parked : {0, 10, 20})
      for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        LotScheduleParams p;
        p.spaces = 20;
        p.parked_at_start = parked;
        p.arrivals_per_hour = per_hour;
        const LotSchedule s = scheduleWholeLot(p, seed);
        SCOPED_TRACE(std::to_string(per_hour) + "/h, " + std::to_string(parked) + " parked, seed " +
                     std::to_string(seed));
        // The count changes only when a car's reservation begins or ends: look at every such time.
        std::set<double> times{0.0};
        int peak = 0, departures = 0;
        for (const ScheduledCar& c : s.cars) {
          times.insert(c.reserved_from_s);
          if (std::isfinite(c.reserved_until_s)) times.insert(c.reserved_until_s);
          departures += c.leaves ? 1 : 0;
          EXPECT_EQ(c.leaves, std::isfinite(c.reserved_until_s)) << c.id;
          if (c.leaves) {
            EXPECT_LE(c.reserved_until_s, p.simulated_s) << c.id;
          }
        }
        for (const double t : times) {
          EXPECT_LE(s.occupancyAt(t), p.spaces) << "at " << t << " s";
          peak = std::max(peak, s.occupancyAt(t));
        }
        EXPECT_EQ(s.peak_occupancy, peak);
        EXPECT_EQ(s.departures, departures);
        EXPECT_EQ(static_cast<int>(s.cars.size()), parked + s.arrivals);
        dropped += s.arrivals_dropped;
        // Arrivals in time order, inside the window, named in order.
        for (std::size_t i = static_cast<std::size_t>(parked); i < s.cars.size(); ++i) {
          const ScheduledCar& c = s.cars[i];
          EXPECT_EQ(c.id, scheduledCarId(false, static_cast<int>(i) - parked));
          EXPECT_GE(c.depart_ds, std::lround(p.first_arrival_s * 10));
          EXPECT_LE(c.depart_ds, std::lround((p.simulated_s - p.approach_s) * 10));
          if (i > static_cast<std::size_t>(parked)) {
            EXPECT_GE(c.depart_ds, s.cars[i - 1].depart_ds);
          }
          EXPECT_GE(c.stay_s, 0.5 * p.mean_stay_s);
          EXPECT_LE(c.stay_s, 1.5 * p.mean_stay_s);
        }
      }
  // A busy lot turns arrivals away (the rule is needed, not vacuous).
  EXPECT_GT(dropped, 0);
}

TEST(LotSchedule, ArrivalsArePoissonWithTheAskedRateAndStaysHaveTheAskedMean) {
  // A lot too big to fill: nothing is dropped, so the arrivals are the process itself.
  LotScheduleParams p;
  p.spaces = 10000;
  p.arrivals_per_hour = 120;
  p.mean_stay_s = 600;
  const double window_s = p.simulated_s - p.approach_s - p.first_arrival_s;
  double arrivals = 0, squares = 0, stay_sum = 0;
  int stays = 0;
  const int seeds = 400;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    const LotSchedule s = scheduleWholeLot(p, seed);
    ASSERT_EQ(s.arrivals_dropped, 0);
    arrivals += s.arrivals;
    squares += static_cast<double>(s.arrivals) * s.arrivals;
    for (const ScheduledCar& c : s.cars) stay_sum += c.stay_s, ++stays;
  }
  const double expected = 120.0 / 3600.0 * window_s;  // 35.8 per run
  const double mean = arrivals / seeds, variance = squares / seeds - mean * mean;
  // Mean within 3 standard errors (sqrt(35.8 / 400) = 0.3); a Poisson count's variance is its mean.
  EXPECT_NEAR(mean, expected, 3 * std::sqrt(expected / seeds));
  EXPECT_NEAR(variance / mean, 1.0, 0.25);
  EXPECT_NEAR(stay_sum / stays, 600.0, 600.0 / std::sqrt(12.0) / std::sqrt(stays) * 4);
}

TEST(WholeLot, FilesAgreeWithFamilyAndTheScenarioIsAWholeLotOne) {
  test::ScratchDir dir("whole_files");
  LotFamilyParams p = shippedParams();
  p.layout = "angled";
  p.spaces_per_row = 10;
  const GeneratedScenario g = generateLotScenario(p, dir.path("lot"));
  EXPECT_TRUE(g.expected_solvable) << g.why_unsolvable;
  const auto fam = family(g.dir);
  EXPECT_EQ(fam.at("spaces"), "20");
  EXPECT_EQ(fam.at("parked_at_start"), "10");  // round(0.5 * 20)
  const std::vector<RouteCar> cars = routeCars(g.dir);
  int parked = 0, arrivals = 0, leaving = 0;
  for (const RouteCar& c : cars) {
    (c.id.rfind("park_", 0) == 0 ? parked : arrivals) += 1;
    leaving += c.leaves ? 1 : 0;
  }
  EXPECT_EQ(std::to_string(parked), fam.at("parked_at_start"));
  EXPECT_EQ(std::to_string(arrivals), fam.at("arrivals"));
  EXPECT_EQ(std::to_string(leaving), fam.at("departures"));
  EXPECT_GT(arrivals, 0);
  EXPECT_GT(leaving, 0);
  EXPECT_LE(std::stoi(fam.at("peak_occupancy")), 20);
  const std::string add = readFile(fs::path(g.dir) / "lot.add.xml");
  EXPECT_EQ(std::regex_search(add, std::regex("<parkingArea id=\"lot\"")), true);
  const std::string rou = readFile(fs::path(g.dir) / "lot.rou.xml");
  EXPECT_EQ(rou.find("type=\"parked_car"), rou.rfind("type=\"parked_car"));  // only in the vTypes: every car an ego_car
  // hypark reads it as whole-lot mode: the lot managed, no ego, no goal.
  const ScenarioSpec spec = readScenarioFile((fs::path(g.dir) / "scenario.pbtxt").string());
  EXPECT_EQ(spec.managed_parking_areas, std::vector<std::string>{"lot"});
  EXPECT_TRUE(spec.ego.empty());
  EXPECT_EQ(spec.goal.index(), 0u);
  EXPECT_EQ(spec.name, g.name);
  EXPECT_EQ(spec.boundary.size(), 4u);
}

/// The command sumo_scenarios/README.md gives for the shipped lot: its
/// "build/generate_lot --maneuver whole_lot" line and continuations.
std::string readmeCommand() {
  const std::string readme = readFile(test::shippedScenario("README.md"));
  const auto at = readme.find("build/generate_lot --maneuver whole_lot");
  if (at == std::string::npos) return "";
  std::string cmd;
  for (auto i = at; i < readme.size(); ++i) {
    if (readme[i] == '\\' && i + 1 < readme.size() && readme[i + 1] == '\n') {
      ++i;
      continue;
    }
    if (readme[i] == '\n') break;
    cmd += readme[i];
  }
  return cmd;
}

TEST(WholeLot, ShippedLotIsWhatItsReadmeCommandWrites) {
  std::string cmd = readmeCommand();
  ASSERT_FALSE(cmd.empty()) << "no generate_lot command for whole_lot in sumo_scenarios/README.md";
  const std::string target = " sumo_scenarios/whole_lot";
  ASSERT_EQ(cmd.substr(cmd.size() - target.size()), target) << cmd;
  test::ScratchDir dir("whole_shipped");
  const fs::path tool = fs::path(HYPARK_BINARY).parent_path() / "generate_lot";
  cmd = tool.string() +
        cmd.substr(std::string("build/generate_lot").size(),
                   cmd.size() - target.size() - std::string("build/generate_lot").size()) +
        " " + dir.path("lot") + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const fs::path shipped = test::shippedScenario("whole_lot");
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir.path("lot"))) {
    ++files;
    ASSERT_TRUE(fs::exists(shipped / e.path().filename())) << e.path().filename();
    EXPECT_EQ(readFile(e.path()), readFile(shipped / e.path().filename())) << e.path().filename();
  }
  EXPECT_EQ(files, 9);
  // The library writes the same from the parameters this file's tests use.
  test::ScratchDir lib("whole_shipped_lib");
  const GeneratedScenario g = generateLotScenario(shippedParams(), lib.path("lot"));
  EXPECT_EQ(readFile(fs::path(g.dir) / "lot.rou.xml"), readFile(shipped / "lot.rou.xml"));
  const auto fam = family(shipped);
  EXPECT_GE(std::stoi(fam.at("spaces")), 40);
  EXPECT_EQ(fam.at("arrivals_per_hour"), "120");
  EXPECT_EQ(fam.at("simulated_s"), "1200");
}

/// Runs the whole lot in `dir` in plain SUMO (SUMO's own driver parks every
/// car, no hypark) to its end: the scenario itself must be sound. Collisions
/// are reported (warn), not removed by teleporting.
void expectSoundInPlainSumo(const fs::path& dir) {
  const auto fam = family(dir);
  const std::vector<RouteCar> cars = routeCars(dir);
  ASSERT_EQ(std::to_string(cars.size()),
            std::to_string(std::stoi(fam.at("parked_at_start")) + std::stoi(fam.at("arrivals"))));
  SumoSession sumo({"-c", (dir / "lot.sumocfg").string(), "--no-step-log", "true", "--no-warnings", "true",
                    "--collision.action", "warn", "--collision.mingap-factor", "0", "--collision.check-junctions",
                    "true"});
  std::set<std::string> parked_seen, arrived;
  int teleports = 0, collisions = 0, most_in_spaces = 0, through = 0;
  const double end_s = std::stod(fam.at("sim_end_s"));
  while (sumo.time_s() < end_s - 1e-6) {
    sumo.step();
    teleports += libsumo::Simulation::getStartingTeleportNumber();
    collisions += static_cast<int>(libsumo::Simulation::getCollisions().size());
    for (const std::string& id : libsumo::Simulation::getArrivedIDList()) arrived.insert(id);
    int in_spaces = 0;
    for (const std::string& id : libsumo::Vehicle::getIDList()) {
      if (id.rfind("traffic", 0) == 0) continue;
      const int state = libsumo::Vehicle::getStopState(id);
      if ((state & 2) && (state & 128)) parked_seen.insert(id), ++in_spaces;  // parking, at a parkingArea
    }
    most_in_spaces = std::max(most_in_spaces, in_spaces);
  }
  EXPECT_NEAR(sumo.time_s(), end_s, 1e-6);
  for (const std::string& id : arrived) through += id.rfind("traffic", 0) == 0 ? 1 : 0;
  EXPECT_EQ(teleports, 0);
  EXPECT_EQ(collisions, 0);
  int leaving = 0;
  for (const RouteCar& c : cars) {
    EXPECT_TRUE(parked_seen.count(c.id)) << c.id << " never stood in a space";
    if (c.leaves) {
      ++leaving;
      EXPECT_TRUE(arrived.count(c.id)) << c.id << " was to leave but did not reach the exit";
    } else {
      EXPECT_FALSE(arrived.count(c.id)) << c.id << " was to stand to the end";
    }
  }
  EXPECT_EQ(std::to_string(leaving), fam.at("departures"));
  EXPECT_GT(leaving, 0);
  EXPECT_LE(most_in_spaces, std::stoi(fam.at("spaces")));
  EXPECT_LE(most_in_spaces, std::stoi(fam.at("peak_occupancy")));
  const double traffic_per_hour = std::stod(fam.at("traffic_per_hour"));
  EXPECT_GE(through, static_cast<int>(traffic_per_hour * std::stod(fam.at("simulated_s")) / 3600.0) - 2);
}

TEST(WholeLot, ShippedLotRunsSoundInPlainSumo) {
  SCOPED_TRACE("sumo_scenarios/whole_lot");
  expectSoundInPlainSumo(test::shippedScenario("whole_lot"));
}

TEST(WholeLot, BusyAngledLotRunsSoundInPlainSumo) {
  // The batch example's busiest combination: angled, 180 arrivals per hour.
  LotFamilyParams p = shippedParams();
  p.layout = "angled";
  p.arrivals_per_hour = 180;
  p.seed = 2;
  test::ScratchDir dir("whole_busy");
  const GeneratedScenario g = generateLotScenario(p, dir.path("lot"));
  SCOPED_TRACE(g.name);
  EXPECT_GE(std::stoi(family(g.dir).at("arrivals")), 40);
  expectSoundInPlainSumo(g.dir);
}

}  // namespace
}  // namespace hypark
