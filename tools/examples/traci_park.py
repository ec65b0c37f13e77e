#!/usr/bin/python3
"""Parks the ego of a shipped SUMO scenario the way a SUMO user scripts it:
SUMO's own Python TraCI runs the simulation, the hypark module plans, and the
ego is driven along the plan with vehicle.moveToXY, one pose per step.

    /usr/bin/python3 tools/examples/traci_park.py sumo_scenarios/perpendicular_lot

What it does, in the order a script would:
1. reads the scenario's task (scenario.pbtxt: .sumocfg, ego, goal lot, the
   polygon types to ignore, the boundary, the seed) and starts SUMO on it;
2. steps until the ego is in the network and every car of the routes files
   with a parking stop stands in its lot;
3. reads what it must not hit through TraCI: filled polygons are obstacles,
   unfilled ones walls of their line width, parked cars their rectangles;
   the goal is the lot's <space> of the additional file (SUMO 1.15's TraCI
   has no space geometry); car kinematics from the ego's vType params;
4. plans with hypark.plan, samples the plan at SUMO's step (plan.trajectory)
   and commands each pose with moveToXY (front bumper, navigation degrees);
5. checks the ego's reported pose at the end against the goal.

It prints one JSON line (status, plan and final errors) and exits 0 when the
ego is parked within 5 cm and 0.5 degrees of the goal. Drivers that come
within 30 m of the maneuvering ego are stopped until it is parked. Unlike
`hypark run`, it does not find gaps in traffic, replan or re-check the
executed poses: it is the smallest loop that drives a plan through TraCI. It needs Debian's sumo
(which ships traci in /usr/lib/python3/dist-packages), python3-protobuf and
the hypark module built (build/python); run it with /usr/bin/python3.
"""
import argparse
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

_TOOLS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, _TOOLS)
import hypark  # noqa: E402  (tools/hypark)
from hypark_log import hypark_pb2  # noqa: E402  (the generated bindings of proto/hypark.proto)

from google.protobuf import text_format  # noqa: E402

if "SUMO_HOME" not in os.environ and os.path.isdir("/usr/share/sumo"):
    os.environ["SUMO_HOME"] = "/usr/share/sumo"
import traci  # noqa: E402  (Debian's sumo package)

POS_TOLERANCE_M = 0.05
HEADING_TOLERANCE_DEG = 0.5
# A driver this close to the maneuvering ego stops for it: far enough for a
# car at 14 m/s to brake (4.5 m/s^2: 22 m) before it reaches the ego.
HOLD_RADIUS_M = 30.0


class ScenarioError(Exception):
    """A scenario this example cannot run (one line, naming the file)."""


# ---- SUMO's pose convention <-> hypark's ---------------------------------------
# SUMO places a vehicle by its front-bumper centre with a navigation angle
# (degrees, 0 = north, clockwise); hypark plans the rear-axle midpoint with a
# heading counter-clockwise from +x, in radians.

def rear_axle(front_x, front_y, angle_deg, front_to_axle_m):
    theta = math.radians(90.0 - angle_deg)
    theta = math.atan2(math.sin(theta), math.cos(theta))
    return (front_x - front_to_axle_m * math.cos(theta), front_y - front_to_axle_m * math.sin(theta), theta)


def front_bumper(x, y, theta, front_to_axle_m):
    angle_deg = (90.0 - math.degrees(theta)) % 360.0
    return x + front_to_axle_m * math.cos(theta), y + front_to_axle_m * math.sin(theta), angle_deg


def footprint(front_x, front_y, angle_deg, length_m, width_m):
    """The corners of a vehicle SUMO reports at its front bumper, counter-clockwise from rear-right."""
    theta = math.radians(90.0 - angle_deg)
    ux, uy = math.cos(theta), math.sin(theta)
    nx, ny = -uy, ux  # to the left
    bx, by = front_x - length_m * ux, front_y - length_m * uy
    h = width_m / 2.0
    return [(bx - h * nx, by - h * ny), (front_x - h * nx, front_y - h * ny),
            (front_x + h * nx, front_y + h * ny), (bx + h * nx, by + h * ny)]


def angle_diff_deg(a, b):
    return abs((a - b + 180.0) % 360.0 - 180.0)


# ---- the scenario's files ---------------------------------------------------------

