#include "app/tpcap_scenario.h"

#include <sys/wait.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>
#include <pugixml.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "app/output_file.h"
#include "io/input_error.h"
#include "sumo/sumo_pose.h"

namespace hypark {

namespace {

namespace fs = std::filesystem;

constexpr double kRoadSpeed_mps = 5.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// Shortest text that reads back as the same double ("-0" becomes "0").
std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v + 0.0);
  return std::string(buf, r.ptr);
}

/// A string literal of the protobuf text format.
std::string textFormatString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\%03o", static_cast<unsigned char>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

std::string firstLine(const std::string& text) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("Error:", 0) == 0) return line;
  std::istringstream again(text);
  for (std::string line; std::getline(again, line);)
    if (!line.empty() && line.rfind("Warning:", 0) != 0) return line;
  return "no output";
}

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
void runNetconvert(const fs::path& nod, const fs::path& edg, const fs::path& net) {
  const std::string cmd = "netconvert --precision 8 --no-warnings --no-turnarounds --offset.disable-normalization"
                          " --xml-validation never -n " +
                          shellQuote(nod.string()) + " -e " + shellQuote(edg.string()) + " -o " +
                          shellQuote(net.string()) + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot start netconvert (Debian package sumo)");
  std::string output;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) output.append(buf, n);
  const int status = ::pclose(pipe);
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
      throw std::runtime_error("netconvert not found (install the Debian package sumo)");
    throw std::runtime_error("netconvert failed on " + edg.string() + ": " + firstLine(output));
  }
}

/// The lane position (SUMO's, i.e. scaled to the lane's length attribute) of
/// the point of the lane's shape nearest to `p`; throws when `p` is farther
/// than `tolerance_m` from it.
double lanePosition(const fs::path& net, const std::string& lane_id, const Point2& p, double tolerance_m) {
  const std::string where = net.string() + ": lane " + lane_id;
  pugi::xml_document doc;
  if (const auto r = doc.load_file(net.c_str()); !r)
    throw std::runtime_error("cannot read " + net.string() + ": " + r.description());
  pugi::xml_node lane;
  for (const pugi::xml_node edge : doc.child("net").children("edge"))
    for (const pugi::xml_node l : edge.children("lane"))
      if (lane_id == l.attribute("id").value()) lane = l;
  if (!lane) throw std::runtime_error(where + " is missing");
  std::vector<Point2> shape;
  std::istringstream in(lane.attribute("shape").value());
  for (std::string token; in >> token;) {
    Point2 q;
    const auto comma = token.find(',');
    if (comma == std::string::npos) throw std::runtime_error(where + ": bad shape point '" + token + "'");
    const char* begin = token.data();
    const auto rx = std::from_chars(begin, begin + comma, q.x);
    const auto ry = std::from_chars(begin + comma + 1, begin + token.size(), q.y);
    if (rx.ec != std::errc{} || ry.ec != std::errc{}) throw std::runtime_error(where + ": bad shape point '" + token + "'");
    shape.push_back(q);
  }
  if (shape.size() < 2) throw std::runtime_error(where + " has no shape");
  double best_dist = std::numeric_limits<double>::infinity(), best_pos = 0.0, along = 0.0;
  for (std::size_t i = 0; i + 1 < shape.size(); ++i) {
    const double dx = shape[i + 1].x - shape[i].x, dy = shape[i + 1].y - shape[i].y;
    const double len = std::hypot(dx, dy);
    double t = len > 0.0 ? ((p.x - shape[i].x) * dx + (p.y - shape[i].y) * dy) / (len * len) : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const double d = std::hypot(shape[i].x + t * dx - p.x, shape[i].y + t * dy - p.y);
    if (d < best_dist) {
      best_dist = d;
      best_pos = along + t * len;
    }
    along += len;
  }
  if (best_dist > tolerance_m)
    throw std::runtime_error(where + " misses the start's front bumper by " + num(best_dist) + " m");
  const double length = lane.attribute("length").as_double(along);
  return along > 0.0 ? best_pos * length / along : best_pos;
}

}  // namespace

