"""The Python module hypark (src/python, tools/hypark): plans from every kind
of request, the same plan as `hypark plan` for the same seed, and the same
refusals with the same one-line messages."""
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest
import warnings

import numpy as np

from hypark_python_env import TOOLS, env, hypark, tpcap_case

import hypark as hp  # noqa: E402  (tools/hypark; hypark_python_env puts tools/ on the path)

# Wall-clock fields: the only ones two runs of one plan may differ in.
WALL_CLOCK = ("plan_ms", "timings_ms")


def without_wall_clock(d):
    return {k: v for k, v in d.items() if k not in WALL_CLOCK}


def cli_json(*args):
    r = hypark("plan", *args, "--json")
    assert r.returncode in (0, 2), r.stderr
    return json.loads(r.stdout)


def cli_error(*args):
    """The one-line message `hypark plan` prints for broken input (exit 1), without its "hypark plan: "."""
    r = hypark("plan", *args)
    assert r.returncode == 1, (r.returncode, r.stdout, r.stderr)
    line = r.stderr.strip()
    assert line.startswith("hypark plan: ") and "\n" not in line, line
    return line[len("hypark plan: "):]


def slot_problem(**overrides):
    """A lot made of numpy arrays: a parked car on either side of a free space, a wall behind."""
    args = dict(
        name="slot",
        start=(0.0, 0.0, 0.0),
        goal=(12.0, 5.5, math.pi / 2),
        obstacles=[
            np.array([[8.9, 4.0], [10.7, 4.0], [10.7, 8.5], [8.9, 8.5]]),
            {"kind": "car", "id": "right", "points": np.array([[13.3, 4.0], [15.1, 4.0], [15.1, 8.5], [13.3, 8.5]])},
            {"kind": "wall", "id": "kerb", "points": [(5.0, 9.5), (20.0, 9.5)], "width_m": 0.2},
        ],
        bounds=(-6.0, -6.0, 24.0, 10.0),
    )
    args.update(overrides)
    return hp.Problem(**args)


class PlanFromEveryRequestTest(unittest.TestCase):
    def check_path(self, plan, problem):
        self.assertTrue(plan.solved, plan.summary)
        poses = plan.poses(step_m=0.1)
        self.assertEqual(poses.shape[1], 5)
        # The sampled path starts at the start and ends at the goal (to rounding).
        np.testing.assert_allclose(poses[0, :3], problem.start, atol=1e-9)
        np.testing.assert_allclose(poses[-1, :2], problem.goal[:2], atol=1e-6)
        self.assertAlmostEqual(math.remainder(poses[-1, 2] - problem.goal[2], 2 * math.pi), 0.0, places=6)
        self.assertTrue(set(np.unique(poses[:, 3])) <= {1.0, -1.0})
        # A joint is sampled twice (each segment's ends): s never goes back by more than rounding.
        self.assertGreaterEqual(np.diff(poses[:, 4]).min(), -1e-12)
        self.assertAlmostEqual(poses[-1, 4], plan.length_m, places=9)
        steps = np.hypot(np.diff(poses[:, 0]), np.diff(poses[:, 1]))
        self.assertLessEqual(steps.max(), 0.1 + 1e-9)
        segments = plan.segments
        self.assertAlmostEqual(sum(s["length_m"] for s in segments), plan.length_m, places=9)
        self.assertEqual(sum(a["gear"] != b["gear"] for a, b in zip(segments, segments[1:])), plan.cusps)
        self.assertEqual(plan.metrics["cusps"], plan.cusps)
        self.assertEqual(plan.json["cusps"], plan.cusps)
        self.assertGreater(plan.duration_s, 0.0)
        self.assertGreater(plan.min_clearance_m, 0.0)

    def test_tpcap_file(self):
        plan = hp.plan(tpcap=tpcap_case(1), seed=3, k=2)
        self.assertEqual(plan.name, "Case1")
        self.check_path(plan, hp.read_tpcap(tpcap_case(1)))

    def test_plan_request_file_and_dicts(self):
        problem = slot_problem()
        plan = hp.plan(problem=problem, k=2)
        self.check_path(plan, problem)
        d = tempfile.mkdtemp(prefix="hypark_pymod_")
        try:
            path = os.path.join(d, "slot.pbtxt")
            problem.write(path)
            again = hp.plan(problem=path, k=2)
            self.assertEqual(without_wall_clock(again.json), without_wall_clock(plan.json))
        finally:
            shutil.rmtree(d)
        # A dict of Problem's arguments is a request too.
        as_dict = hp.plan(problem=dict(start=(0, 0, 0), goal=(12, 5.5, math.pi / 2), name="slot",
                                       obstacles=[o["points"] if o["kind"] == "polygon" else o
                                                  for o in problem.obstacles],
                                       bounds=problem.bounds), k=2)
        self.assertEqual(without_wall_clock(as_dict.json), without_wall_clock(plan.json))

    def test_example(self):
        plan = hp.plan(example="parallel", k=2)
        self.check_path(plan, hp.example("parallel"))
        # numpy scalars are numbers as Python's are (an integer dtype too); the plan is the same.
        again = hp.plan(example="parallel", k=np.int64(2), seed=np.uint8(1), w_cusp=None)
        self.assertEqual(without_wall_clock(again.json), without_wall_clock(plan.json))

    def test_numpy_integer_poses(self):
        problem = slot_problem(start=np.array([0, 0, 0]), bounds=np.array([-6, -6, 24, 10]))
        self.assertEqual(problem.start, (0.0, 0.0, 0.0))
        self.assertEqual(problem.bounds, (-6.0, -6.0, 24.0, 10.0))

    def test_trajectory_is_timed_at_the_step(self):
        plan = hp.plan(example="reverse-in", k=2)
        traj = plan.trajectory(dt_s=0.1)
        self.assertEqual(traj.shape[1], 7)
        np.testing.assert_allclose(np.diff(traj[:-1, 0]), 0.1, atol=1e-9)
        self.assertAlmostEqual(traj[-1, 0], plan.duration_s, places=6)
        self.assertAlmostEqual(traj[-1, 6], plan.length_m, places=6)
        self.assertEqual(traj[0, 4], 0.0)
        self.assertEqual(traj[-1, 4], 0.0)
        self.assertLessEqual(traj[:, 4].max(), 2.0 + 1e-9)  # the forward speed limit


