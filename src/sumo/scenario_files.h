#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hypark {

/// The files and times a `.sumocfg` names, with paths resolved against the
/// configuration's folder (as SUMO resolves them).
struct SumoConfigFiles {
  std::string sumocfg;
  std::string net_file;
  std::vector<std::string> route_files;
  std::vector<std::string> additional_files;
  std::optional<double> step_length_s;
  std::optional<double> end_s;
};

/// Reads a `.sumocfg`. Throws SumoInputError naming the file for an
/// unreadable or malformed file, a missing net-file, or a listed file that
/// does not exist (SUMO would fail later with a less precise message).
SumoConfigFiles readSumoConfig(const std::string& sumocfg);

/// A vehicle of a routes file as far as hypark needs it: when it departs and
/// whether it goes straight into a parking space.
struct RouteVehicle {
  std::string id;
  double depart_s{std::numeric_limits<double>::infinity()};  ///< infinity: not a number ("triggered", ...)
  /// The parkingArea of its first stop when that stop has parking="true",
  /// else "". Such a car is expected to stand in its space.
  std::string parks_at;
  /// When that parking stop ends as written (its `until`, or depart +
  /// `duration`); infinity when it gives neither.
  double parked_until_s{std::numeric_limits<double>::infinity()};
};

/// Checks, before SUMO reads them, what SUMO would refuse with an unclear
/// message ("Process Error"), crash on (an assertion for a NaN vType length),
/// or silently accept although hypark cannot use it. Throws SumoInputError
/// naming the file, the element and the attribute or value for:
/// - a network that is not well-formed XML or has no `<net>` element;
/// - a `<vType>` (routes and additional files) whose length or width is not a
///   finite number > 0, or another number (minGap, maxSpeed, desiredMaxSpeed,
///   accel, decel, tau, height) that is not finite;
/// - the ego's vType params (see carModelFromVType; the length SUMO uses when
///   the vType gives none is not known here, so then only the params are checked);
/// - a `<poly>` of an additional file with a coordinate that is not a finite
///   number, fewer than 2 distinct points, or a filled one whose outline
///   crosses itself (SUMO draws such a shape, but it has no inside). Filled
///   shapes of zero area (a line) are fine: they become walls (see
///   extractWorld). Shapes in geo coordinates (geo="true") are checked after
///   SUMO converts them; polygons of `ignore_polygon_types` are not obstacles
///   and are not checked.
/// Repeated points of a shape are not errors: extractWorld drops them. The
/// result has one line per file where it will ("FILE: N repeated vertices
/// dropped in M polygons", see droppedVerticesNote), for the caller to report.
std::vector<std::string> checkSumoInputs(const SumoConfigFiles& files, const std::string& ego_id,
                                         const std::vector<std::string>& ignore_polygon_types = {});

/// The desiredMaxSpeed of every `<vType>` of the routes and additional files
/// that sets one, by vType id: with the vehicle's speedFactor it lowers the
/// speed SUMO holds a moveToXY to (egoMaxSpeed_mps), and libsumo 1.15 has no
/// getter for it. Throws SumoInputError naming the file for an unreadable or
/// malformed file, or a value that is not a finite number.
std::map<std::string, double> readVTypeDesiredMaxSpeeds(const SumoConfigFiles& files);

/// Every <vehicle> and <trip> of the routes files, in file order. Throws
/// SumoInputError naming the file for an unreadable or malformed file.
std::vector<RouteVehicle> readRouteVehicles(const std::vector<std::string>& route_files);

}  // namespace hypark
