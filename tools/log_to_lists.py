#!/usr/bin/env python3
"""Turns a hypark log into plain Python lists and dicts (and prints them as JSON).

    /usr/bin/python3 tools/log_to_lists.py out/garage.log > garage.json

or, from Python (tools/ on sys.path):

    from hypark_log import read_log
    from log_to_lists import to_lists
    run = to_lists(read_log("out/garage.log"))
    xs = [s["reported"]["x"] for s in run["steps"] if not s["arrived"]]

Poses are rear-axle poses in network coordinates (metres, radians, heading
counter-clockwise from +x); "*_sumo" poses are SUMO's (front bumper,
navigation degrees). Times "t" are simulation seconds.
"""
import json
import math
import sys

from google.protobuf import json_format

from hypark_log import LogError, Log, gear_name, hypark_pb2, plans_as_lists, read_log


def _pose(p):
    return {"x": p.x, "y": p.y, "theta": p.theta}


def _sumo_pose(p):
    return {"x": p.x, "y": p.y, "angle_deg": p.angle_deg}


def _vehicle(v):
    return {f.name: getattr(v, f.name) for f in v.DESCRIPTOR.fields}


def _scalars(m):
    """Every field of a message of plain scalars (Outcome), defaults included."""
    return {f.name: getattr(m, f.name) for f in m.DESCRIPTOR.fields}


def header_dict(h):
    out = {
        "format_version": h.format_version,
        "hypark_version": h.hypark_version,
        "protobuf_version": h.protobuf_version,
        "sumo_version": h.sumo_version,
        "command_line": list(h.command_line),
        "created_utc": h.created_utc,  # wall clock
        "scenario_name": h.scenario.name if h.HasField("scenario") else "",
        "sumo_args": list(h.sumo_args),
        "seed": h.seed,
        "scenario": None,
        "vehicle": _vehicle(h.vehicle) if h.HasField("vehicle") else None,
    }
    if h.HasField("scenario"):
        out["scenario"] = json_format.MessageToDict(h.scenario, preserving_proto_field_name=True)
    return out


def world_dict(w):
    return {
        "t": w.t_s,
        "bounds": {"min_x": w.bounds.min_x, "min_y": w.bounds.min_y, "max_x": w.bounds.max_x, "max_y": w.bounds.max_y},
        "obstacles": [{
            "kind": hypark_pb2.Obstacle.Kind.Name(o.kind),
            "id": o.id,
            "points": [(p.x, p.y) for p in o.points],
            "width_m": o.width_m,
        } for o in w.obstacles],
    }


def take_over_dict(t):
    return {
        "t": t.t_s,
        "vehicle": _vehicle(t.vehicle),
        "start": _pose(t.start),
        "start_sumo": _sumo_pose(t.start_sumo),
        "speed_mps": t.speed_mps,
        "was_parked": t.was_parked,
        "goal": _pose(t.goal),
        "goal_sumo": _sumo_pose(t.goal_sumo),
        "goal_description": t.goal_description,
    }


def trajectory_dict(tr):
    return {
        "t": tr.t_s,  # simulation time of its first point
        "points": [{"t": p.t_s, "x": p.pose.x, "y": p.pose.y, "theta": p.pose.theta, "speed_mps": p.speed_mps,
                    "gear": gear_name(p.gear), "s_m": p.s_m} for p in tr.points],
    }


def step_dict(s):
    # After the hand-back SUMO drives ("sumo_driven": commanded = reported);
    # the "arrived" step has no pose at all (its poses are zeros).
    return {
        "t": s.t_s,
        "commanded": _pose(s.commanded),
        "reported": _pose(s.reported),
        "commanded_sumo": _sumo_pose(s.commanded_sumo),
        "reported_sumo": _sumo_pose(s.reported_sumo),
        "speed_mps": s.speed_mps,
        "gear": gear_name(s.gear),
        "holding": s.holding,
        "events": list(s.events),
        "nearby": [n.id for n in s.nearby],
        "sumo_length_m": s.sumo_length_m,
        "sumo_driven": s.sumo_driven,
        "arrived": s.arrived,
    }


def outcome_dict(o):
    return _scalars(o)  # plan_ms is wall clock


def to_lists(log: Log) -> dict:
    """One run's log as plain data: "header", "worlds", "plans", "take_over"
    (None unless a run took the ego over), "trajectories", "steps", "outcome"
    (None when the run did not finish writing), "truncated_tail" and "warning".
    A log of several runs (concatenated) is refused: split it with split_runs."""
    runs = split_runs(log)
    if len(runs) != 1:
        raise LogError("the log holds %d runs (headers); convert them one by one (split_runs)" % len(runs))
    kinds = {}
    for r in log.records:
        kinds.setdefault(r.WhichOneof("record"), []).append(getattr(r, r.WhichOneof("record")))
    take_overs, outcomes = kinds.get("take_over", []), kinds.get("outcome", [])
    return {
        "header": header_dict(kinds["header"][0]),
        "worlds": [world_dict(w) for w in kinds.get("world", [])],
        "plans": plans_as_lists(log),
        "take_over": take_over_dict(take_overs[0]) if take_overs else None,
        "trajectories": [trajectory_dict(t) for t in kinds.get("trajectory", [])],
        "steps": [step_dict(s) for s in kinds.get("step", [])],
        "outcome": outcome_dict(outcomes[-1]) if outcomes else None,
        "truncated_tail": log.truncated_tail,
        "warning": log.warning,
    }


def split_runs(log: Log) -> list:
    """The log cut at each header: one Log per run (the truncation flag stays with the last)."""
    runs = []
    for r in log.records:
        if r.HasField("header"):
            runs.append(Log())
        runs[-1].records.append(r)
    if runs:
        runs[-1].truncated_tail, runs[-1].warning = log.truncated_tail, log.warning
    return runs


def _json_safe(value):
    """JSON has no infinity (an unbounded clearance): write it as null."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    return value


def main(argv):
    if len(argv) != 2:
        print("usage: log_to_lists.py LOG", file=sys.stderr)
        return 1
    try:
        log = read_log(argv[1])
        runs = [to_lists(run) for run in split_runs(log)]
    except LogError as e:
        print("log_to_lists.py: %s" % e, file=sys.stderr)
        return 1
    if log.truncated_tail:
        print("warning: " + log.warning, file=sys.stderr)
    for run in runs:
        print(json.dumps(_json_safe(run), allow_nan=False))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
