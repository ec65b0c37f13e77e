"""hypark.frames: the DataFrames of real logs, written by `hypark run`
(sumo_scenarios/garage) and `hypark plan`, row for row what
tools/log_to_lists.py reads from them."""
import os
import shutil
import tempfile
import unittest

import pandas as pd

from hypark_python_env import SCENARIOS, hypark

import log_to_lists  # noqa: E402  (tools/)
from hypark import frames  # noqa: E402  (tools/hypark)
from hypark_log import read_log  # noqa: E402


class RunLogFramesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="hypark_frames_")
        cls.log = os.path.join(cls.dir, "garage.log")
        r = hypark("run", os.path.join(SCENARIOS, "garage"), "--log", cls.log)
        assert r.returncode == 0, r.stdout + r.stderr
        cls.frames = frames.read_frames(cls.log)
        cls.lists = log_to_lists.to_lists(read_log(cls.log))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_steps(self):
        steps = self.frames["steps"]
        self.assertIsInstance(steps, pd.DataFrame)
        self.assertGreater(len(steps), 10)
        self.assertEqual(len(steps), len(self.lists["steps"]))
        for column in ("run", "scenario", "seed", "t", "commanded_x", "commanded_theta", "reported_x", "reported_y",
                       "reported_sumo_angle_deg", "speed_mps", "gear", "holding", "events", "arrived"):
            self.assertIn(column, steps.columns)
        self.assertEqual(set(steps["run"]), {0})
        self.assertEqual(set(steps["scenario"]), {"garage"})
        for row, step in zip(steps.itertuples(), self.lists["steps"]):
            self.assertEqual(row.t, step["t"])
            self.assertEqual(row.reported_x, step["reported"]["x"])
            self.assertEqual(row.commanded_theta, step["commanded"]["theta"])
            self.assertEqual(row.gear, step["gear"])
        self.assertTrue(steps["t"].is_monotonic_increasing)
        # The garage ego backs out of its space: some steps are driven in reverse.
        self.assertIn("reverse", set(steps["gear"]))

    def test_plans(self):
        plans = self.frames["plans"]
        self.assertEqual(len(plans), len(self.lists["plans"]))
        first, ref = plans.iloc[0], self.lists["plans"][0]
        self.assertEqual(first["status"], "solved")
        self.assertEqual(first["start_x"], ref["start"][0])
        self.assertEqual(first["goal_theta"], ref["goal"][2])
        self.assertEqual(first["segments"], len(ref["segments"]))
        self.assertAlmostEqual(sum(s[0] for s in first["path"]), first["length_m"], places=9)

    def test_outcomes(self):
        outcomes = self.frames["outcomes"]
        self.assertEqual(len(outcomes), 1)
        row = outcomes.iloc[0]
        self.assertEqual(row["status"], "exited")
        for key, value in self.lists["outcome"].items():
            self.assertEqual(row[key], value, key)

    def test_concatenated_runs_are_numbered(self):
        with open(self.log, "rb") as f:
            data = f.read()
        both = os.path.join(self.dir, "twice.log")
        with open(both, "wb") as f:
            f.write(data + data)
        twice = frames.read_frames(both)
        self.assertEqual(list(twice["outcomes"]["run"]), [0, 1])
        self.assertEqual(len(twice["steps"]), 2 * len(self.frames["steps"]))
        self.assertEqual(sorted(set(twice["steps"]["run"])), [0, 1])

    def test_a_cut_log_keeps_its_complete_records(self):
        with open(self.log, "rb") as f:
            data = f.read()
        cut = os.path.join(self.dir, "cut.log")
        with open(cut, "wb") as f:
            f.write(data[:-3])
        got = frames.read_frames(cut)
        self.assertIn("truncated", got["steps"].attrs["warning"])
        self.assertEqual(len(got["outcomes"]), 0)  # the outcome was the record cut off
        self.assertEqual(len(got["steps"]), len(self.frames["steps"]))
        with open(cut, "wb") as f:
            f.write(b"\x05\xff\xff\xff\xff\xff")
        with self.assertRaisesRegex(frames.LogError, "corrupt record at byte 0"):
            frames.read_frames(cut)


class PlanLogFramesTest(unittest.TestCase):
    def test_a_plan_log_has_one_plan_and_no_steps(self):
        d = tempfile.mkdtemp(prefix="hypark_frames_plan_")
        try:
            log = os.path.join(d, "parallel.log")
            r = hypark("plan", "--example", "parallel", "--k", "2", "--log", log)
            self.assertEqual(r.returncode, 0, r.stderr)
            got = frames.read_frames(log)
            self.assertEqual(len(got["plans"]), 1)
            self.assertEqual(got["plans"].iloc[0]["name"], "parallel")
            self.assertEqual(len(got["steps"]), 0)
            self.assertEqual(len(got["outcomes"]), 0)
        finally:
            shutil.rmtree(d)


if __name__ == "__main__":
    unittest.main()
