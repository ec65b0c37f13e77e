"""Tests of tools/hypark_log.py on a real log written by `hypark plan`."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import hypark_log  # noqa: E402


class HyparkLogTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="hypark_pylog_")
        cls.log = os.path.join(cls.dir, "parallel.log")
        subprocess.run([os.environ["HYPARK_BINARY"], "plan", "--example", "parallel", "--k", "2", "--log", cls.log],
                       check=True, stdout=subprocess.DEVNULL)
        with open(cls.log, "rb") as f:
            cls.data = f.read()

    def write(self, name, data):
        path = os.path.join(self.dir, name)
        with open(path, "wb") as f:
            f.write(data)
        return path

    def test_reads_header_and_plan(self):
        log = hypark_log.read_log(self.log)
        self.assertFalse(log.truncated_tail)
        self.assertEqual(len(log.records), 2)
        self.assertEqual(log.records[0].header.format_version, 1)
        plans = hypark_log.plans_as_lists(log)
        self.assertEqual(len(plans), 1)
        self.assertEqual(plans[0]["name"], "parallel")
        self.assertEqual(plans[0]["status"], "solved")
        self.assertGreater(len(plans[0]["segments"]), 0)
        self.assertAlmostEqual(sum(s[0] for s in plans[0]["segments"]), plans[0]["length_m"], places=9)

    def test_a_cut_log_keeps_every_complete_record(self):
        # The plan record starts after the header (its bytes and a 1–2 byte
        # size prefix); cut inside it at a spread of places, its prefix included.
        log = hypark_log.read_log(self.log)
        header_size = log.records[0].ByteSize()
        start_of_plan = header_size + 1 + (header_size >= 128)
        last = len(self.data) - 1
        for cut in range(start_of_plan + 1, last, max(1, (last - start_of_plan) // 17)):
            cut_log = hypark_log.read_log(self.write("cut.log", self.data[:cut]))
            self.assertTrue(cut_log.truncated_tail, cut)
            self.assertEqual(len(cut_log.records), 1, cut)

    def test_garbage_and_future_versions_are_clear_errors(self):
        with self.assertRaises(hypark_log.LogError):
            hypark_log.read_log(self.write("empty.log", b""))
        with self.assertRaises(hypark_log.LogError):
            hypark_log.read_log(self.write("noise.log", bytes([5, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF]) * 3))
        future = hypark_log.hypark_pb2.LogRecord()
        future.header.format_version = 99
        body = future.SerializeToString()
        with self.assertRaisesRegex(hypark_log.LogError, "newer"):
            hypark_log.read_log(self.write("future.log", bytes([len(body)]) + body))

    def test_the_example_prints_plain_lists(self):
        tools = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools")
        out = subprocess.run([sys.executable, os.path.join(tools, "log_to_lists.py"), self.log], check=True,
                             capture_output=True, text=True, env=dict(os.environ, PYTHONPATH=tools)).stdout
        doc = json.loads(out)
        self.assertEqual(doc["format_version"], 1)
        self.assertEqual(doc["plans"][0]["status"], "solved")


if __name__ == "__main__":
    unittest.main()
