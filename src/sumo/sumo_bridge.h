#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/pose2.h"
#include "scenario/sumo_pose.h"
#include "sumo/sumo_session.h"

namespace hypark {

/// A libsumo call SUMO refused (libsumo's TraCIException), with libsumo's
/// message: an unknown vehicle, a command it cannot carry out.
class SumoCallError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One collision SUMO reported in the last step.
struct SumoCollision {
  std::string collider;
  std::string victim;
};

/// Where a point lies on the network, as SUMO maps it (convertRoad).
struct SumoRoadPosition {
  std::string edge_id;  ///< "" when the point is on no edge
  double pos_m{0.0};
  int lane_index{-1};
};

/// One link of a lane to the lane after a junction (Lane::getLinks).
struct SumoLaneLink {
  std::string to_lane;   ///< the lane reached (approachedLane)
  std::string internal;  ///< the internal lane across the junction on the way, "" for none (approachedInternal)
};

/// A stop ahead of a vehicle (getStops), as hypark needs it.
struct SumoStop {
  std::string lane;
  double end_pos_m{0.0};
  std::string parking_area;  ///< its stoppingPlaceID when that is a parkingArea, "" otherwise
  bool parking{false};       ///< off the lane (stop flag PARKING)
  double duration_s{-1.0};   ///< < 0: none given
  double until_s{-1.0};      ///< < 0: none given
};

/// The bridge to libsumo: the simulation of this process (started by the
/// constructor, closed by the destructor, see SumoSession) and every query
/// and command hypark makes of it, with libsumo's names and plain types
/// (points without z, SumoPose for a vehicle's front bumper and navigation
/// angle). A call SUMO refuses throws SumoCallError.
///
/// libsumo is included by sumo_bridge.cpp, sumo_session.cpp (the start and
/// close with SUMO's stderr captured) and sumo_version.cpp (the version
/// without a simulation) only: everything else in sumo/ goes through here.
class SumoBridge {
 public:
  /// Starts SUMO with `args` (what follows `sumo` on a command line); see SumoSession.
  explicit SumoBridge(const std::vector<std::string>& args, bool gui = false);

  /// The simulation itself: stepping, time, step length.
  SumoSession& session() { return session_; }
  void step() { session_.step(); }
  double time_s() const { return session_.time_s(); }
  double stepLength_s() const { return session_.stepLength_s(); }

  // ---- Simulation ----
  /// SUMO's end time (sumocfg <end> or --end), < 0 for none.
  double endTime_s() const;
  std::vector<Point2> netBoundary() const;
  std::vector<SumoCollision> collisions() const;
  std::vector<std::string> arrivedIDs() const;
  /// Vehicles in the simulation plus those still to depart (getMinExpectedNumber).
  int expectedVehicles() const;
  SumoRoadPosition convertRoad(const Point2& p) const;

  // ---- Vehicle: queries ----
  std::vector<std::string> vehicleIDs() const;
  /// Whether `id` is in the simulation now (getIDList holds it).
  bool hasVehicle(const std::string& id) const;
  int stopState(const std::string& id) const;
  /// In the simulation and standing at a parking stop (stop state bit 2).
  bool isParked(const std::string& id) const;
  /// Front-bumper centre and navigation angle (getPosition, getAngle).
  SumoPose pose(const std::string& id) const;
  double speed(const std::string& id) const;
  double accel(const std::string& id) const;
  double decel(const std::string& id) const;
  double allowedSpeed(const std::string& id) const;
  double length(const std::string& id) const;
  double width(const std::string& id) const;
  double minGap(const std::string& id) const;
  /// The vehicle ahead within `distance_m` and the gap to it (without minGap); ("", -1) for none.
  std::pair<std::string, double> leader(const std::string& id, double distance_m) const;
  std::vector<std::string> route(const std::string& id) const;
  int routeIndex(const std::string& id) const;
  std::string roadID(const std::string& id) const;
  std::string laneID(const std::string& id) const;
  double lanePosition(const std::string& id) const;
  /// The lanes it will drive on from its lane without changing lanes, as
  /// SUMO's route choice sees them (getBestLanes: the continuation of its
  /// current lane, internal junction lanes left out); empty when unknown.
  std::vector<std::string> laneContinuation(const std::string& id) const;
  /// The stops still ahead of it, the next first.
  std::vector<SumoStop> stops(const std::string& id) const;
  /// How far it has to drive along its route to `pos_m` on `edge_id`; < 0 when not on its route ahead.
  double drivingDistance(const std::string& id, const std::string& edge_id, double pos_m) const;
  /// Time lost so far against driving at its desired speed (getTimeLoss).
  double timeLoss(const std::string& id) const;
  std::string vehicleTypeID(const std::string& id) const;
  /// The factor SUMO chose for this vehicle (its desired speeds are its vType's times it).
  double speedFactor(const std::string& id) const;

  // ---- Vehicle: commands ----
  void resume(const std::string& id);
  void setLength(const std::string& id, double length_m);
  void setSpeedMode(const std::string& id, int mode);
  /// moveToXY(id, "", -1, x, y, angle, keepRoute 2): exactly there at the next step, on or off any lane.
  void moveToXY(const std::string& id, const SumoPose& front);
  /// |v|, or -1 to give the speed back to SUMO's driver.
  void setSpeed(const std::string& id, double speed_mps);
  void setRoute(const std::string& id, const std::vector<std::string>& edges);
  /// Takes it out of the simulation (Vehicle::remove).
  void removeVehicle(const std::string& id);
  /// Puts a vehicle (back) in: a route `route_id` of `edges` (added when new)
  /// and the vehicle on it, departing now (Vehicle::add); a moveToXY in the
  /// same step places it where it is to be at the next step.
  void addVehicle(const std::string& id, const std::string& route_id, const std::vector<std::string>& edges,
                  const std::string& type_id);
  /// Deletes its next stop (replaceStop with no edge): it drives past.
  void removeNextStop(const std::string& id);

  // ---- VehicleType ----
  double vTypeLength(const std::string& type_id) const;
  double vTypeWidth(const std::string& type_id) const;
  /// maxSpeed (SUMO's default 55.56 m/s when the vType gives none).
  double vTypeMaxSpeed(const std::string& type_id) const;
  /// A `<param>` value, "" when the key is not set.
  std::string vTypeParameter(const std::string& type_id, const std::string& key) const;

  // ---- Lane ----
  std::vector<std::string> laneIDs() const;
  std::vector<Point2> laneShape(const std::string& lane_id) const;
  double laneWidth(const std::string& lane_id) const;
  double laneLength(const std::string& lane_id) const;
  /// The vehicle classes allowed on the lane (SUMO's names, e.g. "passenger"); empty when every class is.
  std::vector<std::string> laneAllowed(const std::string& lane_id) const;
  std::vector<SumoLaneLink> laneLinks(const std::string& lane_id) const;

  // ---- Polygon ----
  std::vector<std::string> polygonIDs() const;
  std::string polygonType(const std::string& id) const;
  bool polygonFilled(const std::string& id) const;
  std::vector<Point2> polygonShape(const std::string& id) const;
  double polygonLineWidth(const std::string& id) const;

 private:
  SumoSession session_;
};

}  // namespace hypark
