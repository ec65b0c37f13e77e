#pragma once

#include <string>
#include <vector>

#include "core/car_model.h"
#include "scenario/scenario_spec.h"
#include "sumo/parking_area_xml.h"
#include "sumo/sumo_pose.h"

namespace hypark {

class SumoBridge;

/// A scenario goal as a pose: where SUMO will report the ego (front bumper)
/// and what the planner aims for (rear axle).
struct ResolvedGoal {
  SumoPose front;
  Pose2 rear_axle;
  std::string description;  ///< e.g. "north_row:3", "lane exit_0 at 20 m"
};

/// The lane's centreline and width from the running simulation. Throws
/// SumoInputError for a lane the network does not have.
LaneGeometry laneGeometry(const SumoBridge& sumo, const std::string& lane_id);

/// Checks a park-in goal against the additional files before SUMO starts:
/// throws SumoInputError for an unknown parking area (listing the known
/// ones) or a space index it does not have.
const ParkingAreaXml& findParkingLot(const ParkInGoal& goal, const std::vector<ParkingAreaXml>& areas);

/// The goal pose (a simulation must be running for the lane geometry): a
/// park-in lot by SUMO's lot rule, a goal pose as given, an exit lane
/// position with the lane's heading. Throws SumoInputError for an unknown
/// parking area, space or lane, an exit position beyond the lane, or a goal
/// pose more than 200 m outside the network, its polygons and parking spaces.
ResolvedGoal resolveGoal(const SumoBridge& sumo, const ScenarioGoal& goal, const std::vector<ParkingAreaXml>& areas,
                         const CarModel& car);

}  // namespace hypark