def read_scenario(path):
    """The Scenario message of a folder's scenario.pbtxt (or a .pbtxt file) and its folder."""
    file = os.path.join(path, "scenario.pbtxt") if os.path.isdir(path) else path
    try:
        with open(file) as f:
            scenario = text_format.Parse(f.read(), hypark_pb2.Scenario())
    except OSError as e:
        raise ScenarioError("%s: cannot read scenario: %s" % (file, e.strerror)) from None
    except text_format.ParseError as e:
        raise ScenarioError("%s: %s" % (file, e)) from None
    if scenario.WhichOneof("goal") != "park_in":
        raise ScenarioError("%s: this example parks in (park_in); use hypark run for %s"
                            % (file, scenario.WhichOneof("goal")))
    return scenario, os.path.dirname(os.path.abspath(file))


def sumocfg_files(sumocfg, kind):
    """The files a .sumocfg lists under `kind` (route-files, additional-files), as paths."""
    folder = os.path.dirname(sumocfg)
    node = ET.parse(sumocfg).getroot().find("input/" + kind)
    return [os.path.join(folder, f.strip()) for f in node.get("value").split(",")] if node is not None else []


def goal_space(additional_files, area, index, source):
    """The <space> of lot `index` of parkingArea `area`: its front-bumper x, y and navigation angle."""
    for file in additional_files:
        for pa in ET.parse(file).getroot().iter("parkingArea"):
            if pa.get("id") != area:
                continue
            if int(pa.get("roadsideCapacity", "0")) != 0:
                raise ScenarioError("%s: parkingArea %s has roadside lots; this example handles <space> lots only "
                                    "(hypark run handles both)" % (source, area))
            spaces = pa.findall("space")
            if not 0 <= index < len(spaces):
                raise ScenarioError("%s: parkingArea %s has %d lots, no lot %d" % (source, area, len(spaces), index))
            s = spaces[index]
            # A <space angle> parks a car with navigation heading 180 - angle.
            return float(s.get("x")), float(s.get("y")), (180.0 - float(s.get("angle", "0"))) % 360.0
    raise ScenarioError("%s: no parkingArea %s in %s" % (source, area, ", ".join(additional_files)))


def parking_vehicles(route_files):
    """Ids of the vehicles whose first stop is a parking stop: they must stand before the take-over."""
    ids = set()
    for file in route_files:
        for v in ET.parse(file).getroot().iter("vehicle"):
            stop = v.find("stop")
            if stop is not None and stop.get("parking") in ("true", "1"):
                ids.add(v.get("id"))
    return ids


# ---- through TraCI -------------------------------------------------------------

def ego_car(ego):
    """The planner's car from the ego's vType (params hypark.*, as hypark run reads them)."""
    vtype = traci.vehicle.getTypeID(ego)

    def param(key, default):
        value = traci.vehicletype.getParameter(vtype, "hypark." + key)
        return float(value) if value else default

    width = traci.vehicletype.getWidth(vtype)
    car = hypark.Problem(start=(0, 0, 0), goal=(1, 0, 0)).car  # the TPCAP car's defaults
    car.update(wheelbase_m=param("wheelbase", car["wheelbase_m"]),
               front_overhang_m=param("frontOverhang", car["front_overhang_m"]),
               rear_overhang_m=param("rearOverhang", car["rear_overhang_m"]),
               width_m=width,
               max_steer_rad=math.radians(param("maxSteerAngle", math.degrees(car["max_steer_rad"]))))
    return car


def obstacles(ego, ignored_types):
    out = []
    for pid in traci.polygon.getIDList():
        if traci.polygon.getType(pid) in ignored_types:
            continue
        shape = [(x, y) for x, y in traci.polygon.getShape(pid)]
        if traci.polygon.getFilled(pid):
            out.append({"kind": "polygon", "id": pid, "points": shape})
        else:
            out.append({"kind": "wall", "id": pid, "points": shape, "width_m": traci.polygon.getLineWidth(pid)})
    for vid in traci.vehicle.getIDList():
        if vid == ego:
            continue
        x, y = traci.vehicle.getPosition(vid)
        out.append({"kind": "car", "id": vid, "points": footprint(x, y, traci.vehicle.getAngle(vid),
                                                                   traci.vehicle.getLength(vid),
                                                                   traci.vehicle.getWidth(vid))})
    return out


def hold_traffic_near(ego, at, held):
    """Stops the moving vehicles within HOLD_RADIUS_M of the ego (SUMO's drivers
    do not see an ego off their lane): the ones newly held."""
    new = set()
    for vid in traci.vehicle.getIDList():
        if vid == ego or vid in held or traci.vehicle.isStoppedParking(vid):
            continue
        x, y = traci.vehicle.getPosition(vid)
        if math.hypot(x - at[0], y - at[1]) < HOLD_RADIUS_M:
            traci.vehicle.setSpeed(vid, 0.0)  # brakes at its own deceleration, as a driver would
            new.add(vid)
    return new


