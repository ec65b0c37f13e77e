#include "generate/tpcap_scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "core/number_format.h"
#include "io/input_error.h"
#include "io/output_file.h"
#include "sumo/ego_car.h"
#include "sumo/sumo_files_writer.h"
#include "sumo/sumo_pose.h"

namespace hypark {

namespace {

namespace fs = std::filesystem;

constexpr double kRoadSpeed_mps = 5.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

void validate(const PlanProblem& p, const std::string& what) {
  auto finite = [&](double v, const std::string& field) {
    if (!std::isfinite(v)) throw InputError(what + ": " + field + " is not a finite number");
  };
  finite(p.start.x, "start x");
  finite(p.start.y, "start y");
  finite(p.start.theta, "start heading");
  finite(p.goal.x, "goal x");
  finite(p.goal.y, "goal y");
  finite(p.goal.theta, "goal heading");
  const Bounds& b = p.world.bounds;
  finite(b.min_x, "bounds min x");
  finite(b.min_y, "bounds min y");
  finite(b.max_x, "bounds max x");
  finite(b.max_y, "bounds max y");
  if (!(b.min_x < b.max_x && b.min_y < b.max_y)) throw InputError(what + ": the bounds are empty");
  for (std::size_t i = 0; i < p.world.obstacles.size(); ++i) {
    const Obstacle& o = p.world.obstacles[i];
    const std::string name = "obstacle " + std::to_string(i + 1);
    const std::size_t min_points = o.kind == ObstacleKind::Wall ? 2 : 3;
    if (o.points.size() < min_points) throw InputError(what + ": " + name + " has too few points");
    for (const Point2& q : o.points) {
      finite(q.x, name + " x");
      finite(q.y, name + " y");
    }
    if (o.kind == ObstacleKind::Wall) finite(o.width_m, name + " width");
  }
  try {
    p.car.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(what + ": car: " + e.what());
  }
}

/// Runs netconvert; throws naming it and its first error line when it fails.
void runTpcapNetconvert(const fs::path& nod, const fs::path& edg, const fs::path& net) {
  hypark::runNetconvert(
      "--precision 8 --no-warnings --no-turnarounds --offset.disable-normalization"
      " --xml-validation never -n " +
          shellQuote(nod.string()) + " -e " + shellQuote(edg.string()) + " -o " + shellQuote(net.string()),
      edg.string());
}

}  // namespace

TpcapScenarioFiles writeTpcapScenario(const PlanProblem& problem, const std::string& out_dir) {
  const std::string name = problem.name.empty() ? "tpcap" : "tpcap_" + problem.name;
  validate(problem, problem.name.empty() ? "TPCAP problem" : problem.name);
  const fs::path dir = createOutputFolder(out_dir, "scenario folder");

  TpcapScenarioFiles files;
  files.dir = dir.string();
  files.scenario_file = (dir / "scenario.pbtxt").string();
  files.sumocfg_file = (dir / "tpcap.sumocfg").string();
  files.net_file = (dir / "tpcap.net.xml").string();
  files.lane_id = std::string(kTpcapEdgeId) + "_0";

  const CarModel& car = problem.car;
  const Pose2 start{problem.start.x, problem.start.y, normalizeAngle(problem.start.theta)};
  const SumoPose front = sumoFromRearAxle(start, car);
  const double cx = std::cos(start.theta), sy = std::sin(start.theta);
  const double L = kTpcapRoadHalfLength_m;

  // ---- road network ----
  std::ostringstream nod;
  nod << "<nodes>\n"
      << "    <node id=\"road_begin\" x=\"" << shortestNumber(front.x - L * cx) << "\" y=\""
      << shortestNumber(front.y - L * sy) << "\" type=\"dead_end\"/>\n"
      << "    <node id=\"road_end\" x=\"" << shortestNumber(front.x + L * cx) << "\" y=\""
      << shortestNumber(front.y + L * sy) << "\" type=\"dead_end\"/>\n"
      << "</nodes>\n";
  std::ostringstream edg;
  edg << "<edges>\n"
      << "    <edge id=\"" << kTpcapEdgeId << "\" from=\"road_begin\" to=\"road_end\" numLanes=\"1\" speed=\""
      << shortestNumber(kRoadSpeed_mps) << "\" spreadType=\"center\"/>\n"
      << "</edges>\n";
  const fs::path nod_file = dir / "tpcap.nod.xml", edg_file = dir / "tpcap.edg.xml";
  writeOutputFile(nod_file.string(), nod.str());
  writeOutputFile(edg_file.string(), edg.str());
  runTpcapNetconvert(nod_file, edg_file, files.net_file);
  files.depart_pos_m =
      lanePosition(files.net_file, files.lane_id, {front.x, front.y}, 1e-4, "the start's front bumper");

  // ---- obstacles ----
  std::ostringstream add;
  add << "<additional>\n";
  for (std::size_t i = 0; i < problem.world.obstacles.size(); ++i) {
    const Obstacle& o = problem.world.obstacles[i];
    const bool wall = o.kind == ObstacleKind::Wall;
    add << "    <poly id=\"obstacle_" << i + 1 << "\" type=\"" << kTpcapObstacleType
        << "\" color=\"160,160,160\" fill=\"" << (wall ? "0" : "1") << "\" layer=\"1\"";
    if (wall) add << " lineWidth=\"" << shortestNumber(o.width_m) << "\"";
    add << " shape=\"";
    for (std::size_t k = 0; k < o.points.size(); ++k)
      add << (k ? " " : "") << shortestNumber(o.points[k].x) << "," << shortestNumber(o.points[k].y);
    add << "\"/>\n";
  }
  add << "</additional>\n";
  writeOutputFile((dir / "tpcap.add.xml").string(), add.str());

  // ---- ego ----
  std::ostringstream rou;
  rou << "<routes>\n"
      << egoVTypeXml({.id = kTpcapEgoTypeId,
                      .vehicle_class = "passenger",
                      .length_m = car.length_m(),
                      .width_m = car.width_m,
                      .attributes = {{"maxSpeed", shortestNumber(kRoadSpeed_mps)}},
                      .wheelbase_m = car.wheelbase_m,
                      .front_overhang_m = car.front_overhang_m,
                      .rear_overhang_m = car.rear_overhang_m,
                      .max_steer_deg = car.max_steer_rad * kDegPerRad})
      << "    <vehicle id=\"" << kTpcapEgoId << "\" type=\"" << kTpcapEgoTypeId << "\" depart=\"0\" departPos=\""
      << shortestNumber(files.depart_pos_m) << "\" departSpeed=\"0\" departLane=\"0\">\n"
      << "        <route edges=\"" << kTpcapEdgeId << "\"/>\n"
      << "    </vehicle>\n"
      << "</routes>\n";
  writeOutputFile((dir / "tpcap.rou.xml").string(), rou.str());

  writeOutputFile(files.sumocfg_file, sumoConfigXml({.net_file = "tpcap.net.xml",
                                                     .route_files = "tpcap.rou.xml",
                                                     .additional_files = "tpcap.add.xml",
                                                     .end_s = 300,
                                                     .xml_declaration = false}));

  // ---- scenario.pbtxt ----
  const SumoPose goal = sumoFromRearAxle({problem.goal.x, problem.goal.y, normalizeAngle(problem.goal.theta)}, car);
  const Bounds& b = problem.world.bounds;
  std::ostringstream sc;
  std::string source = problem.name;
  std::replace_if(
      source.begin(), source.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; }, ' ');
  sc << "# hypark run scenario, generated by tools/tpcap_to_sumo from TPCAP " << source << ".\n"
     << "# goal_pose: the TPCAP goal's front bumper in SUMO's convention (navigation degrees).\n"
     << "name: " << textFormatString(name) << "\n"
     << "sumocfg: \"tpcap.sumocfg\"\n"
     << "ego: " << textFormatString(kTpcapEgoId) << "\n"
     << "goal_pose { x: " << shortestNumber(goal.x) << " y: " << shortestNumber(goal.y)
     << " angle_deg: " << shortestNumber(goal.angle_deg) << " }\n"
     << "seed: 1\n"
     << "boundary { x: " << shortestNumber(b.min_x) << " y: " << shortestNumber(b.min_y) << " }\n"
     << "boundary { x: " << shortestNumber(b.max_x) << " y: " << shortestNumber(b.min_y) << " }\n"
     << "boundary { x: " << shortestNumber(b.max_x) << " y: " << shortestNumber(b.max_y) << " }\n"
     << "boundary { x: " << shortestNumber(b.min_x) << " y: " << shortestNumber(b.max_y) << " }\n";
  writeOutputFile(files.scenario_file, sc.str());
  return files;
}

}  // namespace hypark
