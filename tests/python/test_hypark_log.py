"""Tests of tools/hypark_log.py and tools/log_to_lists.py on real logs written
by `hypark plan` and `hypark run` (sumo_scenarios/garage), checked against
what `hypark inspect --json` prints for the same log."""
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest
import warnings
import zlib

_HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(_HERE, "..", ".."))
TOOLS = os.path.join(REPO, "tools")
sys.path.insert(0, TOOLS)
import hypark_log  # noqa: E402
import log_to_lists  # noqa: E402

from google.protobuf import json_format  # noqa: E402


def hypark(*args):
    env = dict(os.environ)
    if "SUMO_HOME" not in env and os.path.isdir("/usr/share/sumo"):
        env["SUMO_HOME"] = "/usr/share/sumo"
    return subprocess.run([os.environ["HYPARK_BINARY"], *args], capture_output=True, text=True, env=env)


def varint_size(n):
    size = 1
    while n >= 0x80:
        n >>= 7
        size += 1
    return size


def record_ends(records):
    """The byte offset each record ends at, computed from the records alone
    (version-2 framing of one run: the magic, then size, CRC, bytes, CRC)."""
    ends, at = [], len(hypark_log.MAGIC)
    for r in records:
        at += varint_size(r.ByteSize()) + 4 + r.ByteSize() + 4
        ends.append(at)
    return ends


def number(v):
    """protobuf's JSON writes non-finite doubles as strings."""
    return float(v) if v in ("Infinity", "-Infinity", "NaN") else v


def pose(d, keys=("x", "y", "theta")):
    return {k: number(d[k]) for k in keys}