class SameAsCommandLineTest(unittest.TestCase):
    """Same request and seed: every field of `hypark plan --json` but the wall clock is equal."""

    def test_tpcap_case(self):
        mine = hp.plan(tpcap=tpcap_case(2), seed=5, k=3, objective="shortest")
        theirs = cli_json("--tpcap", tpcap_case(2), "--seed", "5", "--k", "3", "--objective", "shortest")
        self.assertEqual(set(mine.json), set(theirs))
        self.assertEqual(without_wall_clock(mine.json), without_wall_clock(theirs))

    def test_example_with_defaults(self):
        mine = hp.plan(example="reverse-in", seed=7)
        theirs = cli_json("--example", "reverse-in", "--seed", "7")
        self.assertEqual(without_wall_clock(mine.json), without_wall_clock(theirs))
        # A different seed is a different plan (so the equality above is not a constant).
        other = hp.plan(example="reverse-in", seed=8)
        self.assertNotEqual(other.json["roadmap"], mine.json["roadmap"])

    def test_settings_reach_the_planner(self):
        mine = hp.plan(example="forward-in", k=1, threads=1, budget_ms=20000, w_cusp=3.5, min_stroke_m=0.2)
        theirs = cli_json("--example", "forward-in", "--k", "1", "--threads", "1", "--budget-ms", "20000",
                          "--w-cusp", "3.5", "--min-stroke-m", "0.2")
        self.assertEqual(without_wall_clock(mine.json), without_wall_clock(theirs))
        self.assertEqual(mine.json["k"], 1)
        self.assertNotIn("input_lengths_m", mine.json)  # plain C-PRM: no hybridization inputs


class RefusedAsTheCommandLineRefusesTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="hypark_pymod_err_")

    def tearDown(self):
        shutil.rmtree(self.dir)

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_bad_tpcap_file(self):
        path = self.write("Case99.csv", "0,0,0,10,0,0,1,3,0,0,1,0,abc,1\n")
        with self.assertRaises(hp.InputError) as e:
            hp.plan(tpcap=path)
        self.assertIsInstance(e.exception, ValueError)
        self.assertEqual(str(e.exception), cli_error("--tpcap", path))
        self.assertIn(path, str(e.exception))
        missing = os.path.join(self.dir, "missing.csv")
        with self.assertRaises(hp.InputError) as e:
            hp.read_tpcap(missing)
        self.assertEqual(str(e.exception), cli_error("--tpcap", missing))

    def test_nan_pose(self):
        with self.assertRaises(hp.InputError) as e:
            slot_problem(start=(float("nan"), 0.0, 0.0))
        self.assertEqual(str(e.exception), "slot: start (nan, 0, 0) is not finite")
        # The same request as a file: the command line's message, with the file for the name.
        path = self.write("nan.pbtxt", "start { x: nan y: 0 theta: 0 } goal { x: 12 y: 5.5 theta: 1.5 }\n")
        self.assertEqual(cli_error("--problem", path), path + ": start (nan, 0, 0) is not finite")
        with self.assertRaises(hp.InputError) as e:
            hp.plan(problem=path)
        self.assertEqual(str(e.exception), cli_error("--problem", path))

    def test_bad_shapes(self):
        bowtie = [(0.0, 3.0), (2.0, 5.0), (2.0, 3.0), (0.0, 5.0)]
        with self.assertRaises(hp.InputError) as e:
            slot_problem(obstacles=[bowtie])
        self.assertEqual(str(e.exception), "slot: world.obstacles[0]: is self-intersecting")
        with self.assertRaisesRegex(hp.InputError, r"^slot: obstacles\[0\] must be an N x 2 array, got shape \(2, 3\)"):
            slot_problem(obstacles=[np.zeros((2, 3))])
        with self.assertRaisesRegex(hp.InputError, "a WALL needs width_m > 0, got 0"):
            slot_problem(obstacles=[{"kind": "wall", "points": [(0, 3), (4, 3)]}])
        with self.assertRaisesRegex(hp.InputError, r"has no field \"witdh_m\""):
            slot_problem(obstacles=[{"kind": "wall", "points": [(0, 3), (4, 3)], "witdh_m": 0.2}])
        with self.assertRaisesRegex(hp.InputError, "goal .* is outside world.bounds"):
            slot_problem(goal=(30.0, 5.5, 0.0))
        with self.assertRaisesRegex(hp.InputError, "car.wheelbase_m must be a number, got str"):
            slot_problem(car={"wheelbase_m": "2.8"})

    def test_start_in_collision(self):
        blocked = slot_problem(start=(9.8, 6.0, math.pi / 2))
        with self.assertRaises(hp.NotSolvedError) as e:
            hp.plan(problem=blocked, k=1)
        self.assertEqual(e.exception.plan.status, "start_in_collision")
        path = os.path.join(self.dir, "blocked.pbtxt")
        blocked.write(path)
        r = hypark("plan", "--problem", path, "--k", "1")
        self.assertEqual(r.returncode, 2)
        self.assertEqual(str(e.exception), r.stdout.strip().replace("blocked:", "slot:", 1))
        # check=False: the outcome as a value.
        plan = hp.plan(problem=blocked, k=1, check=False)
        self.assertFalse(plan.solved)
        self.assertEqual(plan.poses().shape, (0, 5))
        self.assertIsNone(plan.json["min_clearance_m"])

    def test_settings(self):
        # The command line refuses these flag values; so does the module.
        for kwargs, message in [
            ({"k": 0}, "k must be in 1..64, got 0"),
            ({"threads": 65}, "threads must be in 1..64, got 65"),
            ({"budget_ms": -1.0}, "budget_ms must be > 0, got -1"),
            ({"objective": "fastest"}, "objective \"fastest\" is not one of"),
            ({"k": 2.5}, "k must be a whole number, got float 2.5"),
            ({"k": True}, "k must be a whole number, got bool True"),
            ({"seed": -1}, "seed must be in 0..18446744073709551615, got -1"),
        ]:
            with self.assertRaises(hp.InputError, msg=kwargs) as e:
                hp.plan(example="parallel", **kwargs)
            self.assertIn(message, str(e.exception))
        for flags, kwargs in [(("--k", "0"), {"k": 0}), (("--objective", "fastest"), {"objective": "fastest"})]:
            r = hypark("plan", "--example", "parallel", *flags)
            self.assertNotEqual(r.returncode, 0, flags)
        # A weight the command line accepts at parse time and refuses in validate(CostWeights): same message.
        with self.assertRaises(hp.InputError) as e:
            hp.plan(example="parallel", w_cusp=-1.0)
        self.assertEqual(str(e.exception), cli_error("--example", "parallel", "--w-cusp", "-1"))
        with self.assertRaisesRegex(TypeError, "unknown planner setting 'kk'"):
            hp.plan(example="parallel", kk=2)
        with self.assertRaisesRegex(TypeError, "exactly one of"):
            hp.plan(example="parallel", tpcap=tpcap_case(1))
        with self.assertRaises(hp.InputError) as e:
            hp.plan(example="diagonal")
        self.assertEqual(str(e.exception), cli_error("--example", "diagonal"))

    def test_cleaned_input_is_a_warning(self):
        # A repeated closing vertex: cleaned, said once, planned.
        with open(tpcap_case(1)) as f:
            path = self.write("Case98.csv", f.read())
        problem = hp.read_tpcap(path)
        self.assertEqual(problem.note, "")
        repeated = [o["points"] for o in problem.obstacles]
        repeated[0] = np.vstack([repeated[0], repeated[0][:1]])
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            plan = hp.plan(problem=dict(start=problem.start, goal=problem.goal, obstacles=repeated,
                                        bounds=problem.bounds, name="Case98"), k=1)
        self.assertEqual([str(w.message) for w in caught], ["Case98: 1 repeated vertex dropped in 1 polygon"])
        self.assertTrue(plan.solved)


class InterruptTest(unittest.TestCase):
    def test_ctrl_c_stops_a_plan(self):
        # 64 C-PRM runs on one thread: many seconds of planning, stopped after 1.5 s.
        code = ("import sys; sys.path.insert(0, %r)\nimport hypark\nprint('planning', flush=True)\n"
                "hypark.plan(tpcap=%r, k=64, threads=1)\nprint('finished', flush=True)\n" % (TOOLS, tpcap_case(3)))
        p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             env=env())
        self.assertEqual(p.stdout.readline().strip(), "planning")
        time.sleep(1.5)
        sent = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=120)
        self.assertLess(time.monotonic() - sent, 10.0)
        self.assertNotIn("finished", out)
        self.assertIn("KeyboardInterrupt", err)
        self.assertNotEqual(p.returncode, 0)


if __name__ == "__main__":
    unittest.main()
