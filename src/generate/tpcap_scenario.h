#pragma once

#include <string>

#include "plan/plan_problem.h"

namespace hypark {

/// Names used in the SUMO scenario written by writeTpcapScenario.
inline constexpr const char* kTpcapEdgeId = "start_road";            ///< the one edge (lane "start_road_0")
inline constexpr const char* kTpcapEgoId = "ego";                    ///< the ego vehicle
inline constexpr const char* kTpcapEgoTypeId = "ego_car";            ///< its vType
inline constexpr const char* kTpcapObstacleType = "tpcap_obstacle";  ///< type of the obstacle polygons
/// Length of the road before and after the start's front bumper, m.
inline constexpr double kTpcapRoadHalfLength_m = 50.0;

/// What writeTpcapScenario wrote.
struct TpcapScenarioFiles {
  std::string dir;            ///< the output folder
  std::string scenario_file;  ///< DIR/scenario.pbtxt (the input of `hypark run DIR`)
  std::string sumocfg_file;   ///< DIR/tpcap.sumocfg
  std::string net_file;       ///< DIR/tpcap.net.xml
  std::string lane_id;        ///< the ego's lane ("start_road_0")
  double depart_pos_m{0.0};   ///< the ego's departPos: lane position of the start's front bumper
};

/// Turns a TPCAP problem (readTpcapFile) into a SUMO scenario folder that
/// `hypark run DIR` runs, creating `out_dir` if needed and overwriting the
/// files it writes there:
/// - tpcap.nod.xml, tpcap.edg.xml, tpcap.net.xml (netconvert): one straight
///   one-lane edge through the start's front bumper along the start heading,
///   kTpcapRoadHalfLength_m before and after it, lane centre = edge line,
///   5 m/s; coordinates as in the TPCAP case (no offset);
/// - tpcap.add.xml: each obstacle as a filled <poly> "obstacle_N" of type
///   kTpcapObstacleType (walls: unfilled with their lineWidth);
/// - tpcap.rou.xml: vType "ego_car" with the car's length and width and params
///   hypark.wheelbase / frontOverhang / rearOverhang (m) / maxSteerAngle (deg);
///   vehicle "ego" departing at 0 s, standing, with its rear axle at the start;
/// - tpcap.sumocfg: 0.1 s steps, end 300 s, no step log;
/// - scenario.pbtxt: name "tpcap_NAME", the goal's front bumper as goal_pose
///   (SUMO convention), the problem's bounds as boundary, seed 1.
/// Throws InputError for a problem with non-finite values or a bad car, and
/// std::runtime_error (one line, naming the folder, file or tool) when the
/// folder cannot be created, a file cannot be written, or netconvert fails.
TpcapScenarioFiles writeTpcapScenario(const PlanProblem& problem, const std::string& out_dir);

}  // namespace hypark
