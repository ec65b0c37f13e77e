#include "sumo/scenario_files.h"

#include <cstdlib>
#include <filesystem>
#include <map>
#include <pugixml.hpp>
#include <sstream>

#include "sumo/parking_area_xml.h"
#include "sumo/xml_attributes.h"

namespace hypark {

namespace {

pugi::xml_document load(const std::string& file, const std::string& what) {
  pugi::xml_document doc;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw SumoInputError(file + ": cannot read " + what + ": no such file");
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
  for (const std::vector<std::string>* list : std::initializer_list<const std::vector<std::string>*>{&nets, &c.route_files, &c.additional_files})
    for (const std::string& f : *list)
      if (!std::filesystem::is_regular_file(f, ec)) throw SumoInputError(sumocfg + ": the listed file " + f + " does not exist");
  auto seconds = [&](const char* name) -> std::optional<double> {
    const pugi::xml_node n = root.find_node([name](const pugi::xml_node& x) { return std::string(x.name()) == name; });
    if (!n || !n.attribute("value")) return std::nullopt;
    return xmlNumber(n, "value", 0.0, sumocfg);
  };
  c.step_length_s = seconds("step-length");
  c.end_s = seconds("end");
  return c;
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
