"""tools/examples/traci_park.py end to end: SUMO's Python TraCI runs the
shipped scenarios, the hypark module plans, moveToXY drives the ego into the
goal lot."""
import json
import os
import subprocess
import sys
import unittest

from hypark_python_env import SCENARIOS, TOOLS, env

EXAMPLE = os.path.join(TOOLS, "examples", "traci_park.py")


def run_example(*args):
    return subprocess.run([sys.executable, EXAMPLE, *args], capture_output=True, text=True, env=env(), timeout=600)


class TraciParkTest(unittest.TestCase):
    def check_parked(self, scenario):
        r = run_example(os.path.join(SCENARIOS, scenario))
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        report = json.loads(r.stdout.strip().splitlines()[-1])
        self.assertTrue(report["parked"], report)
        self.assertEqual(report["status"], "solved")
        self.assertLessEqual(report["final_pos_err_m"], 0.05)
        self.assertLessEqual(report["final_heading_err_deg"], 0.5)
        # One step per trajectory sample: the simulation ran the whole maneuver.
        self.assertGreater(report["steps"], 10)
        self.assertGreater(report["length_m"], 5.0)
        self.assertEqual(report["sumo_collisions"], 0)
        return report

    def test_perpendicular_lot_reverse_in(self):
        report = self.check_parked("perpendicular_lot")
        self.assertEqual(report["scenario"], "perpendicular_lot")
        self.assertGreaterEqual(report["cusps"], 1)  # reversing in from the aisle
        # through_1 comes down the aisle during the maneuver: it was held, not driven into the ego.
        self.assertEqual(report["vehicles_held"], 1)

    def test_angled_lot_forward_in(self):
        self.check_parked("angled_lot")

    def test_a_scenario_it_cannot_run_is_one_line(self):
        r = run_example(os.path.join(SCENARIOS, "garage"))  # park out: hypark run's job
        self.assertEqual(r.returncode, 1)
        self.assertRegex(r.stderr.strip(), r"^traci_park.py: .*scenario.pbtxt: this example parks in \(park_in\)")


if __name__ == "__main__":
    unittest.main()
