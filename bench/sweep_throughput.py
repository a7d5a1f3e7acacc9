"""Sweep throughput of the reference and the adaptive time-step path, side by side.

The seat and sea are the default sweep's (``sms_mj/data/default-sweep.toml``: seat A with the
gas spring at 50, 100 and 150 %, 70 kg, FRISC at 35 kn in H1/3 = 1 m), 300 s of sea per run.
In this process, into fresh directories: the reference and the adaptive path on one worker,
run by run in turn (reference, adaptive, then the next run: the machine's speed drifts over
tens of seconds, and taking the two paths in turn puts each run's pair in the same
stretch), then the default sweep itself (600 s per run) with the adaptive path
(``run_sweep``) on one worker and on all cores in turn, the sequence 1, n, 1, n, …, 1 with
five sweeps on n workers: the parallel efficiency is the median of the five (the mean wall
clock of the one-worker sweeps just before and after, over n times the n-worker one, so
that a drift of the machine's speed over those seconds cancels to first order; single
pairs on this shared machine read 0.75–1.25 within one bench run).  Each fresh worker's first run pays about
0.15 s for its copy-on-write page faults (13 000 pages of the forked process, measured),
a share of a short sweep that a long one does not have.  Per impact
(matched by run and impact number) the seat peak and the extreme spring length of the two
paths are compared; an impact passes at 1 % on the peak (or 0.05 g where that is larger)
and 0.5 mm on the length, with the same bottoming count.
Peak memory: the largest resident set of this process and its workers (ru_maxrss).
The one-worker paths run in this process; each is timed by wall clock and by this process's
CPU time (a core-second is a second of CPU; on this shared virtual machine both drift: the
reference path read 37.8–44.9 s of CPU over three runs of this bench taken one path after
the other).
Last line: impacts_per_core_s (adaptive, one worker, per CPU second), parallel_efficiency
(adaptive, wall clock: impacts/s on N workers over N × one worker's, the median of five),
speedup_vs_reference (one worker each, CPU seconds), and the worst per-impact differences.
"""
from __future__ import annotations

import os
import resource
import tempfile
import time
import tomllib
from pathlib import Path

from sms_mj import sweep

PAIRS = 5  # (one worker, all workers) sweeps taken in turn for the parallel efficiency
EFF_DURATION_S = 600.0  # s of sea per run there: the default sweep's own


def spec(duration_s=300.0):
    d = tomllib.loads(sweep.DEFAULT_SWEEP.read_text())
    return sweep.parse({**d, "duration_s": duration_s, "seed": 11}, "bench")


def one_worker(s, outs):
    """Each run of the sweep on one worker in this process (the executor of
    ``run_sweep(workers=1)``), the paths ``outs`` ({stepping: folder}) in turn run by run.
    Returns {stepping: {impacts, runs, wall_s, cpu_s}}, each folder gathered as
    ``run_sweep`` gathers it (``impacts.parquet``)."""
    from sms_mj.sweep.execute import SerialExecutor, execute
    from sms_mj.sweep.results import gather

    tally = {m: {"impacts": 0, "runs": 0, "wall_s": 0.0, "cpu_s": 0.0} for m in outs}
    for run in s["runs"]:
        for mode, out in outs.items():
            w0, c0 = time.perf_counter(), time.process_time()
            n = execute({**s, "stepping": mode}, out, [run], SerialExecutor(), in_flight=1)
            t = tally[mode]
            t["wall_s"] += time.perf_counter() - w0
            t["cpu_s"] += time.process_time() - c0
            t["impacts"] += n
            t["runs"] += 1
    for mode, out in outs.items():
        gather({**s, "stepping": mode}, out, tally[mode]["wall_s"], tally[mode]["runs"], tally[mode]["impacts"])
    return tally


def main():
    import pyarrow.parquet as pq

    s = spec()
    n = os.cpu_count() or 1
    with tempfile.TemporaryDirectory() as d:
        for mode in ("reference", "adaptive"):  # warm-up: numba, the first MuJoCo compile, rest states
            sweep.run_one({**s, "stepping": mode}, s["runs"][0])
        one = one_worker(s, {"reference": Path(d) / "ref", "adaptive": Path(d) / "ada"})
        ref, ada = one["reference"], one["adaptive"]
        # parallel efficiency: the adaptive sweep on one worker and on all n, in turn, PAIRS times
        full = spec(EFF_DURATION_S)

        def wall(k, w):
            return sweep.run_sweep(full, Path(d) / f"eff{k}-{w}", workers=w, progress=False,
                                   stepping="adaptive")["wall_s"]
        ones, alls = [wall(0, 1)], []
        for k in range(PAIRS):  # 1, n, 1, n, …, 1: each n-worker sweep between two one-worker ones
            alls.append(wall(k, n))
            ones.append(wall(k + 1, 1))
        pairs = [(0.5 * (ones[k] + ones[k + 1]), alls[k]) for k in range(PAIRS)]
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
    c_ref, c_ada = ref["impacts"] / ref["cpu_s"], ada["impacts"] / ada["cpu_s"]  # per CPU second
    effs = sorted(w1 / (n * wn) for w1, wn in pairs)
    eff = effs[len(effs) // 2]  # the median pair
    w_ref, w_ada = ref["impacts"] / ref["wall_s"], ada["impacts"] / ada["wall_s"]
    mem = max(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
    print(f"{ref['impacts']} impacts in {ref['runs']} runs of 300 s; one worker: reference {ref['cpu_s']:.2f} s of CPU, "
          f"{ref['wall_s']:.2f} s of wall clock ({c_ref:.2f} impacts per core-second), adaptive {ada['cpu_s']:.2f} s of "
          f"CPU, {ada['wall_s']:.2f} s of wall clock ({c_ada:.2f}); speedup {c_ada / c_ref:.2f} by CPU time, "
          f"{w_ada / w_ref:.2f} by wall clock")
    print(f"the default sweep ({EFF_DURATION_S:g} s per run), adaptive on 1 and {n} workers, in turn: "
          + ", ".join(f"{w1:.2f} / {wn:.2f} s" for w1, wn in zip(ones, alls)) + f", {ones[-1]:.2f} s"
          + f" of wall clock (parallel efficiency {', '.join(f'{e:.3f}' for e in effs)}, sorted); "
          f"peak memory {mem / 1024:.0f} MiB")
    print(f"per impact: {fails} of {len(rows['ref'])} outside 1 % / 0.05 g and 0.5 mm; bottoming counts equal on "
          f"{bottoming_same} of {len(rows['ref'])}")
    print(f"impacts_per_core_s={c_ada:.2f} parallel_efficiency={eff:.3f} "
          f"speedup_vs_reference={c_ada / c_ref:.2f} worst_peak_diff_pct={worst_pk:.3f} worst_length_diff_mm={worst_len:.4f}")


if __name__ == "__main__":
    main()
