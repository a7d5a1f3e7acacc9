"""Sweep throughput of the reference and the adaptive time-step path, side by side.

The seat and sea are the default sweep's (``sms_mj/data/default-sweep.toml``: seat A with the
gas spring at 50, 100 and 150 %, 70 kg, FRISC at 35 kn in H1/3 = 1 m), 300 s of sea per run.
In this process, one after the other into fresh directories: the reference path on one
worker, the adaptive path on one worker, and the adaptive path on all cores.  Per impact
(matched by run and impact number) the seat peak and the extreme spring length of the two
paths are compared; an impact passes at 1 % on the peak (or 0.05 g where that is larger)
and 0.5 mm on the length, with the same bottoming count.
Peak memory: the largest resident set of this process and its workers (ru_maxrss).
Last line: impacts_per_core_s (adaptive, one worker), parallel_efficiency (adaptive: impacts/s
on N workers over N × one worker's), speedup_vs_reference (one worker each), and the worst
per-impact differences.
"""
from __future__ import annotations

import os
import resource
import tempfile
import tomllib
from pathlib import Path

from sms_mj import sweep


def spec():
    d = tomllib.loads(sweep.DEFAULT_SWEEP.read_text())
    return sweep.parse({**d, "duration_s": 300.0, "seed": 11}, "bench")


def main():
    import pyarrow.parquet as pq

    s = spec()
    n = os.cpu_count() or 1
    with tempfile.TemporaryDirectory() as d:
        for mode in ("reference", "adaptive"):  # warm-up: numba, the first MuJoCo compile, rest states
            sweep.run_one({**s, "stepping": mode}, s["runs"][0])
        ref = sweep.run_sweep(s, Path(d) / "ref", workers=1, progress=False, stepping="reference")
        ada = sweep.run_sweep(s, Path(d) / "ada", workers=1, progress=False, stepping="adaptive")
        many = sweep.run_sweep(s, Path(d) / "many", workers=n, progress=False, stepping="adaptive")
        rows = {m: {(r["run"], r["impact"]): r for r in pq.read_table(Path(d) / m / "impacts.parquet").to_pylist()}
                for m in ("ref", "ada")}
    worst_pk = worst_len = 0.0
    fails = bottoming_same = 0
    for key, a in rows["ref"].items():
        b = rows["ada"][key]
        dpk = abs(b["seat_peak_g"] - a["seat_peak_g"])
        dl = 1e3 * max(abs(b["min_spring_length_m"] - a["min_spring_length_m"]),
                       abs(b["max_spring_length_m"] - a["max_spring_length_m"]))
        worst_pk = max(worst_pk, 100 * dpk / a["seat_peak_g"])
        worst_len = max(worst_len, dl)
        bottoming_same += a["bottoming_events"] == b["bottoming_events"]
        fails += not (dpk <= max(0.01 * a["seat_peak_g"], 0.05) and dl <= 0.5)
    r_ref, r_ada, r_many = ref["impacts_per_s"], ada["impacts_per_s"], many["impacts_per_s"]
    mem = max(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
    print(f"{ref['impacts']} impacts in {ref['runs']} runs of 300 s; one worker: reference {ref['wall_s']:.2f} s "
          f"({r_ref:.2f} impacts/s), adaptive {ada['wall_s']:.2f} s ({r_ada:.2f} impacts/s); adaptive on {n} workers "
          f"{many['wall_s']:.2f} s ({r_many:.2f} impacts/s); peak memory {mem / 1024:.0f} MiB")
    print(f"per impact: {fails} of {len(rows['ref'])} outside 1 % / 0.05 g and 0.5 mm; bottoming counts equal on "
          f"{bottoming_same} of {len(rows['ref'])}")
    print(f"impacts_per_core_s={r_ada:.2f} parallel_efficiency={r_many / (n * r_ada):.3f} "
          f"speedup_vs_reference={r_ada / r_ref:.2f} worst_peak_diff_pct={worst_pk:.3f} worst_length_diff_mm={worst_len:.4f}")


if __name__ == "__main__":
    main()
