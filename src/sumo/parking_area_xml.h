#pragma once

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/pose2.h"
#include "sumo/sumo_pose.h"

namespace hypark {

/// A broken SUMO input file; the message names the file and the element or attribute.
class SumoInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One `<space>` of a `<parkingArea>` (SUMO additional file), as written.
struct ParkingSpaceXml {
  double x{0.0};
  double y{0.0};
  double angle_deg{0.0};
  double width_m{0.0};
  double length_m{0.0};
};

/// A `<parkingArea>` as written in a SUMO additional file. The libsumo
/// ParkingArea API of SUMO 1.15 gives neither the capacity nor the space
/// geometry, so hypark reads them here.
struct ParkingAreaXml {
  std::string id;
  std::string lane;
  double start_pos_m{0.0};
  double end_pos_m{std::numeric_limits<double>::quiet_NaN()};  ///< NaN: the lane's end; negative: from the end
  int roadside_capacity{0};
  double width_m{3.2};  ///< SUMO's default lot width
  std::vector<ParkingSpaceXml> spaces;

  /// Lots in SUMO's order: the roadside lots, then the `<space>`s.
  int lotCount() const { return roadside_capacity + static_cast<int>(spaces.size()); }
};

/// Every `<parkingArea>` of an additional file. Throws SumoInputError naming
/// the file and the element for an unreadable file, a missing id or lane, or
/// a number that does not parse or is not finite.
std::vector<ParkingAreaXml> readParkingAreas(const std::string& additional_file);

/// A point on a lane's centreline and the lane's math heading there.
struct LanePoint {
  Point2 point;
  double theta{0.0};
};

/// The centreline of a lane and its width (from libsumo's Lane API or the net file).
struct LaneGeometry {
  std::vector<Point2> shape;
  double width_m{3.2};
  double length() const;
  /// The centreline `pos_m` metres from the lane's start (SUMO's lane
  /// position), on the piece that holds it; beyond the end, extrapolated
  /// along the last piece.
  LanePoint at(double pos_m) const;
};

/// Where SUMO puts the front bumper of a car parked in lot `index` of
/// `area` (verified on SUMO 1.15, see ../shared/DESIGN.md): a `<space>`
/// puts it at (x, y) with navigation heading 180° − angle; roadside lot i at
/// lane position start + (i + 1)·(end − start)/capacity, offset to the right
/// of the lane by half the lane width plus half the area's width, heading
/// along the lane. Throws std::out_of_range for a lot that does not exist.
SumoPose parkedFrontPose(const ParkingAreaXml& area, int index, const LaneGeometry& lane);

}  // namespace hypark
