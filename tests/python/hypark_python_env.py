"""What the tests of tests/python share: the repository, the hypark binary and
the module (paths from the environment ctest sets, see src/python/python_module.cmake)."""
import os
import subprocess
import sys

_HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(_HERE, "..", ".."))
TOOLS = os.path.join(REPO, "tools")
SCENARIOS = os.path.join(REPO, "sumo_scenarios")
TPCAP_DIR = os.environ.get("HYPARK_TPCAP_DIR", os.path.join(REPO, "..", "shared", "benchmarks", "tpcap"))
sys.path.insert(0, TOOLS)


def env():
    e = dict(os.environ)
    e.setdefault("SUMO_HOME", "/usr/share/sumo")
    return e


def hypark(*args):
    """Runs the hypark binary; the CompletedProcess."""
    return subprocess.run([os.environ["HYPARK_BINARY"], *args], capture_output=True, text=True, env=env())


def tpcap_case(n):
    return os.path.join(TPCAP_DIR, "Case%d.csv" % n)
