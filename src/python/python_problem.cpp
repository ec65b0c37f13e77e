#include "python/python_problem.h"

#include <pybind11/stl.h>

#include <set>

#include "io/input_error.h"
#include "io/problem_reader.h"
#include "python/python_numbers.h"

namespace py = pybind11;

namespace hypark::python {

namespace {

/// What a field of the request holds, for the one-line message of a value
/// that Python cannot turn into it.
[[noreturn]] void refuse(const std::string& source, const std::string& field, const std::string& what) {
  throw InputError(source + ": " + field + " " + what);
}

double number(const py::handle& v, const std::string& source, const std::string& field) {
  if (!isRealNumber(v))
    refuse(source, field, "must be a number, got " + std::string(py::str(py::type::of(v).attr("__name__"))));
  return py::float_(py::reinterpret_borrow<py::object>(v));
}

Pose2 pose(const py::object& v, const std::string& source, const std::string& field) {
  if (v.is_none() || !py::isinstance<py::sequence>(v) || py::isinstance<py::str>(v) || py::len(v) != 3)
    refuse(source, field, "must be a sequence (x, y, theta)");
  const py::sequence s = v.cast<py::sequence>();
  return {number(s[0], source, field + ".x"), number(s[1], source, field + ".y"),
          number(s[2], source, field + ".theta")};
}

std::vector<Point2> points(const py::handle& v, const std::string& source, const std::string& field) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
  } catch (const py::error_already_set&) {
  }
  if (!a) refuse(source, field, "must be an N x 2 array of numbers");
  if (a.size() == 0) return {};
  if (a.ndim() != 2 || a.shape(1) != 2) {
    std::string shape = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(a.shape(d));
    refuse(source, field, "must be an N x 2 array, got shape " + shape + (a.ndim() == 1 ? ",)" : ")"));
  }
  std::vector<Point2> out;
  out.reserve(static_cast<std::size_t>(a.shape(0)));
  const auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < r.shape(0); ++i) out.push_back({r(i, 0), r(i, 1)});
  return out;
}

/// Refuses keys of `d` not in `known`: a misspelt field must not be ignored.
void onlyKeys(const py::dict& d, const std::set<std::string>& known, const std::string& source,
              const std::string& field) {
  for (const auto& [k, v] : d) {
    const std::string key = py::str(k);
    if (!known.count(key)) {
      std::string names;
      for (const std::string& n : known) names += (names.empty() ? "" : ", ") + n;
      refuse(source, field, "has no field \"" + key + "\" (fields: " + names + ")");
    }
  }
}

ObstacleKind obstacleKind(const std::string& kind, const std::string& source, const std::string& field) {
  if (kind == "polygon") return ObstacleKind::Polygon;
  if (kind == "wall") return ObstacleKind::Wall;
  if (kind == "car") return ObstacleKind::Car;
  refuse(source, field, "\"" + kind + "\" is not one of polygon, wall, car");
}

std::string kindName(ObstacleKind k) {
  switch (k) {
    case ObstacleKind::Polygon:
      return "polygon";
    case ObstacleKind::Wall:
      return "wall";
    case ObstacleKind::Car:
      return "car";
  }
  return "polygon";
}

Obstacle obstacle(const py::handle& v, const std::string& source, const std::string& field) {
  Obstacle o;
  if (!py::isinstance<py::dict>(v)) {
    o.points = points(v, source, field);
    return o;
  }
  const py::dict d = v.cast<py::dict>();
  onlyKeys(d, {"points", "kind", "width_m", "id"}, source, field);
  if (!d.contains("points")) refuse(source, field, "has no \"points\"");
  o.points = points(d["points"], source, field + ".points");
  if (d.contains("kind")) o.kind = obstacleKind(py::str(d["kind"]), source, field + ".kind");
  if (d.contains("width_m")) o.width_m = number(d["width_m"], source, field + ".width_m");
  if (d.contains("id")) o.id = py::str(d["id"]);
  return o;
}

/// The car fields, in the order of CarModel.
const std::vector<std::pair<std::string, double CarModel::*>>& carFields() {
  static const std::vector<std::pair<std::string, double CarModel::*>> fields{
      {"wheelbase_m", &CarModel::wheelbase_m},
      {"front_overhang_m", &CarModel::front_overhang_m},
      {"rear_overhang_m", &CarModel::rear_overhang_m},
      {"width_m", &CarModel::width_m},
      {"max_steer_rad", &CarModel::max_steer_rad}};
  return fields;
}

