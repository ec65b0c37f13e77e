#include "sumo/scenario_files.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <numbers>
#include <pugixml.hpp>
#include <sstream>

#include "core/number_format.h"
#include "core/polygon.h"
#include "sumo/ego_car.h"
#include "sumo/parking_area_xml.h"
#include "sumo/xml_attributes.h"

namespace hypark {

namespace {

// Why `file` cannot be read as a file, or "" when it can be opened.
std::string unreadable(const std::string& file) {
  std::error_code ec;
  const auto st = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(st)) return ec ? ec.message() : "no such file";
  if (std::filesystem::is_directory(st)) return "it is a directory";
  if (!std::filesystem::is_regular_file(st)) return "not a regular file";
  if (std::FILE* f = std::fopen(file.c_str(), "rb")) {
    std::fclose(f);
    return "";
  }
  return std::strerror(errno);
}

pugi::xml_document load(const std::string& file, const std::string& what) {
  pugi::xml_document doc;
  if (const std::string why = unreadable(file); !why.empty())
    throw SumoInputError(file + ": cannot read " + what + ": " + why);
  const pugi::xml_parse_result parsed = doc.load_file(file.c_str());
  if (!parsed)
    throw SumoInputError(file + ": cannot read " + what + ": " + parsed.description() + " (at byte " +
                         std::to_string(parsed.offset) + ")");
  return doc;
}

// SUMO lists files separated by commas (and tolerates blanks).
std::vector<std::string> fileList(const std::string& value, const std::filesystem::path& folder) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(value);
  while (std::getline(in, item, ',')) {
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    if (b == std::string::npos) continue;
    const std::filesystem::path p(item.substr(b, e - b + 1));
    out.push_back((p.is_relative() ? folder / p : p).lexically_normal().string());
  }
  return out;
}

std::string optionValue(const pugi::xml_node& root, const char* name) {
  const pugi::xml_node n = root.find_node([name](const pugi::xml_node& x) { return std::string(x.name()) == name; });
  return n ? n.attribute("value").value() : "";
}

bool truthy(const char* v) { return std::string(v) == "true" || std::string(v) == "1"; }

// The first <stop> of a vehicle: its own child, or the first of its inline or named route.
pugi::xml_node firstStop(const pugi::xml_node& vehicle, const std::map<std::string, pugi::xml_node>& routes) {
  if (const pugi::xml_node s = vehicle.child("stop")) return s;
  if (const pugi::xml_node r = vehicle.child("route"))
    if (const pugi::xml_node s = r.child("stop")) return s;
  if (const auto it = routes.find(vehicle.attribute("route").value()); it != routes.end())
    return it->second.child("stop");
  return {};
}

}  // namespace

SumoConfigFiles readSumoConfig(const std::string& sumocfg) {
  const pugi::xml_document doc = load(sumocfg, "SUMO configuration");
  const pugi::xml_node root = doc.child("configuration") ? doc.child("configuration") : doc.child("sumoConfiguration");
  if (!root) throw SumoInputError(sumocfg + ": not a SUMO configuration (no <configuration> element)");
  const std::filesystem::path folder = std::filesystem::path(sumocfg).parent_path();
  SumoConfigFiles c;
  c.sumocfg = sumocfg;
  const auto nets = fileList(optionValue(root, "net-file"), folder);
  if (nets.empty()) throw SumoInputError(sumocfg + ": <net-file> is missing");
  c.net_file = nets.front();
  c.route_files = fileList(optionValue(root, "route-files"), folder);
  c.additional_files = fileList(optionValue(root, "additional-files"), folder);
  std::error_code ec;
  for (const std::vector<std::string>* list :
       std::initializer_list<const std::vector<std::string>*>{&nets, &c.route_files, &c.additional_files})
    for (const std::string& f : *list)
      if (const std::string why = unreadable(f); !why.empty())
        throw SumoInputError(sumocfg + ": cannot read the listed file " + f + ": " + why);
  auto seconds = [&](const char* name) -> std::optional<double> {
    const pugi::xml_node n = root.find_node([name](const pugi::xml_node& x) { return std::string(x.name()) == name; });
    if (!n || !n.attribute("value")) return std::nullopt;
    return xmlNumber(n, "value", 0.0, sumocfg);
  };
  c.step_length_s = seconds("step-length");
  c.end_s = seconds("end");
  return c;
}

