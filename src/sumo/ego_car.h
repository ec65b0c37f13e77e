#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/car_model.h"

namespace hypark {

class SumoBridge;

/// vType `<param>` keys that give the ego's geometry beyond SUMO's length and width.
inline constexpr const char* kParamWheelbase = "hypark.wheelbase";          ///< metres
inline constexpr const char* kParamFrontOverhang = "hypark.frontOverhang";  ///< metres, front axle to bumper
inline constexpr const char* kParamRearOverhang = "hypark.rearOverhang";    ///< metres, rear axle to bumper
inline constexpr const char* kParamMaxSteerAngle = "hypark.maxSteerAngle";  ///< degrees
/// Every `hypark.*` key hypark reads; any other is a misspelling.
inline constexpr const char* kEgoParamKeys[] = {kParamWheelbase, kParamFrontOverhang, kParamRearOverhang,
                                                kParamMaxSteerAngle};
/// A road car steers its front wheels 30–45°; outside this range a value is
/// a mistake (radians given for degrees, a typo), not a car.
inline constexpr double kMinMaxSteerAngle_deg = 10.0;
inline constexpr double kMaxMaxSteerAngle_deg = 80.0;

/// Defaults for a vType without the params, as fractions of its length.
struct EgoCarDefaults {
  double wheelbase_per_length{0.6};
  double front_overhang_per_length{0.2};
  double max_steer_deg{40.0};
};

/// The car model of a vType from its `length` and `width` and a lookup of its
/// `<param>` values ("" when a key is not set). `where` starts every message
/// (e.g. `FILE: <vType id="ego_car">`). Throws SumoInputError naming the key
/// and value for a param that is not a finite number, a wheelbase that is not
/// > 0, an overhang < 0, a maximum steering angle not in [10, 80] degrees
/// (saying so when the value looks like radians),
/// lengths that do not add up to the vType's length (within 1 cm), or a
/// geometry that CarModel::validate refuses.
CarModel carModelFromVType(double length_m, double width_m, const std::function<std::string(const char*)>& param,
                           const std::string& where, const EgoCarDefaults& defaults = {});

/// The ego's car model from its SUMO vType (a simulation must be running and
/// the vehicle inserted): length and width from the vType, wheelbase,
/// overhangs and steering limit from its params or the defaults; the rear
/// overhang, when not given, is what the length leaves. Throws SumoInputError
/// naming the vType and the key for a param that is not a number, overhangs
/// that do not add up to the length (within 1 cm), or a geometry that
/// CarModel::validate refuses.
CarModel egoCarModel(const SumoBridge& sumo, const std::string& vehicle_id, const EgoCarDefaults& defaults = {});

/// The speed SUMO holds the ego's moveToXY moves to: when the distance its
/// front bumper moves in a step (along its lane while it is on one) over
/// the step is more than 1.1 times the vehicle's maximum speed, SUMO warns
/// "moved by TraCI ... exceeding maximum speed". That maximum is
/// min(vType maxSpeed, vType desiredMaxSpeed · the vehicle's speedFactor)
/// (MSBaseVehicle::getMaxSpeed): maxSpeed is SUMO's (55.56 m/s when the
/// vType gives none), desiredMaxSpeed from `desired_max_speeds` (by vType id,
/// as written in the files: libsumo 1.15 cannot read it; a car's default of
/// 2778 m/s when absent never binds).
double egoMaxSpeed_mps(const SumoBridge& sumo, const std::string& vehicle_id,
                       const std::map<std::string, double>& desired_max_speeds);

/// One attribute of an XML element, written as given (e.g. minGap="1.0").
struct XmlAttribute {
  std::string name;
  std::string value;
};

/// The ego's `<vType>` as the scenario generators write it: what
/// carModelFromVType reads back (length, width, the hypark.* params) and the
/// SUMO attributes each generator adds.
struct EgoVTypeXml {
  std::string id;
  std::string vehicle_class;  ///< vClass, written before the length; "" for none
  double length_m{0.0};
  double width_m{0.0};
  std::vector<XmlAttribute> attributes;  ///< written after the width, in this order
  double wheelbase_m{0.0};
  double front_overhang_m{0.0};
  double rear_overhang_m{0.0};
  double max_steer_deg{0.0};
};

/// The `<vType>` element with its `<param>`s (numbers in their shortest
/// round-trip form), each line starting with `indent`, ending in a newline.
std::string egoVTypeXml(const EgoVTypeXml& vtype, const std::string& indent = "    ");

}  // namespace hypark
