// The Python module of hypark (imported as hypark._hypark; tools/hypark/
// wraps it): plan a request from a TPCAP file, a plan-request file, a
// built-in example or Python values, through the readers, the settings and
// the planner `hypark plan` uses, and get the plan back as Python values.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <future>
#include <string>

#include "core/version.h"
#include "io/input_error.h"
#include "io/plan_report.h"
#include "io/problem_reader.h"
#include "io/tpcap_reader.h"
#include "plan/maneuver_planner.h"
#include "plan/trajectory.h"
#include "problems/example_problems.h"
#include "python/python_problem.h"
#include "python/python_settings.h"

namespace py = pybind11;

namespace hypark::python {

namespace {

/// A planned request: what was asked, with which configuration, and the result.
struct PythonPlan {
  PlanProblem problem;
  HybridConfig config;
  PlanResult result;
};

PythonProblem readTpcap(const std::string& path) {
  DroppedVertices dropped;
  PythonProblem p{readTpcapFile(path, &dropped), ""};
  p.note = droppedVerticesNote(path, dropped);
  return p;
}

PythonProblem readRequest(const std::string& path) {
  DroppedVertices dropped;
  PythonProblem p{readProblemFile(path, &dropped), ""};
  p.note = droppedVerticesNote(path, dropped);
  return p;
}

PythonProblem example(const std::string& name) {
  try {
    return {exampleProblem(name), ""};
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

py::tuple poseTuple(const Pose2& p) { return py::make_tuple(p.x, p.y, p.theta); }

/// planManeuver with the GIL released, in a worker thread, so that Ctrl-C
/// reaches Python: it cancels the query (planManeuver's cancel flag) and
/// raises KeyboardInterrupt once the planner has stopped.
PlanResult planInterruptibly(const PlanProblem& problem, const HybridConfig& config) {
  std::atomic<bool> cancel{false};
  std::future<PlanResult> running;
  {
    py::gil_scoped_release release;
    running = std::async(std::launch::async, [&] { return planManeuver(problem, config, &cancel); });
  }
  while (true) {
    {
      py::gil_scoped_release release;
      if (running.wait_for(std::chrono::milliseconds(50)) == std::future_status::ready) break;
    }
    if (PyErr_CheckSignals() != 0) {
      cancel = true;
      {
        py::gil_scoped_release release;
        running.wait();
      }
      throw py::error_already_set();
    }
  }
  try {
    return running.get();
  } catch (const std::invalid_argument& e) {
    // As `hypark plan` reports it: a broken input the readers let through.
    throw InputError(problem.name + ": " + e.what());
  }
}

PythonPlan plan(const PythonProblem& request, const py::object& seed, const py::kwargs& settings) {
  PythonPlan out;
  // The order of `hypark plan`: the settings are judged before the problem is planned.
  try {
    out.config = hybridConfigFrom(plannerSettingsFromPython(settings), seedFromPython(seed));
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  out.problem = request.problem;
  out.result = planInterruptibly(out.problem, out.config);
  return out;
}

py::dict metrics(const PythonPlan& p) {
  const PathMetrics& m = p.result.metrics;
  py::dict d;
  d["length_m"] = m.length_m;
  d["cusps"] = m.cusps;
  d["reverse_length_m"] = m.reverse_length_m;
  d["min_clearance_m"] = m.min_clearance_m;
  d["max_curvature"] = m.max_abs_curvature;
  d["smoothness"] = m.smoothness;
  d["duration_s"] = m.duration_s;
  d["min_stroke_m"] = m.min_stroke_m;
  d["live_lane_intrusion_m"] = m.live_lane_intrusion_m;
  d["cost"] = p.result.cost;
  d["plan_ms"] = p.result.plan_ms;
  return d;
}

py::list segments(const PythonPlan& p) {
  py::list out;
  for (const Segment& s : p.result.path.segments()) {
    py::dict d;
    d["x"] = s.start.x;
    d["y"] = s.start.y;
    d["theta"] = s.start.theta;
    d["length_m"] = s.length_m;
    d["curvature"] = s.curvature;
    d["gear"] = static_cast<int>(s.gear);
    out.append(d);
  }
  return out;
}

py::array_t<double> poses(const PythonPlan& p, double step_m) {
  if (!(step_m > 0.0) || !std::isfinite(step_m))
    throw InputError("step_m must be a finite number > 0, got " + std::to_string(step_m));
  const std::vector<PathSample> samples = p.result.path.sample(step_m);
  py::array_t<double> a({static_cast<py::ssize_t>(samples.size()), py::ssize_t{5}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const PathSample& s = samples[i];
    w(i, 0) = s.pose.x;
    w(i, 1) = s.pose.y;
    w(i, 2) = s.pose.theta;
    w(i, 3) = static_cast<double>(static_cast<int>(s.gear));
    w(i, 4) = s.s_m;
  }
  return a;
}

py::array_t<double> trajectory(const PythonPlan& p, double dt_s, const TrajectoryLimits& limits) {
  Trajectory t;
  try {
    limits.validate();
    t = timeParameterize(p.result.path, limits, dt_s);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  py::array_t<double> a({static_cast<py::ssize_t>(t.points.size()), py::ssize_t{7}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    const TrajectoryPoint& q = t.points[i];
    w(i, 0) = q.t_s;
    w(i, 1) = q.pose.x;
    w(i, 2) = q.pose.y;
    w(i, 3) = q.pose.theta;
    w(i, 4) = q.speed_mps;
    w(i, 5) = static_cast<double>(static_cast<int>(q.gear));
    w(i, 6) = q.s_m;
  }
  return a;
}

}  // namespace

}  // namespace hypark::python

PYBIND11_MODULE(_hypark, m) {
  using namespace hypark;
  using namespace hypark::python;
  m.doc() = "hypark's planner (C-PRM with path hybridization) for Python; use the hypark package around it.";
  m.attr("__version__") = hyparkVersion();

  // Broken input: the one-line message `hypark plan` prints after "hypark plan: ".
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

  py::class_<PythonProblem>(m, "Problem",
                            "A plan request: car, start, goal, obstacles, bounds (rear-axle poses, metres, radians).")
      .def(py::init(&problemFromPython), py::arg("start"), py::arg("goal"), py::arg("obstacles") = py::list(),
           py::arg("bounds") = py::none(), py::arg("car") = py::none(), py::arg("name") = "problem",
           py::arg("live_lanes") = py::list())
      .def_property_readonly("name", [](const PythonProblem& p) { return p.problem.name; })
      .def_property_readonly("start", [](const PythonProblem& p) { return poseTuple(p.problem.start); })
      .def_property_readonly("goal", [](const PythonProblem& p) { return poseTuple(p.problem.goal); })
      .def_property_readonly("bounds",
                             [](const PythonProblem& p) {
                               const Bounds& b = p.problem.world.bounds;
                               return py::make_tuple(b.min_x, b.min_y, b.max_x, b.max_y);
                             })
      .def_property_readonly("car", [](const PythonProblem& p) { return carToPython(p.problem.car); })
      .def_property_readonly("obstacles",
                             [](const PythonProblem& p) { return obstaclesToPython(p.problem.world.obstacles); })
      .def_property_readonly("live_lanes",
                             [](const PythonProblem& p) {
                               py::list out;
                               for (const LaneStrip& l : p.problem.live_lanes) {
                                 py::dict d;
                                 d["id"] = l.id;
                                 d["centreline"] = pointsToPython(l.centreline);
                                 d["half_width_m"] = l.half_width_m;
                                 out.append(d);
                               }
                               return out;
                             })
      .def_readonly("note", &PythonProblem::note, "what the reader cleaned (repeated vertices), \"\" when nothing")
      .def(
          "write", [](const PythonProblem& p, const std::string& path) { writeProblemFile(path, p.problem); },
          py::arg("path"), "Writes the request as a plan-request file (`hypark plan --problem PATH` reads it).")
      .def("__repr__", [](const PythonProblem& p) {
        return "<hypark.Problem " + p.problem.name + ": " + std::to_string(p.problem.world.obstacles.size()) +
               " obstacles>";
      });

  m.def("read_tpcap", &readTpcap, py::arg("path"), "The problem of a TPCAP case file (`hypark plan --tpcap`).");
  m.def("read_problem", &readRequest, py::arg("path"),
        "The problem of a plan-request file, protobuf text format (`hypark plan --problem`).");
  m.def("example", &example, py::arg("name"), "A built-in example (`hypark plan --example`).");
  m.def("example_names", &exampleNames);
  m.def("planner_setting_names", &plannerSettingNames,
        "The planner settings plan() takes besides seed: the flags of `hypark plan`, '-' as '_'.");

  py::class_<TrajectoryLimits>(m, "TrajectoryLimits")
      .def(py::init([](double forward, double reverse, double accel, double dwell) {
             TrajectoryLimits limits;
             limits.forward_speed_mps = forward;
             limits.reverse_speed_mps = reverse;
             limits.accel_mps2 = accel;
             limits.cusp_dwell_s = dwell;
             return limits;
           }),
           py::arg("forward_speed_mps") = TrajectoryLimits{}.forward_speed_mps,
           py::arg("reverse_speed_mps") = TrajectoryLimits{}.reverse_speed_mps,
           py::arg("accel_mps2") = TrajectoryLimits{}.accel_mps2,
           py::arg("cusp_dwell_s") = TrajectoryLimits{}.cusp_dwell_s)
      .def_readonly("forward_speed_mps", &TrajectoryLimits::forward_speed_mps)
      .def_readonly("reverse_speed_mps", &TrajectoryLimits::reverse_speed_mps)
      .def_readonly("accel_mps2", &TrajectoryLimits::accel_mps2)
      .def_readonly("cusp_dwell_s", &TrajectoryLimits::cusp_dwell_s);

  py::class_<PythonPlan>(m, "Plan", "A planned maneuver: status, path, metrics (hypark plan's outcome).")
      .def_property_readonly("solved", [](const PythonPlan& p) { return p.result.solved(); })
      .def_property_readonly("status", [](const PythonPlan& p) { return toString(p.result.status); })
      .def_property_readonly("reason", [](const PythonPlan& p) { return p.result.reason; })
      .def_property_readonly("name", [](const PythonPlan& p) { return p.problem.name; })
      .def_property_readonly("problem",
                             [](const PythonPlan& p) {
                               return PythonProblem{p.problem, ""};
                             })
      .def_property_readonly("seed", [](const PythonPlan& p) { return p.config.cprm.seed; })
      .def_property_readonly("length_m", [](const PythonPlan& p) { return p.result.metrics.length_m; })
      .def_property_readonly("cusps", [](const PythonPlan& p) { return p.result.metrics.cusps; })
      .def_property_readonly("duration_s", [](const PythonPlan& p) { return p.result.metrics.duration_s; })
      .def_property_readonly("min_clearance_m", [](const PythonPlan& p) { return p.result.metrics.min_clearance_m; })
      .def_property_readonly("cost", [](const PythonPlan& p) { return p.result.cost; })
      .def_property_readonly("metrics", &metrics)
      .def_property_readonly("segments", &segments,
                             "The path's segments in driving order: dicts of the start pose x, y, theta, "
                             "length_m, curvature (1/m, + = left steer) and gear (+1 forward, -1 reverse).")
      .def_property_readonly("json_line", [](const PythonPlan& p) { return planJsonLine(p.result, p.config); })
      .def_property_readonly("summary", [](const PythonPlan& p) { return planSummaryLine(p.problem.name, p.result); })
      .def("poses", &poses, py::arg("step_m") = 0.1,
           "Rear-axle poses every step_m metres or closer, each segment's two ends included (a joint appears "
           "twice, once with each segment's gear): an N x 5 array of x, y, theta, gear, s (metres along the path).")
      .def("trajectory", &trajectory, py::arg("dt_s") = 0.1, py::arg("limits") = TrajectoryLimits{},
           "The path driven at the speed model of `hypark run`, sampled every dt_s seconds: an N x 7 array of "
           "t, x, y, theta, speed (>= 0), gear, s.");

  m.def("plan", &plan, py::arg("problem"), py::kw_only(), py::arg("seed") = 1,
        "Plans `problem` as `hypark plan` does; keyword arguments are the planner settings "
        "(planner_setting_names()).");
}
