"""Start-up cost of the command line.

Measures the CPU time (user + system, from ``getrusage(RUSAGE_CHILDREN)`` around each child,
so that the children's own children count too) of fresh Python processes, interleaved round by
round so that a busy machine slows them alike:

- ``simulate``: ``sms-mj simulate --model sdof --fn-hz 2 --zeta 0.3 --pulse half-sine
  --peak-g 4 --duration-ms 200 --json`` (run as ``python -m sms_mj``);
- ``floor``: ``python -c "import numpy, mujoco"``, what it is compared with;
- ``help``: ``sms-mj --help``;
- ``jit_floor`` (for reading the ratio, not in it): numpy, MuJoCo and scipy.optimize imported
  and one cached numba function called: what a run costs that loads numba (numba's first
  call loads its CPU target, which imports scipy.linalg) and scipy's solvers.  The
  simulation's short run loads neither (``sms_mj._kernels``, ``sms_mj.engine.passive``).

The children keep their bytecode in a temporary folder (``PYTHONPYCACHEPREFIX``), as an
installed package does, whatever ``PYTHONDONTWRITEBYTECODE`` says.  One warm-up round (it
also fills numba's on-disk cache) is followed by ``ROUNDS`` measured ones; the minimum of
each is kept (other load on the machine only adds time).  Last line: ``startup_ratio`` =
simulate / floor (goal ≤ 2.0) and ``help_cpu_s`` = the help's CPU seconds (goal < 0.3).
"""
from __future__ import annotations

import os
import resource
import statistics
import subprocess
import sys
import tempfile

ROUNDS = 5
PY = sys.executable
RUNS = {
    "simulate": [PY, "-m", "sms_mj", "simulate", "--model", "sdof", "--fn-hz", "2", "--zeta", "0.3",
                 "--pulse", "half-sine", "--peak-g", "4", "--duration-ms", "200", "--json"],
    "floor": [PY, "-c", "import numpy, mujoco"],
    "help": [PY, "-m", "sms_mj", "--help"],
}
JIT_MODULE = """from numba import njit


@njit(cache=True)
def total(x):
    s = 0.0
    for v in x:
        s += v
    return s
"""


def cpu_s(argv, env):
    """CPU seconds (user + system) of one child process running ``argv`` to its end."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(argv, check=True, stdout=subprocess.DEVNULL, env=env)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main():
    with tempfile.TemporaryDirectory(prefix="sms-mj-startup-") as pyc:
        env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
        env["PYTHONPYCACHEPREFIX"] = pyc
        with open(os.path.join(pyc, "startup_jit.py"), "w") as f:
            f.write(JIT_MODULE)
        runs = dict(RUNS, jit_floor=[PY, "-c", f"import sys; sys.path.insert(0, {pyc!r}); import numpy as np, mujoco, "
                                               "scipy.optimize, startup_jit; startup_jit.total(np.ones(3))"])
        times = {name: [] for name in runs}
        for r in range(ROUNDS + 1):
            for name, argv in runs.items():
                t = cpu_s(argv, env)
                if r:  # the first round warms the caches
                    times[name].append(t)
    best = {k: min(v) for k, v in times.items()}
    for k, v in times.items():
        print(f"{k}: min {best[k]:.3f} s CPU (median {statistics.median(v):.3f}, max {max(v):.3f}) of {ROUNDS} runs")
    print(f"jit_floor / floor = {best['jit_floor'] / best['floor']:.2f} (what a path that loads numba and scipy costs)")
    print(f"startup_ratio={best['simulate'] / best['floor']:.2f} help_cpu_s={best['help']:.3f}")


if __name__ == "__main__":
    main()