namespace {

bool xmlTrue(const char* v) {
  std::string s(v);
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s == "1" || s == "true" || s == "yes" || s == "on" || s == "x" || s == "t";
}

std::string element(const pugi::xml_node& n) {
  return "<" + std::string(n.name()) + " id=\"" + n.attribute("id").value() + "\">";
}

void checkVType(const pugi::xml_node& t, const std::string& file) {
  for (const char* attr : {"length", "width"}) {
    const double v = xmlNumber(t, attr, 1.0, file);
    if (!(v > 0.0))
      throw SumoInputError(file + ": " + element(t) + " attribute " + attr + "=\"" + t.attribute(attr).value() +
                           "\" must be > 0");
  }
  for (const char* attr : {"minGap", "maxSpeed", "desiredMaxSpeed", "accel", "decel", "tau", "height"})
    xmlNumber(t, attr, 0.0, file);
}

// The points of a SUMO shape ("x,y[,z] x,y[,z] ..."), z dropped.
std::vector<Point2> shapePoints(const pugi::xml_node& poly, const std::string& file) {
  std::vector<Point2> pts;
  std::istringstream in(poly.attribute("shape").value());
  for (std::string token; in >> token;) {
    double xy[2] = {0.0, 0.0};
    std::size_t at = 0;
    for (int k = 0; k < 2; ++k) {
      const std::size_t comma = token.find(',', at);
      if (k == 0 && comma == std::string::npos) break;
      const std::string part = token.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
      char* end = nullptr;
      xy[k] = std::strtod(part.c_str(), &end);
      if (part.empty() || *end != '\0' || !std::isfinite(xy[k]))
        throw SumoInputError(file + ": " + element(poly) + " shape point \"" + token + "\" is not two finite numbers");
      at = comma + 1;
    }
    pts.push_back({xy[0], xy[1]});
  }
  return pts;
}

/// Checks one <poly> as extractWorld will judge it, and returns how many
/// repeated points extractWorld will drop from it.
std::size_t checkPoly(const pugi::xml_node& poly, const std::string& file) {
  if (xmlTrue(poly.attribute("geo").value())) return 0;  // lon/lat: SUMO converts them first
  const bool filled = xmlTrue(poly.attribute("fill").value());
  std::vector<Point2> pts = shapePoints(poly, file);
  const std::size_t dropped = dropRepeatedVertices(pts, filled ? Closure::Closed : Closure::Open);
  if (pts.size() < 2)
    throw SumoInputError(file + ": " + element(poly) + " shape has " +
                         (pts.size() == 1 ? std::string("1 distinct point") : std::string("no points")) +
                         ", an obstacle needs at least 2 (a filled one with no area is a wall along them)");
  if (!filled || pts.size() < 3 || hasZeroArea(pts)) return dropped;
  if (!isSimplePolygon(relativeTo(pts, pts.front())))
    throw SumoInputError(file + ": " + element(poly) +
                         " is filled but its shape crosses itself, so it has no inside (split it into simple "
                         "polygons, or set fill=\"0\" for a wall along it)");
  return dropped;
}

/// The ego's `hypark.*` param keys: an unknown one (a misspelling such as
/// "hypark.maxSteer") or a known one without its prefix ("wheelbase") is an
/// error naming the keys hypark reads, since the default car would otherwise
/// be used without a word. Returns whether any hypark.* key is given.
bool checkEgoParamKeys(const pugi::xml_node& vtype, const std::string& where) {
  std::string known;
  for (const char* k : kEgoParamKeys) known += std::string(known.empty() ? "" : ", ") + k;
  auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  bool any = false;
  for (const pugi::xml_node p : vtype.children("param")) {
    const std::string key = p.attribute("key").value();
    const bool is_known =
        std::any_of(std::begin(kEgoParamKeys), std::end(kEgoParamKeys), [&](const char* k) { return key == k; });
    if (key.rfind("hypark.", 0) == 0) {
      if (!is_known) throw SumoInputError(where + ": unknown <param key=\"" + key + "\"> (hypark reads " + known + ")");
      any = true;
      continue;
    }
    for (const char* k : kEgoParamKeys)
      if (lower(key) == lower(std::string(k).substr(7)))
        throw SumoInputError(where + ": <param key=\"" + key + "\"> is read only as " + k + " (hypark reads " + known +
                             ")");
  }
  return any;
}

}  // namespace