class PlanLogTest(unittest.TestCase):
    """A `hypark plan` log: a header and one plan."""

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="hypark_pylog_")
        cls.log = os.path.join(cls.dir, "parallel.log")
        r = hypark("plan", "--example", "parallel", "--k", "2", "--log", cls.log)
        assert r.returncode == 0, r.stderr
        with open(cls.log, "rb") as f:
            cls.data = f.read()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def write(self, name, data):
        path = os.path.join(self.dir, name)
        with open(path, "wb") as f:
            f.write(data)
        return path

    def test_reads_header_and_plan(self):
        log = hypark_log.read_log(self.log)
        self.assertFalse(log.truncated_tail)
        self.assertEqual(len(log.records), 2)
        self.assertEqual(log.records[0].header.format_version, 2)
        self.assertEqual(log.offsets, [len(hypark_log.MAGIC), record_ends(log.records)[0]])
        self.assertEqual(log.counts()["plan"], 1)
        plans = hypark_log.plans_as_lists(log)
        self.assertEqual(len(plans), 1)
        self.assertEqual(plans[0]["name"], "parallel")
        self.assertEqual(plans[0]["status"], "solved")
        self.assertGreater(len(plans[0]["segments"]), 0)
        self.assertAlmostEqual(sum(s[0] for s in plans[0]["segments"]), plans[0]["length_m"], places=9)
        lists = log_to_lists.to_lists(log)
        self.assertIsNone(lists["take_over"])
        self.assertIsNone(lists["outcome"])
        self.assertEqual(lists["steps"], [])
        self.assertEqual(lists["plans"][0]["status"], "solved")

    def test_a_cut_log_keeps_every_complete_record(self):
        # Cut inside the plan record at a spread of places, its prefix included.
        log = hypark_log.read_log(self.log)
        start_of_plan = record_ends(log.records)[0]
        last = len(self.data) - 1
        for cut in range(start_of_plan + 1, last, max(1, (last - start_of_plan) // 17)):
            cut_log = hypark_log.read_log(self.write("cut.log", self.data[:cut]))
            self.assertTrue(cut_log.truncated_tail, cut)
            self.assertIn("byte %d" % start_of_plan, cut_log.warning)
            self.assertEqual(len(cut_log.records), 1, cut)

    def test_a_version_1_log_still_reads_and_rewrites_as_version_2(self):
        # Written by hypark before format version 2 (kept in the fuzz corpus).
        v1 = os.path.join(REPO, "tests", "fuzz", "corpus", "log", "plan_parallel_k1.log")
        log = hypark_log.read_log(v1)
        self.assertEqual([r.WhichOneof("record") for r in log.records], ["header", "plan"])
        self.assertEqual(log.records[0].header.format_version, 1)
        self.assertFalse(log.truncated_tail)
        path = os.path.join(self.dir, "v2.log")
        hypark_log.write_log(path, log.records)
        with open(path, "rb") as f:
            self.assertEqual(f.read(8), hypark_log.MAGIC)
        again = hypark_log.read_log(path)
        self.assertEqual(again.records[0].header.format_version, 2)
        self.assertEqual(again.records[1], log.records[1])
        r = hypark("inspect", path)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("format 2", r.stdout)

    def test_garbage_and_future_versions_are_clear_errors(self):
        with self.assertRaisesRegex(hypark_log.LogError, "empty"):
            hypark_log.read_log(self.write("empty.log", b""))
        with self.assertRaisesRegex(hypark_log.LogError, "corrupt record at byte 0"):
            hypark_log.read_log(self.write("noise.log", bytes([5, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF]) * 3))
        with self.assertRaisesRegex(hypark_log.LogError, "no complete record"):
            hypark_log.read_log(self.write("short.log", self.data[:10]))
        with self.assertRaisesRegex(hypark_log.LogError, "cannot read"):
            hypark_log.read_log(os.path.join(self.dir, "missing.log"))
        future = hypark_log.hypark_pb2.LogRecord()
        future.header.format_version = 99
        body = future.SerializeToString()
        with self.assertRaisesRegex(hypark_log.LogError, "version 99 is newer"):
            hypark_log.read_log(self.write("future.log", bytes([len(body)]) + body))
        # A newer header later in the file (concatenated logs) is refused too.
        with self.assertRaisesRegex(hypark_log.LogError, "newer"):
            hypark_log.read_log(self.write("future2.log", self.data + hypark_log.MAGIC + hypark_log.frame_record(body)))
        with self.assertRaisesRegex(hypark_log.LogError, "version 3 is newer"):
            hypark_log.read_log(self.write("future3.log", b"HYPKLOG3" + self.data[8:]))
        world = hypark_log.hypark_pb2.LogRecord()
        world.world.t_s = 1.0
        body = world.SerializeToString()
        with self.assertRaisesRegex(hypark_log.LogError, "not a hypark log"):
            hypark_log.read_log(self.write("headless.log", bytes([len(body)]) + body))


class RunLogTest(unittest.TestCase):
    """A `hypark run` log of sumo_scenarios/garage (the ego backs out of its space and leaves)."""

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="hypark_pyrun_")
        cls.log = os.path.join(cls.dir, "garage.log")
        r = hypark("run", os.path.join(REPO, "sumo_scenarios", "garage"), "--log", cls.log)
        assert r.returncode == 0, r.stdout + r.stderr
        with open(cls.log, "rb") as f:
            cls.data = f.read()
        cls.records = hypark_log.read_log(cls.log).records
        r = hypark("inspect", "--json", cls.log)
        assert r.returncode == 0, r.stderr
        cls.json_lines = [json.loads(line) for line in r.stdout.splitlines()]

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def write(self, name, data):
        path = os.path.join(self.dir, name)
        with open(path, "wb") as f:
            f.write(data)
        return path

    def test_every_record_matches_hypark_inspect_json(self):
        self.assertEqual(len(self.records), len(self.json_lines))
        for i, (rec, line) in enumerate(zip(self.records, self.json_lines)):
            self.assertEqual(list(line), [rec.WhichOneof("record")], i)
            # hypark's C++ reader and this one see the same message, field for field.
            back = json_format.Parse(json.dumps(line), hypark_log.hypark_pb2.LogRecord())
            self.assertEqual(back, rec, i)

    def test_the_run_has_every_record_kind_in_order(self):
        log = hypark_log.read_log(self.log)
        counts = log.counts()
        self.assertEqual(set(counts), {"header", "world", "plan", "take_over", "trajectory", "step", "outcome"})
        for kind in ("header", "take_over", "outcome"):
            self.assertEqual(counts[kind], 1, kind)
        for kind in ("world", "plan", "trajectory"):
            self.assertGreaterEqual(counts[kind], 1, kind)
        self.assertGreater(counts["step"], 10)
        kinds = [r.WhichOneof("record") for r in log.records]
        self.assertEqual(kinds[0], "header")
        self.assertEqual(kinds[1], "take_over")
        self.assertEqual(kinds[-1], "outcome")
        self.assertLess(kinds.index("plan"), kinds.index("step"))

    def test_lists_match_hypark_inspect_json(self):
        run = log_to_lists.to_lists(hypark_log.read_log(self.log))
        json_steps = [line["step"] for line in self.json_lines if "step" in line]
        self.assertEqual(len(run["steps"]), len(json_steps))
        for mine, ref in zip(run["steps"], json_steps):
            self.assertEqual(mine["t"], number(ref["t_s"]))
            self.assertEqual(mine["commanded"], pose(ref["commanded"]))
            self.assertEqual(mine["reported"], pose(ref["reported"]))
            self.assertEqual(mine["reported_sumo"], pose(ref["reported_sumo"], ("x", "y", "angle_deg")))
            self.assertEqual(mine["speed_mps"], number(ref["speed_mps"]))
            self.assertEqual(mine["gear"], ref["gear"].lower())
            self.assertEqual(mine["holding"], ref["holding"])
            self.assertEqual(mine["events"], ref["events"])
            self.assertEqual(mine["nearby"], [n["id"] for n in ref["nearby"]])
            self.assertEqual(mine["sumo_driven"], ref["sumo_driven"])
            self.assertEqual(mine["arrived"], ref["arrived"])
        ref_outcome = next(line["outcome"] for line in self.json_lines if "outcome" in line)
        self.assertEqual(set(run["outcome"]), set(ref_outcome))
        for key, value in ref_outcome.items():
            self.assertEqual(run["outcome"][key], number(value), key)
        self.assertEqual(run["outcome"]["status"], "exited")
        # The outcome agrees with the steps it summarizes.
        self.assertEqual(run["outcome"]["steps"], sum(1 for s in run["steps"] if not s["sumo_driven"]))
        self.assertTrue(run["steps"][-1]["arrived"])
        self.assertIn("hand_back", [e for s in run["steps"] for e in s["events"]])

        ref_header = self.json_lines[0]["header"]
        self.assertEqual(run["header"]["scenario_name"], "garage")
        self.assertEqual(run["header"]["seed"], int(ref_header["seed"]))
        self.assertEqual(run["header"]["sumo_args"], ref_header["sumo_args"])
        ref_take_over = next(line["take_over"] for line in self.json_lines if "take_over" in line)
        self.assertEqual(run["take_over"]["t"], number(ref_take_over["t_s"]))
        self.assertEqual(run["take_over"]["goal"], pose(ref_take_over["goal"]))
        self.assertEqual(run["take_over"]["goal_description"], ref_take_over["goal_description"])
        ref_worlds = [line["world"] for line in self.json_lines if "world" in line]
        self.assertEqual([len(w["obstacles"]) for w in run["worlds"]], [len(w["obstacles"]) for w in ref_worlds])
        self.assertEqual([w["t"] for w in run["worlds"]], [number(w["t_s"]) for w in ref_worlds])
        ref_trajectories = [line["trajectory"] for line in self.json_lines if "trajectory" in line]
        self.assertEqual([len(t["points"]) for t in run["trajectories"]],
                         [len(t["points"]) for t in ref_trajectories])
        self.assertEqual([p["t"] for p in run["plans"]], [number(line["plan"]["t_s"])
                                                          for line in self.json_lines if "plan" in line])

    def test_a_cut_run_log_keeps_every_complete_record(self):
        ends = record_ends(self.records)
        self.assertEqual(ends[-1], len(self.data))
        n = len(self.data)
        cuts = sorted(set(list(range(ends[0] + 1, n, max(1, n // 23))) + [ends[5], ends[5] + 1, n - 1, ends[-2] + 1]))
        for cut in cuts:
            log = hypark_log.read_log(self.write("cut.log", self.data[:cut]))
            complete = sum(1 for e in ends if e <= cut)
            self.assertEqual(len(log.records), complete, cut)
            self.assertEqual(log.truncated_tail, cut not in ends, cut)
            self.assertEqual(log.records, self.records[:complete])
            if log.truncated_tail:
                self.assertIn("record at byte %d is truncated" % ends[complete - 1], log.warning)
        # iter_records yields the same and warns once at the end.
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            got = list(hypark_log.iter_records(self.write("cut.log", self.data[:n - 1])))
        self.assertEqual(got, self.records[:-1])
        self.assertEqual([w.category for w in caught], [hypark_log.TruncatedLogWarning])
        # A log cut before its outcome still converts, without one.
        run = log_to_lists.to_lists(hypark_log.read_log(self.write("cut.log", self.data[:n - 1])))
        self.assertIsNone(run["outcome"])
        self.assertTrue(run["truncated_tail"])

    def test_a_corrupt_record_names_its_byte_offset_like_hypark_does(self):
        ends = record_ends(self.records)
        k = len(ends) // 2  # a step record in the middle
        self.assertTrue(self.records[k].HasField("step"))
        start = ends[k - 1]
        body = start + varint_size(self.records[k].ByteSize()) + 4
        # Field number 0 is no valid tag: the bytes do not parse.
        bad = self.write("bad.log", self.data[:body] + b"\x00" + self.data[body + 1:])
        with self.assertRaisesRegex(hypark_log.LogError, "corrupt record at byte %d " % start):
            hypark_log.read_log(bad)
        r = hypark("inspect", bad)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("corrupt record at byte %d " % start, r.stderr)
        # An absurd size prefix (with a valid CRC of its own).
        prefix = b"\xff\xff\xff\xff\x0f"
        huge = self.write("huge.log", self.data[:start] + prefix + zlib.crc32(prefix).to_bytes(4, "little")
                          + self.data[start:])
        with self.assertRaisesRegex(hypark_log.LogError, "corrupt record at byte %d .*exceeds" % start):
            hypark_log.read_log(huge)
        # An empty record (size 0) holds no record kind.
        empty = self.write("zero.log", self.data[:start] + hypark_log.frame_record(b"") + self.data[start:])
        with self.assertRaisesRegex(hypark_log.LogError, "corrupt record at byte %d .no record kind" % start):
            hypark_log.read_log(empty)
        with self.assertRaises(hypark_log.LogError):
            list(hypark_log.iter_records(bad))

    def test_every_flipped_byte_of_the_middle_record_is_a_corrupt_record_at_its_offset(self):
        log = hypark_log.read_log(self.log)
        self.assertEqual(log.offsets, [len(hypark_log.MAGIC)] + record_ends(self.records)[:-1])
        k = len(self.records) // 2
        self.assertTrue(self.records[k].HasField("step"))
        start, end = log.offsets[k], log.offsets[k + 1]
        flipped = 0
        for i in range(start, end):
            for mask in (0x01, 0x80, 0xFF):
                data = bytearray(self.data)
                data[i] ^= mask
                path = self.write("flip.log", bytes(data))
                with self.assertRaisesRegex(hypark_log.LogError, r"^%s: corrupt record at byte %d \("
                                            % (re.escape(path), start), msg="byte %d ^ %d" % (i, mask)):
                    hypark_log.read_log(path)
                flipped += 1
        self.assertEqual(flipped, 3 * (end - start))

    def test_an_edited_rear_axle_pose_is_a_valid_log_that_replay_finds(self):
        # A user's edit through this module: valid checksums, a wrong value.
        records = [type(r).FromString(r.SerializeToString()) for r in self.records]
        steps = [r for r in records if r.HasField("step") and not r.step.sumo_driven]
        step = steps[len(steps) // 2]
        logged_x = step.step.reported.x
        step.step.reported.x = logged_x * 2
        path = os.path.join(self.dir, "edited.log")
        hypark_log.write_log(path, records)
        self.assertEqual(hypark_log.read_log(path).records, records)
        self.assertEqual(hypark("inspect", path).returncode, 0)
        r = hypark("replay", path)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertNotIn("reproduced", r.stdout)
        self.assertIn("reported.x: the log has %s" % repr(logged_x * 2), r.stdout)
        self.assertIn("t = ", r.stdout)
        # The unedited log reproduces.
        r = hypark("replay", self.log)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)

    def test_concatenated_runs_split_at_their_headers(self):
        log = hypark_log.read_log(self.write("twice.log", self.data + self.data))
        runs = log_to_lists.split_runs(log)
        self.assertEqual([len(r.records) for r in runs], [len(self.records)] * 2)
        with self.assertRaisesRegex(hypark_log.LogError, "2 runs"):
            log_to_lists.to_lists(log)

    def test_the_example_prints_plain_lists(self):
        r = subprocess.run([sys.executable, os.path.join(TOOLS, "log_to_lists.py"), self.log],
                           capture_output=True, text=True, env=dict(os.environ, PYTHONPATH=TOOLS))
        self.assertEqual(r.returncode, 0, r.stderr)
        docs = [json.loads(line) for line in r.stdout.splitlines()]
        self.assertEqual(len(docs), 1)
        doc = docs[0]
        self.assertEqual(doc["header"]["format_version"], 2)
        self.assertEqual(doc["plans"][0]["status"], "solved")
        self.assertEqual(len(doc["steps"]), sum(1 for line in self.json_lines if "step" in line))
        self.assertEqual(doc["outcome"]["status"], "exited")
        self.assertTrue(all(math.isfinite(s["t"]) for s in doc["steps"]))
        r = subprocess.run([sys.executable, os.path.join(TOOLS, "log_to_lists.py"), self.write("cut.log", self.data[:-1])],
                           capture_output=True, text=True, env=dict(os.environ, PYTHONPATH=TOOLS))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("warning: ", r.stderr)


if __name__ == "__main__":
    unittest.main()
