#pragma once

#include <limits>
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

/// Every <vehicle> and <trip> of the routes files, in file order. Throws
/// SumoInputError naming the file for an unreadable or malformed file.
std::vector<RouteVehicle> readRouteVehicles(const std::vector<std::string>& route_files);

}  // namespace hypark
