#include "sumo/ego_car.h"

#include <libsumo/libsumo.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>

#include "sumo/parking_area_xml.h"

namespace hypark {

CarModel egoCarModel(const std::string& vehicle_id, const EgoCarDefaults& d) {
  const std::string type = libsumo::Vehicle::getTypeID(vehicle_id);
  const std::string where = "vType \"" + type + "\" of the ego \"" + vehicle_id + "\"";
  auto param = [&](const char* key, double fallback) {
    const std::string text = libsumo::VehicleType::getParameter(type, key);
    if (text.empty()) return fallback;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !std::isfinite(v))
      throw SumoInputError(where + ": <param key=\"" + key + "\" value=\"" + text + "\"> is not a finite number");
    return v;
  };
  const double length = libsumo::VehicleType::getLength(type);
  CarModel car;
  car.width_m = libsumo::VehicleType::getWidth(type);
  car.wheelbase_m = param(kParamWheelbase, d.wheelbase_per_length * length);
  car.front_overhang_m = param(kParamFrontOverhang, d.front_overhang_per_length * length);
  car.rear_overhang_m = param(kParamRearOverhang, length - car.wheelbase_m - car.front_overhang_m);
  car.max_steer_rad = param(kParamMaxSteerAngle, d.max_steer_deg) * std::numbers::pi / 180.0;
  if (std::abs(car.length_m() - length) > 0.01)
    throw SumoInputError(where + ": rear overhang " + std::to_string(car.rear_overhang_m) + " + wheelbase " +
                         std::to_string(car.wheelbase_m) + " + front overhang " +
                         std::to_string(car.front_overhang_m) + " m do not add up to the length " +
                         std::to_string(length) + " m");
  try {
    car.validate();
  } catch (const std::invalid_argument& e) {
    throw SumoInputError(where + ": " + e.what());
  }
  return car;
}

}  // namespace hypark
