"""hypark logs as pandas DataFrames: steps, plans and outcomes.

    from hypark.frames import read_frames
    frames = read_frames("out/garage.log")     # {"steps": ..., "plans": ..., "outcomes": ...}
    frames["steps"][["t", "reported_x", "reported_y", "speed_mps", "gear"]]

Built on tools/hypark_log.py (the reader: framing, truncation, errors) and
tools/log_to_lists.py (the records as plain lists and dicts): one row per
step, per plan and per run outcome, nested poses flattened with "_" (a step's
commanded pose is commanded_x, commanded_y, commanded_theta). A log of
several runs (concatenated) is read whole; the column `run` (0, 1, ...) says
which run a row belongs to. Needs Debian's python3-pandas and python3-protobuf.
"""
import os
import sys

import pandas as pd

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from hypark_log import LogError, read_log  # noqa: E402,F401  (tools/hypark_log.py)
from log_to_lists import split_runs, to_lists  # noqa: E402  (tools/log_to_lists.py)

del sys.path[0]


def _frame(rows, run_columns):
    frame = pd.json_normalize(rows, sep="_") if rows else pd.DataFrame()
    for name, value in reversed(run_columns):
        frame.insert(0, name, value if len(frame) else pd.Series(dtype=type(value)))
    return frame


def _runs(log):
    for index, run in enumerate(split_runs(log)):
        lists = to_lists(run)
        yield [("run", index), ("scenario", lists["header"]["scenario_name"]), ("seed", lists["header"]["seed"])], lists


def steps_frame(log):
    """One row per executed step of every run: t, the commanded and reported
    rear-axle poses (commanded_x, ..., reported_theta) and SUMO's front-bumper
    poses (commanded_sumo_x, ..., reported_sumo_angle_deg), speed_mps, gear
    ("forward"/"reverse"), holding, events and nearby (lists), sumo_length_m,
    sumo_driven, arrived."""
    frames = [_frame(lists["steps"], cols) for cols, lists in _runs(log)]
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()


def plans_frame(log):
    """One row per plan of every run: t, name, solved, status, reason, start
    and goal (start_x, ..., goal_theta), length_m, cusps, plan_ms (wall clock),
    segments (the count) and path, a list of (length_m, curvature, gear)."""
    frames = []
    for cols, lists in _runs(log):
        rows = []
        for p in lists["plans"]:
            row = {k: v for k, v in p.items() if k not in ("start", "goal", "segments", "segment_starts")}
            for which in ("start", "goal"):
                row.update({"%s_%s" % (which, axis): value for axis, value in zip(("x", "y", "theta"), p[which])})
            row["segments"] = len(p["segments"])
            row["path"] = p["segments"]
            rows.append(row)
        frames.append(_frame(rows, cols))
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()


def outcomes_frame(log):
    """One row per run that wrote its outcome (`hypark run --log`; a plan log
    has none): run, scenario, seed and every field of the outcome record
    (status, reason, length_m, cusps, maneuver_s, collisions, ...)."""
    rows = []
    for cols, lists in _runs(log):
        if lists["outcome"] is not None:
            rows.append({**dict(cols), **lists["outcome"]})
    return pd.json_normalize(rows, sep="_") if rows else pd.DataFrame(columns=["run", "scenario", "seed", "status"])


def read_frames(path):
    """{"steps", "plans", "outcomes"} DataFrames of the log at `path`. A cut-off
    last record is dropped (frames.attrs["warning"] says where); a corrupt log
    raises LogError (tools/hypark_log.py)."""
    log = read_log(path)
    frames = {"steps": steps_frame(log), "plans": plans_frame(log), "outcomes": outcomes_frame(log)}
    for frame in frames.values():
        frame.attrs["warning"] = log.warning
    return frames