def run(scenario_path, seed=None, gui=False):
    """Runs the scenario; returns the report dict (report["parked"] says whether the ego reached the goal)."""
    scenario, folder = read_scenario(scenario_path)
    sumocfg = os.path.join(folder, scenario.sumocfg)
    goal_front = goal_space(sumocfg_files(sumocfg, "additional-files"), scenario.park_in.parking_area,
                            scenario.park_in.space_index, scenario_path)
    must_park = parking_vehicles(sumocfg_files(sumocfg, "route-files"))
    ego = scenario.ego
    traci.start(["sumo-gui" if gui else "sumo", "-c", sumocfg, "--no-step-log", "true",
                 "--xml-validation", "never",
                 "--collision.action", "warn", "--collision.mingap-factor", "0", *scenario.sumo_args])
    try:
        for _ in range(10000):  # a bound, not a wait: the shipped scenarios take ~30 steps
            traci.simulationStep()
            present = set(traci.vehicle.getIDList())
            if ego in present and all(v in present and traci.vehicle.isStoppedParking(v) for v in must_park):
                break
        else:
            raise ScenarioError("%s: the ego %s never appeared with every parked car in its lot"
                                % (scenario_path, ego))
        car = ego_car(ego)
        front_to_axle = car["wheelbase_m"] + car["front_overhang_m"]
        fx, fy = traci.vehicle.getPosition(ego)
        start = rear_axle(fx, fy, traci.vehicle.getAngle(ego), front_to_axle)
        goal = rear_axle(*goal_front, front_to_axle)
        boundary = [(p.x, p.y) for p in scenario.boundary]
        bounds = None
        if boundary:
            xs, ys = [p[0] for p in boundary], [p[1] for p in boundary]
            bounds = (min(xs), min(ys), max(xs), max(ys))
        problem = hypark.Problem(start=start, goal=goal, obstacles=obstacles(ego, set(scenario.ignore_polygon_types)),
                                 bounds=bounds, car=car, name=scenario.name or "traci")
        plan = hypark.plan(problem=problem, seed=seed if seed is not None else (scenario.seed or 1))

        dt = traci.simulation.getDeltaT()
        trajectory = plan.trajectory(dt_s=dt)  # t, x, y, theta, speed, gear, s: one row per step
        traci.vehicle.setSpeedMode(ego, 0)
        sumo_collisions = 0
        held = set()
        for t, x, y, theta, speed, gear, s in trajectory[1:]:
            cx, cy, cangle = front_bumper(x, y, theta, front_to_axle)
            traci.vehicle.moveToXY(ego, "", -1, cx, cy, cangle, keepRoute=2)
            traci.vehicle.setSpeed(ego, speed)
            held |= hold_traffic_near(ego, (cx, cy), held)
            traci.simulationStep()
            sumo_collisions += ego in traci.simulation.getCollidingVehiclesIDList()
        rx, ry = traci.vehicle.getPosition(ego)
        rangle = traci.vehicle.getAngle(ego)
        report = {
            "scenario": scenario.name,
            "status": plan.status,
            "length_m": plan.length_m,
            "cusps": plan.cusps,
            "duration_s": plan.duration_s,
            "steps": len(trajectory) - 1,
            "final_pos_err_m": math.hypot(rx - goal_front[0], ry - goal_front[1]),
            "final_heading_err_deg": angle_diff_deg(rangle, goal_front[2]),
            "sumo_collisions": sumo_collisions,
            "vehicles_held": len(held),
            "sim_time_s": traci.simulation.getTime(),
        }
        for vid in held & set(traci.vehicle.getIDList()):
            traci.vehicle.setSpeed(vid, -1)  # SUMO's driver again
        report["parked"] = (report["final_pos_err_m"] <= POS_TOLERANCE_M
                            and report["final_heading_err_deg"] <= HEADING_TOLERANCE_DEG)
        return report
    finally:
        traci.close()


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scenario", nargs="?", default=os.path.join(_TOOLS, "..", "sumo_scenarios",
                                                                     "perpendicular_lot"),
                        help="a scenario folder (scenario.pbtxt) or .pbtxt file with a park_in goal")
    parser.add_argument("--seed", type=int, help="the planner's seed (default: the scenario's)")
    parser.add_argument("--gui", action="store_true", help="watch it in sumo-gui (needs a display)")
    args = parser.parse_args(argv[1:])
    try:
        report = run(args.scenario, seed=args.seed, gui=args.gui)
    except (ScenarioError, hypark.InputError, hypark.NotSolvedError) as e:
        print("traci_park.py: %s" % e, file=sys.stderr)
        return 1
    print(json.dumps(report))
    return 0 if report["parked"] else 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
