#include "sumo/parking_area_xml.h"

#include <cmath>
#include <cstdlib>
#include <pugixml.hpp>

#include "sumo/xml_attributes.h"

namespace hypark {

double xmlNumber(const pugi::xml_node& node, const char* attr, double fallback, const std::string& file) {
  const pugi::xml_attribute a = node.attribute(attr);
  if (!a) return fallback;  // NaN fallbacks stay NaN: "not given"
  const char* text = a.value();
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v))
    throw SumoInputError(file + ": <" + node.name() + " id=\"" + node.attribute("id").value() + "\"> attribute " +
                         attr + "=\"" + text + "\" is not a finite number");
  return v;
}

std::vector<ParkingAreaXml> readParkingAreas(const std::string& file) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_file(file.c_str());
  if (!parsed)
    throw SumoInputError(file + ": cannot read additional file: " + parsed.description() + " (at byte " +
                         std::to_string(parsed.offset) + ")");
  std::vector<ParkingAreaXml> out;
  for (const pugi::xml_node pa : doc.child("additional").children("parkingArea")) {
    ParkingAreaXml a;
    a.id = pa.attribute("id").value();
    a.lane = pa.attribute("lane").value();
    if (a.id.empty()) throw SumoInputError(file + ": a <parkingArea> has no id");
    if (a.lane.empty()) throw SumoInputError(file + ": <parkingArea id=\"" + a.id + "\"> has no lane");
    a.start_pos_m = xmlNumber(pa, "startPos", 0.0, file);
    a.end_pos_m = xmlNumber(pa, "endPos", std::numeric_limits<double>::quiet_NaN(), file);
    const double capacity = xmlNumber(pa, "roadsideCapacity", 0.0, file);
    if (capacity < 0 || capacity != std::floor(capacity))
      throw SumoInputError(file + ": <parkingArea id=\"" + a.id + "\"> roadsideCapacity must be a whole number >= 0");
    a.roadside_capacity = static_cast<int>(capacity);
    a.width_m = xmlNumber(pa, "width", 3.2, file);
    for (const pugi::xml_node sp : pa.children("space"))
      a.spaces.push_back({xmlNumber(sp, "x", 0.0, file), xmlNumber(sp, "y", 0.0, file),
                          xmlNumber(sp, "angle", 0.0, file), xmlNumber(sp, "width", a.width_m, file),
                          xmlNumber(sp, "length", 5.0, file)});
    out.push_back(std::move(a));
  }
  return out;
}

double LaneGeometry::length() const {
  double sum = 0.0;
  for (std::size_t i = 1; i < shape.size(); ++i)
    sum += std::hypot(shape[i].x - shape[i - 1].x, shape[i].y - shape[i - 1].y);
  return sum;
}

LanePoint LaneGeometry::at(double pos_m) const {
  if (shape.empty()) return {};
  // Walk the centreline to `pos_m`; beyond the end, stay on the last piece.
  double walked = 0.0;
  for (std::size_t i = 1; i < shape.size(); ++i) {
    const Point2& a = shape[i - 1];
    const Point2& b = shape[i];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (walked + len >= pos_m || i + 1 == shape.size()) {
      const double t = len > 0 ? (pos_m - walked) / len : 0.0;
      return {{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}, std::atan2(b.y - a.y, b.x - a.x)};
    }
    walked += len;
  }
  return {shape.front(), 0.0};
}

SumoPose parkedFrontPose(const ParkingAreaXml& area, int index, const LaneGeometry& lane) {
  if (index < 0 || index >= area.lotCount())
    throw std::out_of_range("parking area '" + area.id + "' has no lot " + std::to_string(index) + " (it has " +
                            std::to_string(area.lotCount()) + ")");
  if (index >= area.roadside_capacity) {
    const ParkingSpaceXml& s = area.spaces[static_cast<std::size_t>(index - area.roadside_capacity)];
    double nav = std::fmod(180.0 - s.angle_deg, 360.0);
    if (nav < 0) nav += 360.0;
    return {s.x, s.y, nav};
  }
  if (lane.shape.size() < 2) throw std::out_of_range("lane of parking area '" + area.id + "' has no shape");
  const double end = std::isnan(area.end_pos_m) ? lane.length()
                     : area.end_pos_m < 0       ? lane.length() + area.end_pos_m
                                                : area.end_pos_m;
  const double pos = area.start_pos_m + (index + 1) * (end - area.start_pos_m) / area.roadside_capacity;
  const LanePoint at = lane.at(pos);
  const double right = 0.5 * lane.width_m + 0.5 * area.width_m;
  return {at.point.x + right * std::sin(at.theta), at.point.y - right * std::cos(at.theta),
          navigationFromMathHeading(at.theta)};
}

}  // namespace hypark
