#include "sumo/ego_car.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>

#include "core/number_format.h"
#include "sumo/parking_area_xml.h"
#include "sumo/sumo_bridge.h"

namespace hypark {

CarModel carModelFromVType(double length, double width, const std::function<std::string(const char*)>& lookup,
                           const std::string& where, const EgoCarDefaults& d) {
  auto fail = [&](const std::string& what) { return SumoInputError(where + ": " + what); };
  auto param = [&](const char* key, double fallback) {
    const std::string text = lookup(key);
    if (text.empty()) return fallback;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !std::isfinite(v))
      throw fail(std::string("<param key=\"") + key + "\" value=\"" + text + "\"> is not a finite number");
    return v;
  };
  // Each named on its own first: a negative wheelbase would otherwise show
  // only as lengths that do not add up.
  auto check = [&](const char* key, double v, bool ok, const char* must) {
    if (!ok) throw fail(std::string("<param key=\"") + key + "\" value=\"" + lookup(key) + "\"> " + must);
    return v;
  };
  CarModel car;
  car.width_m = width;
  const double wheelbase = param(kParamWheelbase, d.wheelbase_per_length * length);
  car.wheelbase_m = check(kParamWheelbase, wheelbase, wheelbase > 0.0, "must be > 0 (metres)");
  const double front = param(kParamFrontOverhang, d.front_overhang_per_length * length);
  car.front_overhang_m = check(kParamFrontOverhang, front, front >= 0.0, "must be >= 0 (metres)");
  const double rear = param(kParamRearOverhang, length - car.wheelbase_m - car.front_overhang_m);
  if (!lookup(kParamRearOverhang).empty()) check(kParamRearOverhang, rear, rear >= 0.0, "must be >= 0 (metres)");
  car.rear_overhang_m = rear;
  const double steer_deg = param(kParamMaxSteerAngle, d.max_steer_deg);
  if (!(steer_deg >= kMinMaxSteerAngle_deg && steer_deg <= kMaxMaxSteerAngle_deg)) {
    std::string what = std::string("<param key=\"") + kParamMaxSteerAngle + "\" value=\"" +
                       (lookup(kParamMaxSteerAngle).empty() ? shortestNumber(steer_deg) : lookup(kParamMaxSteerAngle)) +
                       "\">: the maximum steering angle must be in [" + shortestNumber(kMinMaxSteerAngle_deg) + ", " +
                       shortestNumber(kMaxMaxSteerAngle_deg) + "] degrees";
    if (steer_deg > 0.0 && steer_deg <= 0.5 * std::numbers::pi)
      what += " (degrees expected; " + shortestNumber(steer_deg) + " looks like radians, " +
              fixedNumber(steer_deg * 180.0 / std::numbers::pi, 1) + " degrees)";
    throw fail(what);
  }
  car.max_steer_rad = steer_deg * std::numbers::pi / 180.0;
  if (std::abs(car.length_m() - length) > 0.01)
    throw fail("rear overhang " + std::to_string(car.rear_overhang_m) + " + wheelbase " +
               std::to_string(car.wheelbase_m) + " + front overhang " + std::to_string(car.front_overhang_m) +
               " m do not add up to the length " + std::to_string(length) + " m");
  try {
    car.validate();
  } catch (const std::invalid_argument& e) {
    throw fail(e.what());
  }
  return car;
}

CarModel egoCarModel(const SumoBridge& sumo, const std::string& vehicle_id, const EgoCarDefaults& d) {
  const std::string type = sumo.vehicleTypeID(vehicle_id);
  return carModelFromVType(
      sumo.vTypeLength(type), sumo.vTypeWidth(type), [&](const char* key) { return sumo.vTypeParameter(type, key); },
      "vType \"" + type + "\" of the ego \"" + vehicle_id + "\"", d);
}

double egoMaxSpeed_mps(const SumoBridge& sumo, const std::string& vehicle_id,
                       const std::map<std::string, double>& desired_max_speeds) {
  const std::string type = sumo.vehicleTypeID(vehicle_id);
  const double max_speed = sumo.vTypeMaxSpeed(type);
  const auto desired = desired_max_speeds.find(type);
  if (desired == desired_max_speeds.end()) return max_speed;
  return std::min(max_speed, desired->second * sumo.speedFactor(vehicle_id));
}

std::string egoVTypeXml(const EgoVTypeXml& v, const std::string& indent) {
  std::string xml = indent + "<vType id=\"" + v.id + "\"";
  if (!v.vehicle_class.empty()) xml += " vClass=\"" + v.vehicle_class + "\"";
  xml += " length=\"" + shortestNumber(v.length_m) + "\" width=\"" + shortestNumber(v.width_m) + "\"";
  for (const XmlAttribute& a : v.attributes) xml += " " + a.name + "=\"" + a.value + "\"";
  xml += ">\n";
  for (const auto& [key, value] : {std::pair{kParamWheelbase, v.wheelbase_m},
                                   {kParamFrontOverhang, v.front_overhang_m},
                                   {kParamRearOverhang, v.rear_overhang_m},
                                   {kParamMaxSteerAngle, v.max_steer_deg}})
    xml += indent + "    <param key=\"" + key + "\" value=\"" + shortestNumber(value) + "\"/>\n";
  return xml + indent + "</vType>\n";
}

}  // namespace hypark
