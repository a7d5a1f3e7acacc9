"""Sweep throughput: impacts simulated per second on 1 worker and on all local cores.

The seat is the ``sdof`` model (seat A with the gas spring is not in the library yet), the
sea state frisc at 35 kn in H1/3 = 1 m, 8 runs of 60 s sea time each (2 settings × 4
repeats).  Both sweeps run in this process, one after the other, into fresh directories.
Peak memory: the largest resident set of this process and its workers (ru_maxrss).
Last line: impacts_per_core_s = impacts/s on one worker; parallel_efficiency =
(impacts/s on N workers) / (N × impacts/s on one).
"""
from __future__ import annotations

import os
import resource
import tempfile
from pathlib import Path

from sms_mj import sweep

SPEC = {"schema": sweep.SCHEMA, "model": "sdof", "duration_s": 60.0, "seed": 11, "repeats": 4,
        "params": {"fn_hz": [1.5, 2.5]}, "sea": {"craft": "frisc", "speed_kn": 35.0, "hs_m": 1.0}}


def main():
    spec = sweep.parse(SPEC, "bench")
    n = os.cpu_count() or 1
    with tempfile.TemporaryDirectory() as d:
        sweep.run_one(spec, spec["runs"][0])  # warm-up: numba compile, first MuJoCo compile
        one = sweep.run_sweep(spec, Path(d) / "one", workers=1, progress=False)
        many = sweep.run_sweep(spec, Path(d) / "many", workers=n, progress=False)
    r1, rn = one["impacts_per_s"], many["impacts_per_s"]
    mem = max(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
    print(f"{one['impacts']} impacts in {one['runs']} runs; 1 worker: {one['wall_s']:.2f} s ({r1:.1f} impacts/s); "
          f"{n} workers: {many['wall_s']:.2f} s ({rn:.1f} impacts/s); peak memory {mem / 1024:.0f} MiB")
    print(f"impacts_per_core_s={r1:.2f} parallel_efficiency={rn / (n * r1):.3f}")


if __name__ == "__main__":
    main()