std::vector<std::string> checkSumoInputs(const SumoConfigFiles& files, const std::string& ego_id,
                                         const std::vector<std::string>& ignore_polygon_types) {
  {
    const pugi::xml_document net = load(files.net_file, "network");
    if (!net.child("net")) throw SumoInputError(files.net_file + ": not a SUMO network (no <net> element)");
  }
  std::string ego_type;
  bool ego_seen = false;
  std::vector<std::string> all = files.route_files;
  all.insert(all.end(), files.additional_files.begin(), files.additional_files.end());
  std::vector<std::pair<std::string, pugi::xml_document>> docs;
  for (const std::string& file : all) {
    docs.emplace_back(file, load(file, "SUMO file"));
    const pugi::xml_node root = docs.back().second.document_element();
    for (const pugi::xml_node v : root.children())
      if (!ego_seen && (std::string(v.name()) == "vehicle" || std::string(v.name()) == "trip") &&
          v.attribute("id").value() == ego_id) {
        ego_seen = true;
        ego_type = v.attribute("type").value();
      }
  }
  std::vector<std::string> notes;
  for (const auto& [file, doc] : docs) {
    for (const pugi::xpath_node x : doc.select_nodes("//vType")) {
      const pugi::xml_node t = x.node();
      checkVType(t, file);
      if (ego_type.empty() || t.attribute("id").value() != ego_type || !t.attribute("length")) continue;
      const std::string where = file + ": " + element(t) + " (the ego's vType)";
      const bool any_hypark_param = checkEgoParamKeys(t, where);
      const CarModel car = carModelFromVType(
          xmlNumber(t, "length", 0.0, file), xmlNumber(t, "width", 1.8, file),
          [&t](const char* key) -> std::string {
            for (const pugi::xml_node p : t.children("param"))
              if (std::string(p.attribute("key").value()) == key) return p.attribute("value").value();
            return "";
          },
          where);
      if (!any_hypark_param)
        notes.push_back(where + " has no hypark.* params: default geometry used (wheelbase " +
                        fixedNumber(car.wheelbase_m, 2) + " m, front overhang " + fixedNumber(car.front_overhang_m, 2) +
                        " m, rear overhang " + fixedNumber(car.rear_overhang_m, 2) + " m, maximum steering angle " +
                        fixedNumber(car.max_steer_rad * 180.0 / std::numbers::pi, 1) + " degrees)");
    }
    DroppedVertices dropped;
    for (const pugi::xpath_node x : doc.select_nodes("//poly")) {
      const std::string type = x.node().attribute("type").value();
      if (std::find(ignore_polygon_types.begin(), ignore_polygon_types.end(), type) != ignore_polygon_types.end())
        continue;  // extractWorld does not read it
      dropped.add(checkPoly(x.node(), file));
    }
    if (const std::string note = droppedVerticesNote(file, dropped); !note.empty()) notes.push_back(note);
  }
  return notes;
}

std::map<std::string, double> readVTypeDesiredMaxSpeeds(const SumoConfigFiles& files) {
  std::vector<std::string> all = files.route_files;
  all.insert(all.end(), files.additional_files.begin(), files.additional_files.end());
  std::map<std::string, double> speeds;
  for (const std::string& file : all) {
    const pugi::xml_document doc = load(file, "SUMO file");
    for (const pugi::xpath_node x : doc.select_nodes("//vType[@desiredMaxSpeed]"))
      speeds[x.node().attribute("id").value()] = xmlNumber(x.node(), "desiredMaxSpeed", 0.0, file);
  }
  return speeds;
}

std::vector<RouteVehicle> readRouteVehicles(const std::vector<std::string>& route_files) {
  std::vector<RouteVehicle> out;
  for (const std::string& file : route_files) {
    const pugi::xml_document doc = load(file, "routes file");
    const pugi::xml_node root = doc.child("routes");
    if (!root) throw SumoInputError(file + ": not a SUMO routes file (no <routes> element)");
    std::map<std::string, pugi::xml_node> routes;
    for (const pugi::xml_node r : root.children("route")) routes[r.attribute("id").value()] = r;
    for (const pugi::xml_node v : root.children()) {
      const std::string tag = v.name();
      if (tag != "vehicle" && tag != "trip") continue;
      RouteVehicle rv;
      rv.id = v.attribute("id").value();
      if (rv.id.empty()) throw SumoInputError(file + ": a <" + tag + "> has no id");
      const char* depart = v.attribute("depart").value();
      char* end = nullptr;
      const double d = std::strtod(depart, &end);
      if (end != depart && *end == '\0') rv.depart_s = d;
      if (const pugi::xml_node stop = firstStop(v, routes); stop && truthy(stop.attribute("parking").value())) {
        rv.parks_at = stop.attribute("parkingArea").value();
        if (stop.attribute("until"))
          rv.parked_until_s = xmlNumber(stop, "until", rv.parked_until_s, file);
        else if (stop.attribute("duration"))
          rv.parked_until_s = rv.depart_s + xmlNumber(stop, "duration", 0.0, file);
      }
      out.push_back(std::move(rv));
    }
  }
  return out;
}

}  // namespace hypark
