#pragma once

#include <optional>
#include <string>
#include <vector>

#include "collision/moving_vehicle.h"
#include "collision/obstacle.h"

namespace hypark {

class SumoBridge;

/// What to take from the running simulation as the ego's static world.
struct WorldExtractionOptions {
  std::string ego_id;
  /// Polygons of these SUMO types are not obstacles (e.g. "parking" markings).
  std::vector<std::string> ignore_polygon_types;
  /// A vehicle slower than this (or parked) is a standing obstacle.
  double standing_speed_mps{0.1};
  /// The area the ego may use; without it, the network's bounding box.
  std::optional<std::vector<Point2>> boundary;
};

/// The footprint rectangle of a SUMO vehicle from its front-bumper pose,
/// length and width (corners counter-clockwise from rear-right).
Footprint vehicleFootprint(const SumoBridge& sumo, const std::string& vehicle_id);

/// Reads the obstacles of the running SUMO simulation (through the bridge
/// to it): filled polygons as solid obstacles, unfilled ones and lines as walls
/// of their line width, and every parked or standing vehicle but the ego as
/// its footprint rectangle (from its front-bumper pose, length and width).
/// Obstacle ids are the SUMO ids. z is ignored. Repeated points are dropped
/// (dropRepeatedVertices: SUMO's closing point of a filled shape too; an
/// unfilled one that returns to its start keeps it), silently: the files were
/// counted by checkSumoInputs. A filled polygon of zero area (two distinct
/// points, or all on one line) is a wall along its points. Throws
/// SumoInputError naming the polygon for a shape with a non-finite
/// coordinate, fewer than 2 distinct points, or a filled one that crosses itself.
WorldSpec extractWorld(const SumoBridge& sumo, const WorldExtractionOptions& options);

}  // namespace hypark
