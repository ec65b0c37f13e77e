#pragma once

#include <string>

#include "core/car_model.h"

namespace hypark {

/// vType `<param>` keys that give the ego's geometry beyond SUMO's length and width.
inline constexpr const char* kParamWheelbase = "hypark.wheelbase";            ///< metres
inline constexpr const char* kParamFrontOverhang = "hypark.frontOverhang";    ///< metres, front axle to bumper
inline constexpr const char* kParamRearOverhang = "hypark.rearOverhang";      ///< metres, rear axle to bumper
inline constexpr const char* kParamMaxSteerAngle = "hypark.maxSteerAngle";    ///< degrees

/// Defaults for a vType without the params, as fractions of its length.
struct EgoCarDefaults {
  double wheelbase_per_length{0.6};
  double front_overhang_per_length{0.2};
  double max_steer_deg{40.0};
};

/// The ego's car model from its SUMO vType (a simulation must be running and
/// the vehicle inserted): length and width from the vType, wheelbase,
/// overhangs and steering limit from its params or the defaults; the rear
/// overhang, when not given, is what the length leaves. Throws SumoInputError
/// naming the vType and the key for a param that is not a number, overhangs
/// that do not add up to the length (within 1 cm), or a geometry that
/// CarModel::validate refuses.
CarModel egoCarModel(const std::string& vehicle_id, const EgoCarDefaults& defaults = {});

}  // namespace hypark
