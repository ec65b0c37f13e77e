#pragma once

namespace hypark {

/// A vehicle pose as SUMO reports and takes it: the front-bumper centre in
/// network coordinates and the navigation angle in degrees (0 = north,
/// clockwise). Scenarios give goals this way and logs keep SUMO's view in it.
/// It lives here, below sumo/, because scenario types hold it; the
/// conversions to the planner's rear-axle pose are in sumo/sumo_pose.h.
struct SumoPose {
  double x{0.0};
  double y{0.0};
  double angle_deg{0.0};
};

}  // namespace hypark