TpcapScenarioFiles writeTpcapScenario(const PlanProblem& problem, const std::string& out_dir) {
  const std::string name = problem.name.empty() ? "tpcap" : "tpcap_" + problem.name;
  validate(problem, problem.name.empty() ? "TPCAP problem" : problem.name);
  if (out_dir.empty()) throw std::runtime_error("no output folder given");

  const fs::path dir = fs::absolute(fs::path(out_dir));
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create scenario folder " + out_dir + ": " + ec.message());
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("cannot create scenario folder " + out_dir + ": not a directory");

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
      << "    <node id=\"road_begin\" x=\"" << num(front.x - L * cx) << "\" y=\"" << num(front.y - L * sy)
      << "\" type=\"dead_end\"/>\n"
      << "    <node id=\"road_end\" x=\"" << num(front.x + L * cx) << "\" y=\"" << num(front.y + L * sy)
      << "\" type=\"dead_end\"/>\n"
      << "</nodes>\n";
  std::ostringstream edg;
  edg << "<edges>\n"
      << "    <edge id=\"" << kTpcapEdgeId << "\" from=\"road_begin\" to=\"road_end\" numLanes=\"1\" speed=\""
      << num(kRoadSpeed_mps) << "\" spreadType=\"center\"/>\n"
      << "</edges>\n";
  const fs::path nod_file = dir / "tpcap.nod.xml", edg_file = dir / "tpcap.edg.xml";
  writeOutputFile(nod_file.string(), nod.str());
  writeOutputFile(edg_file.string(), edg.str());
  runNetconvert(nod_file, edg_file, files.net_file);
  files.depart_pos_m = lanePosition(files.net_file, files.lane_id, {front.x, front.y}, 1e-4);

  // ---- obstacles ----
  std::ostringstream add;
  add << "<additional>\n";
  for (std::size_t i = 0; i < problem.world.obstacles.size(); ++i) {
    const Obstacle& o = problem.world.obstacles[i];
    const bool wall = o.kind == ObstacleKind::Wall;
    add << "    <poly id=\"obstacle_" << i + 1 << "\" type=\"" << kTpcapObstacleType
        << "\" color=\"160,160,160\" fill=\"" << (wall ? "0" : "1") << "\" layer=\"1\"";
    if (wall) add << " lineWidth=\"" << num(o.width_m) << "\"";
    add << " shape=\"";
    for (std::size_t k = 0; k < o.points.size(); ++k)
      add << (k ? " " : "") << num(o.points[k].x) << "," << num(o.points[k].y);
    add << "\"/>\n";
  }
  add << "</additional>\n";
  writeOutputFile((dir / "tpcap.add.xml").string(), add.str());

  // ---- ego ----
  std::ostringstream rou;
  rou << "<routes>\n"
      << "    <vType id=\"" << kTpcapEgoTypeId << "\" vClass=\"passenger\" length=\"" << num(car.length_m())
      << "\" width=\"" << num(car.width_m) << "\" maxSpeed=\"" << num(kRoadSpeed_mps) << "\">\n"
      << "        <param key=\"hypark.wheelbase\" value=\"" << num(car.wheelbase_m) << "\"/>\n"
      << "        <param key=\"hypark.frontOverhang\" value=\"" << num(car.front_overhang_m) << "\"/>\n"
      << "        <param key=\"hypark.rearOverhang\" value=\"" << num(car.rear_overhang_m) << "\"/>\n"
      << "        <param key=\"hypark.maxSteerAngle\" value=\"" << num(car.max_steer_rad * kDegPerRad) << "\"/>\n"
      << "    </vType>\n"
      << "    <vehicle id=\"" << kTpcapEgoId << "\" type=\"" << kTpcapEgoTypeId << "\" depart=\"0\" departPos=\""
      << num(files.depart_pos_m) << "\" departSpeed=\"0\" departLane=\"0\">\n"
      << "        <route edges=\"" << kTpcapEdgeId << "\"/>\n"
      << "    </vehicle>\n"
      << "</routes>\n";
  writeOutputFile((dir / "tpcap.rou.xml").string(), rou.str());

  writeOutputFile(files.sumocfg_file,
                  "<configuration>\n"
                  "    <input>\n"
                  "        <net-file value=\"tpcap.net.xml\"/>\n"
                  "        <route-files value=\"tpcap.rou.xml\"/>\n"
                  "        <additional-files value=\"tpcap.add.xml\"/>\n"
                  "    </input>\n"
                  "    <time>\n"
                  "        <begin value=\"0\"/>\n"
                  "        <end value=\"300\"/>\n"
                  "        <step-length value=\"0.1\"/>\n"
                  "    </time>\n"
                  "    <report>\n"
                  "        <no-step-log value=\"true\"/>\n"
                  "    </report>\n"
                  "</configuration>\n");

  // ---- scenario.pbtxt ----
  const SumoPose goal = sumoFromRearAxle({problem.goal.x, problem.goal.y, normalizeAngle(problem.goal.theta)}, car);
  const Bounds& b = problem.world.bounds;
  std::ostringstream sc;
  std::string source = problem.name;
  std::replace_if(source.begin(), source.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; }, ' ');
  sc << "# hypark run scenario, generated by tools/tpcap_to_sumo from TPCAP " << source << ".\n"
     << "# goal_pose: the TPCAP goal's front bumper in SUMO's convention (navigation degrees).\n"
     << "name: " << textFormatString(name) << "\n"
     << "sumocfg: \"tpcap.sumocfg\"\n"
     << "ego: " << textFormatString(kTpcapEgoId) << "\n"
     << "goal_pose { x: " << num(goal.x) << " y: " << num(goal.y) << " angle_deg: " << num(goal.angle_deg) << " }\n"
     << "seed: 1\n"
     << "boundary { x: " << num(b.min_x) << " y: " << num(b.min_y) << " }\n"
     << "boundary { x: " << num(b.max_x) << " y: " << num(b.min_y) << " }\n"
     << "boundary { x: " << num(b.max_x) << " y: " << num(b.max_y) << " }\n"
     << "boundary { x: " << num(b.min_x) << " y: " << num(b.max_y) << " }\n";
  writeOutputFile(files.scenario_file, sc.str());
  return files;
}

}  // namespace hypark
