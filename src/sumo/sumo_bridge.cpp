#include "sumo/sumo_bridge.h"

#include <libsumo/libsumo.h>

#include <algorithm>

namespace hypark {

namespace {

// Runs one libsumo call; its TraCIException becomes a SumoCallError with the same message.
template <typename F>
auto call(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const libsumo::TraCIException& e) {
    throw SumoCallError(e.what());
  }
}

std::vector<Point2> planar(const libsumo::TraCIPositionVector& shape) {
  std::vector<Point2> pts;
  for (const libsumo::TraCIPosition& p : shape.value) pts.push_back({p.x, p.y});
  return pts;
}

}  // namespace

SumoBridge::SumoBridge(const std::vector<std::string>& args, bool gui) : session_(args, gui) {}

double SumoBridge::endTime_s() const {
  return call([] { return libsumo::Simulation::getEndTime(); });
}
std::vector<Point2> SumoBridge::netBoundary() const {
  return call([] { return planar(libsumo::Simulation::getNetBoundary()); });
}
std::vector<SumoCollision> SumoBridge::collisions() const {
  return call([] {
    std::vector<SumoCollision> out;
    for (const libsumo::TraCICollision& c : libsumo::Simulation::getCollisions()) out.push_back({c.collider, c.victim});
    return out;
  });
}
std::vector<std::string> SumoBridge::arrivedIDs() const {
  return call([] { return libsumo::Simulation::getArrivedIDList(); });
}
SumoRoadPosition SumoBridge::convertRoad(const Point2& p) const {
  return call([&] {
    const libsumo::TraCIRoadPosition road = libsumo::Simulation::convertRoad(p.x, p.y);
    return SumoRoadPosition{road.edgeID, road.pos, road.laneIndex};
  });
}

std::vector<std::string> SumoBridge::vehicleIDs() const {
  return call([] { return libsumo::Vehicle::getIDList(); });
}
int SumoBridge::expectedVehicles() const {
  return call([] { return libsumo::Simulation::getMinExpectedNumber(); });
}
bool SumoBridge::hasVehicle(const std::string& id) const {
  const std::vector<std::string> ids = vehicleIDs();
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}
int SumoBridge::stopState(const std::string& id) const {
  return call([&] { return libsumo::Vehicle::getStopState(id); });
}
bool SumoBridge::isParked(const std::string& id) const { return hasVehicle(id) && (stopState(id) & 2) != 0; }
SumoPose SumoBridge::pose(const std::string& id) const {
  return call([&] {
    const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition(id);
    return SumoPose{p.x, p.y, libsumo::Vehicle::getAngle(id)};
  });
}
double SumoBridge::speed(const std::string& id) const {
  return call([&] { return libsumo::Vehicle::getSpeed(id); });
}
double SumoBridge::accel(const std::string& id) const {
  return call([&] { return libsumo::Vehicle::getAccel(id); });
}
double SumoBridge::decel(const std::string& id) const {
  return call([&] { return libsumo::Vehicle::getDecel(id); });
}
double SumoBridge::allowedSpeed(const std::string& id) const {
  return call([&] { return libsumo::Vehicle::getAllowedSpeed(id); });
}
double SumoBridge::length(const std::string& id) const {
  return call([&] { return libsumo::Vehicle::getLength(id); });
}
double SumoBridge::width(const std::string& id) const {
  return call([&] { return libsumo::Vehicle::getWidth(id); });
}
double SumoBridge::minGap(const std::string& id) const {
  return call([&] { return libsumo::Vehicle::getMinGap(id); });
}
std::pair<std::string, double> SumoBridge::leader(const std::string& id, double distance_m) const {
  return call([&] { return libsumo::Vehicle::getLeader(id, distance_m); });
}
std::vector<std::string> SumoBridge::laneContinuation(const std::string& id) const {
  return call([&] {
    const std::string lane = libsumo::Vehicle::getLaneID(id);
    for (const libsumo::TraCIBestLanesData& b : libsumo::Vehicle::getBestLanes(id))
      if (b.laneID == lane) return b.continuationLanes;
    return std::vector<std::string>{};
  });
}
double SumoBridge::timeLoss(const std::string& id) const {
  return call([&] { return libsumo::Vehicle::getTimeLoss(id); });
}
std::vector<std::string> SumoBridge::route(const std::string& id) const {
  return call([&] { return libsumo::Vehicle::getRoute(id); });
}
int SumoBridge::routeIndex(const std::string& id) const {
  return call([&] { return libsumo::Vehicle::getRouteIndex(id); });
}
std::string SumoBridge::roadID(const std::string& id) const {
  return call([&] { return libsumo::Vehicle::getRoadID(id); });
}
std::string SumoBridge::laneID(const std::string& id) const {
  return call([&] { return libsumo::Vehicle::getLaneID(id); });
}
double SumoBridge::lanePosition(const std::string& id) const {
  return call([&] { return libsumo::Vehicle::getLanePosition(id); });
}
std::string SumoBridge::vehicleTypeID(const std::string& id) const {
  return call([&] { return libsumo::Vehicle::getTypeID(id); });
}
double SumoBridge::speedFactor(const std::string& id) const {
  return call([&] { return libsumo::Vehicle::getSpeedFactor(id); });
}

