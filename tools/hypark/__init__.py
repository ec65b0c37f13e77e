"""hypark from Python: plan car maneuvers (C-PRM with path hybridization)
and read hypark's logs into pandas DataFrames.

    import sys; sys.path.insert(0, "tools")     # the folder holding this package
    import hypark
    plan = hypark.plan(tpcap="Case1.csv", seed=1)            # or problem="request.pbtxt", example="reverse-in"
    plan = hypark.plan(problem=hypark.Problem(start=(0, 0, 0), goal=(12, 3, 0),
                                              obstacles=[[(4, -3), (8, -3), (8, -1), (4, -1)]]))
    plan.status, plan.length_m, plan.cusps, plan.duration_s, plan.cost
    plan.poses(step_m=0.1)       # numpy N x 5: x, y, theta, gear, s (rear axle, metres, radians)
    plan.segments                # [{"x", "y", "theta", "length_m", "curvature", "gear"}, ...]
    plan.json                    # the fields of `hypark plan --json`

The planner is the compiled module _hypark (src/python, built by CMake into
build/python); $HYPARK_PYTHON_MODULE_DIR names another folder to load it
from. Use Debian's /usr/bin/python3, the interpreter it is built for.
hypark.frames reads logs into DataFrames (it needs python3-pandas).
"""
import json as _json
import os as _os
import sys as _sys

try:
    from . import _hypark  # installed next to this file
except ImportError:
    _here = _os.path.dirname(_os.path.abspath(__file__))
    _dir = _os.environ.get("HYPARK_PYTHON_MODULE_DIR", _os.path.join(_here, "..", "..", "build", "python"))
    _sys.path.insert(0, _dir)
    try:
        import _hypark  # noqa: E402
    except ImportError as e:  # pragma: no cover - a setup problem
        raise ImportError("hypark: cannot import the compiled module _hypark from %s (%s); build hypark "
                          "(cmake --build build builds build/python/_hypark*.so) or set HYPARK_PYTHON_MODULE_DIR, "
                          "and run Debian's /usr/bin/python3" % (_dir, e)) from None
    finally:
        del _sys.path[0]

import warnings as _warnings

__version__ = _hypark.__version__
InputError = _hypark.InputError
Problem = _hypark.Problem
Plan = _hypark.Plan
TrajectoryLimits = _hypark.TrajectoryLimits
read_tpcap = _hypark.read_tpcap
read_problem = _hypark.read_problem
example = _hypark.example
example_names = _hypark.example_names
planner_setting_names = _hypark.planner_setting_names


class NotSolvedError(RuntimeError):
    """The request was fine but no maneuver was found (start or goal in
    collision, no path, budget spent): `hypark plan` exits 2 for it. The
    message is the line `hypark plan` prints; `plan` is the Plan itself."""

    def __init__(self, plan):
        super().__init__(plan.summary)
        self.plan = plan


class CleanedInputWarning(UserWarning):
    """A reader dropped repeated vertices (`hypark plan` says so on stderr and plans on)."""


def _json_of(plan):
    return _json.loads(plan.json_line)


Plan.json = property(_json_of, doc="The fields of `hypark plan --json` as a dict (plan_ms and timings_ms are wall clock).")


def _request(problem, tpcap, example_name):
    given = [v for v in (problem, tpcap, example_name) if v is not None]
    if len(given) != 1:
        raise TypeError("plan() takes exactly one of problem=, tpcap= and example= (as `hypark plan` takes one "
                        "of --problem, --tpcap and --example), got %d" % len(given))
    if tpcap is not None:
        request = read_tpcap(_os.fspath(tpcap))
    elif example_name is not None:
        request = example(example_name)
    elif isinstance(problem, Problem):
        request = problem
    elif isinstance(problem, dict):
        request = Problem(**problem)
    else:
        request = read_problem(_os.fspath(problem))
    if request.note:
        _warnings.warn(request.note, CleanedInputWarning, stacklevel=3)
    return request


def plan(problem=None, *, tpcap=None, example=None, seed=1, check=True, **settings):
    """Plans one request, as `hypark plan` does, and returns the Plan.

    The request is one of: problem= a Problem, a dict of Problem's arguments
    or the path of a plan-request file (--problem); tpcap= a TPCAP case file
    (--tpcap); example= a built-in example's name (--example). seed and the
    planner settings are the flags of `hypark plan` ('-' as '_': k, threads,
    budget_ms, objective, w_time, ..., see planner_setting_names()); an unset
    one keeps the planner's default. The same request and seed give the same
    plan as the command line.

    Broken input raises InputError (a ValueError) with the message `hypark
    plan` prints after "hypark plan: ". A plan that is not solved raises
    NotSolvedError unless check=False, which returns it (plan.solved False,
    plan.status and plan.reason say why)."""
    result = _hypark.plan(_request(problem, tpcap, example), seed=seed, **settings)
    if check and not result.solved:
        raise NotSolvedError(result)
    return result


__all__ = ["CleanedInputWarning", "InputError", "NotSolvedError", "Plan", "Problem", "TrajectoryLimits",
           "example", "example_names", "plan", "planner_setting_names", "read_problem", "read_tpcap"]