CarModel car(const py::object& v, const std::string& source) {
  CarModel c;
  if (v.is_none()) return c;
  if (!py::isinstance<py::dict>(v)) refuse(source, "car", "must be a dict of car fields or None");
  const py::dict d = v.cast<py::dict>();
  std::set<std::string> known;
  for (const auto& [name, member] : carFields()) known.insert(name);
  onlyKeys(d, known, source, "car");
  for (const auto& [name, member] : carFields())
    if (d.contains(name)) c.*member = number(d[name.c_str()], source, "car." + name);
  return c;
}

Bounds bounds(const py::object& v, const std::string& source) {
  if (!py::isinstance<py::sequence>(v) || py::isinstance<py::str>(v) || py::len(v) != 4)
    refuse(source, "bounds", "must be (min_x, min_y, max_x, max_y) or None");
  const py::sequence s = v.cast<py::sequence>();
  return {number(s[0], source, "bounds.min_x"), number(s[1], source, "bounds.min_y"),
          number(s[2], source, "bounds.max_x"), number(s[3], source, "bounds.max_y")};
}

LaneStrip liveLane(const py::handle& v, const std::string& source, const std::string& field) {
  if (!py::isinstance<py::dict>(v)) refuse(source, field, "must be a dict {\"centreline\", \"half_width_m\", \"id\"}");
  const py::dict d = v.cast<py::dict>();
  onlyKeys(d, {"centreline", "half_width_m", "id"}, source, field);
  LaneStrip lane;
  if (d.contains("centreline")) lane.centreline = points(d["centreline"], source, field + ".centreline");
  if (d.contains("half_width_m")) lane.half_width_m = number(d["half_width_m"], source, field + ".half_width_m");
  if (d.contains("id")) lane.id = py::str(d["id"]);
  return lane;
}

py::sequence sequence(const py::object& v, const std::string& source, const std::string& field) {
  if (!py::isinstance<py::sequence>(v) || py::isinstance<py::str>(v)) refuse(source, field, "must be a list");
  return v.cast<py::sequence>();
}

}  // namespace

PythonProblem problemFromPython(const py::object& start, const py::object& goal, const py::object& obstacles,
                                const py::object& bounds_value, const py::object& car_value, const std::string& name,
                                const py::object& live_lanes) {
  const std::string& source = name;
  PlanProblem p;
  p.name = name;
  p.car = car(car_value, source);
  p.start = pose(start, source, "start");
  p.goal = pose(goal, source, "goal");
  const py::sequence obs = sequence(obstacles, source, "obstacles");
  for (std::size_t i = 0; i < obs.size(); ++i)
    p.world.obstacles.push_back(obstacle(obs[i], source, "obstacles[" + std::to_string(i) + "]"));
  const py::sequence lanes = sequence(live_lanes, source, "live_lanes");
  for (std::size_t i = 0; i < lanes.size(); ++i)
    p.live_lanes.push_back(liveLane(lanes[i], source, "live_lanes[" + std::to_string(i) + "]"));
  if (!bounds_value.is_none()) p.world.bounds = bounds(bounds_value, source);
  DroppedVertices dropped;
  PythonProblem out;
  out.problem = completedProblem(std::move(p), !bounds_value.is_none(), source, &dropped);
  out.note = droppedVerticesNote(source, dropped);
  return out;
}

py::dict carToPython(const CarModel& c) {
  py::dict d;
  for (const auto& [name, member] : carFields()) d[name.c_str()] = c.*member;
  return d;
}

py::array_t<double> pointsToPython(const std::vector<Point2>& pts) {
  py::array_t<double> a({static_cast<py::ssize_t>(pts.size()), py::ssize_t{2}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    w(i, 0) = pts[i].x;
    w(i, 1) = pts[i].y;
  }
  return a;
}

py::list obstaclesToPython(const std::vector<Obstacle>& obstacles) {
  py::list out;
  for (const Obstacle& o : obstacles) {
    py::dict d;
    d["kind"] = kindName(o.kind);
    d["id"] = o.id;
    d["points"] = pointsToPython(o.points);
    d["width_m"] = o.width_m;
    out.append(d);
  }
  return out;
}

}  // namespace hypark::python
