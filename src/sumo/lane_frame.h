#pragma once

#include <map>
#include <optional>
#include <string>

#include "collision/moving_vehicle.h"
#include "scenario/sumo_pose.h"
#include "sumo/parking_area_xml.h"

namespace hypark {

class SumoBridge;

/// The lane SUMO maps a vehicle to, around where it is: SUMO's drivers see
/// only the part of the ego on that lane, as a stretch of it.
struct LaneFrame {
  Point2 origin;
  double theta{0.0};
  double half_width_m{1.6};
  /// How far along its lane the origin is, from the lane's start.
  double origin_pos_m{0.0};

  /// Distance along the lane from the origin.
  double along(const Point2& p) const;
  /// Distance across the lane, left positive.
  double across(const Point2& p) const;

  /// The rear-most point, along the lane, of the part of `f` on the lane
  /// strip (the footprint clipped to |across| <= half width); infinity when
  /// none of it is on the lane.
  double rearMost(const Footprint& f) const;
};

/// The lane frames of the running simulation, with each lane's geometry
/// read from SUMO once.
class LaneFrames {
 public:
  /// The frame of the lane SUMO maps `front` to, at that point; none when it is off every lane.
  std::optional<LaneFrame> at(const SumoBridge& sumo, const SumoPose& front);

 private:
  std::map<std::string, LaneGeometry> lanes_;
};

}  // namespace hypark