void SumoBridge::resume(const std::string& id) {
  call([&] { libsumo::Vehicle::resume(id); });
}
void SumoBridge::setLength(const std::string& id, double length_m) {
  call([&] { libsumo::Vehicle::setLength(id, length_m); });
}
void SumoBridge::setSpeedMode(const std::string& id, int mode) {
  call([&] { libsumo::Vehicle::setSpeedMode(id, mode); });
}
void SumoBridge::moveToXY(const std::string& id, const SumoPose& front) {
  call([&] { libsumo::Vehicle::moveToXY(id, "", -1, front.x, front.y, front.angle_deg, 2); });
}
void SumoBridge::setSpeed(const std::string& id, double speed_mps) {
  call([&] { libsumo::Vehicle::setSpeed(id, speed_mps); });
}
void SumoBridge::setRoute(const std::string& id, const std::vector<std::string>& edges) {
  call([&] { libsumo::Vehicle::setRoute(id, edges); });
}
void SumoBridge::removeVehicle(const std::string& id) {
  call([&] { libsumo::Vehicle::remove(id); });
}
void SumoBridge::addVehicle(const std::string& id, const std::string& route_id, const std::vector<std::string>& edges,
                            const std::string& type_id) {
  call([&] {
    libsumo::Route::add(route_id, edges);
    libsumo::Vehicle::add(id, route_id, type_id, "now");
  });
}
void SumoBridge::removeNextStop(const std::string& id) {
  call([&] { libsumo::Vehicle::replaceStop(id, 0, ""); });
}
std::vector<SumoStop> SumoBridge::stops(const std::string& id) const {
  return call([&] {
    std::vector<SumoStop> out;
    for (const libsumo::TraCINextStopData& d : libsumo::Vehicle::getStops(id)) {
      SumoStop s;
      s.lane = d.lane;
      s.end_pos_m = d.endPos;
      s.parking = (d.stopFlags & libsumo::STOP_PARKING) != 0;
      if ((d.stopFlags & libsumo::STOP_PARKING_AREA) != 0) s.parking_area = d.stoppingPlaceID;
      s.duration_s = d.duration == libsumo::INVALID_DOUBLE_VALUE ? -1.0 : d.duration;
      s.until_s = d.until == libsumo::INVALID_DOUBLE_VALUE ? -1.0 : d.until;
      out.push_back(s);
    }
    return out;
  });
}
double SumoBridge::drivingDistance(const std::string& id, const std::string& edge_id, double pos_m) const {
  return call([&] {
    const double d = libsumo::Vehicle::getDrivingDistance(id, edge_id, pos_m);
    return d == libsumo::INVALID_DOUBLE_VALUE ? -1.0 : d;
  });
}

double SumoBridge::vTypeLength(const std::string& type_id) const {
  return call([&] { return libsumo::VehicleType::getLength(type_id); });
}
double SumoBridge::vTypeWidth(const std::string& type_id) const {
  return call([&] { return libsumo::VehicleType::getWidth(type_id); });
}
double SumoBridge::vTypeMaxSpeed(const std::string& type_id) const {
  return call([&] { return libsumo::VehicleType::getMaxSpeed(type_id); });
}
std::string SumoBridge::vTypeParameter(const std::string& type_id, const std::string& key) const {
  return call([&] { return libsumo::VehicleType::getParameter(type_id, key); });
}

std::vector<std::string> SumoBridge::laneIDs() const {
  return call([] { return libsumo::Lane::getIDList(); });
}
std::vector<Point2> SumoBridge::laneShape(const std::string& lane_id) const {
  return call([&] { return planar(libsumo::Lane::getShape(lane_id)); });
}
double SumoBridge::laneWidth(const std::string& lane_id) const {
  return call([&] { return libsumo::Lane::getWidth(lane_id); });
}
double SumoBridge::laneLength(const std::string& lane_id) const {
  return call([&] { return libsumo::Lane::getLength(lane_id); });
}
std::vector<std::string> SumoBridge::laneAllowed(const std::string& lane_id) const {
  return call([&] { return libsumo::Lane::getAllowed(lane_id); });
}
std::vector<SumoLaneLink> SumoBridge::laneLinks(const std::string& lane_id) const {
  return call([&] {
    std::vector<SumoLaneLink> out;
    for (const libsumo::TraCIConnection& c : libsumo::Lane::getLinks(lane_id))
      out.push_back({c.approachedLane, c.approachedInternal});
    return out;
  });
}

std::vector<std::string> SumoBridge::polygonIDs() const {
  return call([] { return libsumo::Polygon::getIDList(); });
}
std::string SumoBridge::polygonType(const std::string& id) const {
  return call([&] { return libsumo::Polygon::getType(id); });
}
bool SumoBridge::polygonFilled(const std::string& id) const {
  return call([&] { return libsumo::Polygon::getFilled(id); });
}
std::vector<Point2> SumoBridge::polygonShape(const std::string& id) const {
  return call([&] { return planar(libsumo::Polygon::getShape(id)); });
}
double SumoBridge::polygonLineWidth(const std::string& id) const {
  return call([&] { return libsumo::Polygon::getLineWidth(id); });
}

}  // namespace hypark
