"""Runs the examples of README.md's "From Python" section as a newcomer
would: in a folder laid out like the repository (tools/, sumo_scenarios/ and
build/ linked in), each ```sh block with bash and each ```python block with
/usr/bin/python3, in order, with no hypark paths in the environment, so the
defaults the README relies on are the ones tested."""
import os
import re
import shutil
import subprocess
import tempfile
import unittest

from hypark_python_env import REPO

SECTION = "### From Python"


def section_blocks():
    """(kind, code) of each ```sh and ```python block of the section, its #### subsections included."""
    with open(os.path.join(REPO, "README.md")) as f:
        lines = f.read().splitlines(keepends=True)
    blocks, inside, fence = [], False, None
    for line in lines:
        if not inside:
            inside = line.rstrip("\n") == SECTION
            continue
        if fence is None and re.match(r"#{1,3} ", line):
            break  # the next section
        if fence is None and line.startswith("```"):
            fence = (line[3:].strip(), [])
        elif fence is not None and line.startswith("```"):
            if fence[0] in ("sh", "python"):
                blocks.append((fence[0], "".join(fence[1])))
            fence = None
        elif fence is not None:
            fence[1].append(line)
    return blocks


class ReadmeFromPythonTest(unittest.TestCase):
    def test_every_example_runs(self):
        blocks = section_blocks()
        self.assertGreaterEqual(sum(kind == "python" for kind, _ in blocks), 3)
        self.assertGreaterEqual(sum(kind == "sh" for kind, _ in blocks), 2)
        d = tempfile.mkdtemp(prefix="hypark_readme_")
        try:
            os.symlink(os.path.join(REPO, "tools"), os.path.join(d, "tools"))
            os.symlink(os.path.join(REPO, "sumo_scenarios"), os.path.join(d, "sumo_scenarios"))
            os.symlink(os.environ["HYPARK_BUILD_DIR"], os.path.join(d, "build"))
            env = {k: v for k, v in os.environ.items()
                   if k not in ("HYPARK_PYTHON_MODULE_DIR", "HYPARK_PROTO_PY", "PYTHONPATH")}
            env.setdefault("SUMO_HOME", "/usr/share/sumo")
            for i, (kind, code) in enumerate(blocks):
                command = ["bash", "-euo", "pipefail", "-c", code] if kind == "sh" else ["/usr/bin/python3", "-c", code]
                r = subprocess.run(command, cwd=d, env=env, capture_output=True, text=True, timeout=600)
                self.assertEqual(r.returncode, 0, "block %d (%s):\n%s\n%s%s" % (i, kind, code, r.stdout, r.stderr))
                if kind == "python":
                    self.assertTrue(r.stdout.strip(), "block %d printed nothing" % i)
        finally:
            shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    unittest.main()
