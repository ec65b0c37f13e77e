#!/usr/bin/env python3
"""Start-up time of the hypark command line: process wall time minus the
planner's own plan_ms, median of N starts (issue 18: at most 30 ms).

    tools/bench_startup.py [--build build] [--starts 20]

Times `hypark plan --example reverse-in --json` (wall minus plan_ms), and
`hypark inspect` and `hypark render` of that plan's log (wall: they plan
nothing); then the same plan through `hypark-sumo`, which loads libsumo, as
the comparison with a binary that links it, and /bin/true as the floor of a
process start on this machine. Also counts the shared libraries each loads
(LD_DEBUG=libs).
"""

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time


def children_cpu_s():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def timed(argv):
    """(wall ms, CPU ms, stdout) of one run; exits on failure. CPU time (user +
    system) does not grow when other work shares the cores; wall time does."""
    cpu_before = children_cpu_s()
    start = time.perf_counter()
    done = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wall_ms = (time.perf_counter() - start) * 1000.0
    cpu_ms = (children_cpu_s() - cpu_before) * 1000.0
    if done.returncode != 0:
        sys.exit(f"bench_startup: {' '.join(argv)} failed ({done.returncode}): {done.stderr.strip()}")
    return wall_ms, cpu_ms, done.stdout


def libraries_loaded(argv):
    """How many shared libraries the loader initialises for one run."""
    env = dict(os.environ, LD_DEBUG="libs")
    done = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env)
    return sum(1 for line in done.stderr.splitlines() if "calling init:" in line)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default="build", help="the build folder (default: build)")
    parser.add_argument("--starts", type=int, default=20, help="starts per command (default: 20)")
    args = parser.parse_args()
    front = os.path.join(args.build, "hypark")
    full = os.path.join(args.build, "hypark-sumo")
    with tempfile.TemporaryDirectory() as scratch:
        log = os.path.join(scratch, "plan.log")
        svg = os.path.join(scratch, "plan.svg")
        plan = ["plan", "--example", "reverse-in", "--json"]
        timed([front] + plan + ["--log", log])
        rows = []
        for label, binary, command, plans in [
            ("/bin/true (the machine's floor)", "/bin/true", [], False),
            ("hypark plan", front, plan, True),
            ("hypark inspect", front, ["inspect", log], False),
            ("hypark render --svg", front, ["render", log, "--svg", svg], False),
            ("hypark-sumo plan (loads libsumo)", full, plan, True),
        ]:
            startups, cpus = [], []
            for _ in range(args.starts):
                wall_ms, cpu_ms, out = timed([binary] + command)
                plan_ms = json.loads(out)["plan_ms"] if plans else 0.0
                startups.append(wall_ms - plan_ms)
                cpus.append(cpu_ms)
            rows.append((label, statistics.median(startups), max(startups), statistics.median(cpus),
                         libraries_loaded([binary] + command)))
    print(f"start-up: process wall time minus plan_ms, {args.starts} starts each (load {os.getloadavg()[0]:.1f})")
    print(f"{'command':<36} {'median ms':>10} {'max ms':>8} {'CPU ms':>8} {'libraries':>10}")
    for label, median_ms, max_ms, cpu_ms, libraries in rows:
        print(f"{label:<36} {median_ms:>10.1f} {max_ms:>8.1f} {cpu_ms:>8.1f} {libraries:>10}")
    print("(CPU ms: user + system time of the whole process, the planning included)")


if __name__ == "__main__":
    main()
