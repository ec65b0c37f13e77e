#include "sumo/sumo_files_writer.h"

#include <sys/wait.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <pugixml.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/number_format.h"

namespace hypark {

std::string sumoConfigXml(const SumoConfigXml& c) {
  return std::string(c.xml_declaration ? "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" : "") +
         "<configuration>\n"
         "    <input>\n"
         "        <net-file value=\"" +
         c.net_file +
         "\"/>\n"
         "        <route-files value=\"" +
         c.route_files +
         "\"/>\n"
         "        <additional-files value=\"" +
         c.additional_files +
         "\"/>\n"
         "    </input>\n"
         "    <time>\n"
         "        <begin value=\"" +
         std::to_string(c.begin_s) +
         "\"/>\n"
         "        <end value=\"" +
         std::to_string(c.end_s) +
         "\"/>\n"
         "        <step-length value=\"" +
         shortestNumber(c.step_length_s) +
         "\"/>\n"
         "    </time>\n"
         "    <report>\n"
         "        <no-step-log value=\"true\"/>\n"
         "    </report>\n"
         "</configuration>\n";
}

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

std::string firstErrorLine(const std::string& output) {
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("Error:", 0) == 0) return line;
  std::istringstream again(output);
  for (std::string line; std::getline(again, line);)
    if (!line.empty() && line.rfind("Warning:", 0) != 0) return line;
  return "no output";
}

void runNetconvert(const std::string& args, const std::string& what, const std::string& work_dir) {
  const std::string cmd =
      (work_dir.empty() ? std::string() : "cd " + shellQuote(work_dir) + " && ") + "netconvert " + args + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot start netconvert (Debian package sumo)");
  std::string output;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) output.append(buf, n);
  const int status = ::pclose(pipe);
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
      throw std::runtime_error("netconvert not found (install the Debian package sumo)");
    throw std::runtime_error("netconvert failed on " + what + ": " + firstErrorLine(output));
  }
}

double lanePosition(const std::string& net, const std::string& lane_id, const Point2& p, double tolerance_m,
                    const std::string& what) {
  const std::string where = net + ": lane " + lane_id;
  pugi::xml_document doc;
  if (const auto r = doc.load_file(net.c_str()); !r)
    throw std::runtime_error("cannot read " + net + ": " + r.description());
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
    if (rx.ec != std::errc{} || ry.ec != std::errc{})
      throw std::runtime_error(where + ": bad shape point '" + token + "'");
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
    throw std::runtime_error(where + " misses " + what + " by " + shortestNumber(best_dist) + " m");
  const double length = lane.attribute("length").as_double(along);
  return along > 0.0 ? best_pos * length / along : best_pos;
}

}  // namespace hypark
