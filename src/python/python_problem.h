#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "plan/plan_problem.h"

namespace hypark::python {

/// A plan request as the Python module holds it: the problem and the note of
/// what its reader cleaned ("" when nothing: droppedVerticesNote).
struct PythonProblem {
  PlanProblem problem;
  std::string note;
};

/// The request of `hypark.Problem(start, goal, obstacles, bounds, car, name,
/// live_lanes)`: poses are (x, y, theta) sequences; an obstacle is an N x 2
/// array-like of points (a polygon) or a dict {"points", "kind": "polygon" |
/// "wall" | "car", "width_m", "id"}; bounds (min_x, min_y, max_x, max_y) or
/// None for the default; car a dict of CarModel fields (wheelbase_m, ...) or
/// None for the TPCAP car; a live lane a dict {"centreline", "half_width_m",
/// "id"}. Completed and validated as a plan-request file is
/// (completedProblem), so the same values are refused with the same message,
/// "NAME: ..." instead of "FILE: ...". Shapes and types Python gets wrong
/// (a 3-column array, a string for a number) raise InputError naming the field.
PythonProblem problemFromPython(const pybind11::object& start, const pybind11::object& goal,
                                const pybind11::object& obstacles, const pybind11::object& bounds,
                                const pybind11::object& car, const std::string& name,
                                const pybind11::object& live_lanes);

/// The car as a dict of its fields (what Problem(car=...) takes).
pybind11::dict carToPython(const CarModel& car);
/// The obstacles as dicts {"kind", "id", "points" (N x 2 array), "width_m"}.
pybind11::list obstaclesToPython(const std::vector<Obstacle>& obstacles);
/// Points as an N x 2 array of doubles.
pybind11::array_t<double> pointsToPython(const std::vector<Point2>& points);

}  // namespace hypark::python
