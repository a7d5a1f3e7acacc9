"""Sweep throughput of the reference and the adaptive time-step path, side by side.

The seat and sea are the default sweep's (``sms_mj/data/default-sweep.toml``: seat A with the
gas spring at 50, 100 and 150 %, 70 kg, FRISC at 30 kn in H1/3 = 1 m, every encounter on the deck), 300 s of sea per run, simulated whole.
In this process, into fresh directories: the reference and the adaptive path on one worker,
run by run in turn (reference, adaptive, then the next run: the machine's speed drifts over
tens of seconds, and taking the two paths in turn puts each run's pair in the same
stretch), then the default sweep itself (600 s per run) with the adaptive path
(``run_sweep``) on one worker and on all cores in turn, the sequence 1, n, 1, n, …, 1 with
five sweeps on n workers: the parallel efficiency is the median of the five (the mean wall
clock of the one-worker sweeps just before and after, over n times the n-worker one, so
that a drift of the machine's speed over those seconds cancels to first order; single
pairs on this shared machine read 0.75–1.25 within one bench run).  Then a control, six
pure-Python loops of about 0.5 s that share nothing, and six loops of MuJoCo steps of seat A
(the sweep's own kind of work), each in this process and on a pool of n processes,
interleaved the same way: the efficiency this machine itself gives n processes of such work
at that time (on this shared two-core virtual machine the pure-Python one read 0.68–0.98
while the sweep read 0.71–0.95), printed on the line before the last.  Each fresh worker's first run pays about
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
The same runs with the published occupant (``OCCUPANT``), adaptive, on one worker, taken in
turn with the others run by run.
Last line: impacts_per_core_s (adaptive, one worker, per CPU second, with the published
occupant, named by occupant=...), impacts_per_core_s_rigid (the same with the rigid
occupant: the speedup and the per-impact comparison are the rigid one's), parallel_efficiency
(adaptive, wall clock: impacts/s on N workers over N × one worker's, the median of five),
speedup_vs_reference (one worker each, CPU seconds), and the worst per-impact differences.
"""
from __future__ import annotations

import itertools
import os
import resource
import tempfile
import time
import tomllib
from dataclasses import replace
from pathlib import Path

from sms_mj import sweep

PAIRS = 5  # (one worker, all workers) sweeps taken in turn for the parallel efficiency
EFF_DURATION_S = 600.0  # s of sea per run there: the default sweep's own


OCCUPANT = "boileau-rakheja"  # the published occupant (sms_mj.occupants.DEFAULT), measured beside the rigid one


def spec(duration_s=300.0, occupant="rigid"):
    """The default sweep's seat and sea with ``occupant``, unbelted (the default sweep names
    the published occupant belted; the bench measures the rigid one beside it)."""
    d = tomllib.loads(sweep.DEFAULT_SWEEP.read_text())
    return sweep.parse({**d, "duration_s": duration_s, "seed": 11, "occupant": occupant, "belted": False}, "bench")


def one_worker(paths):
    """Each run of the sweep on one worker in this process (the executor of
    ``run_sweep(workers=1)``), the paths ``paths`` ({label: (spec, stepping, folder)}) in turn
    run by run (their specs have the same runs, by index).  Returns {label: {impacts, runs,
    wall_s, cpu_s}}, each folder gathered as ``run_sweep`` gathers it (``impacts.parquet``)."""
    from sms_mj.sweep.execute import SerialExecutor, execute
    from sms_mj.sweep.results import gather

    tally = {m: {"impacts": 0, "runs": 0, "wall_s": 0.0, "cpu_s": 0.0} for m in paths}
    n_runs = {len(s.runs) for s, _, _ in paths.values()}
    assert len(n_runs) == 1, "the paths' sweeps must have the same runs"
    for k in range(n_runs.pop()):
        for label, (s, mode, out) in paths.items():
            w0, c0 = time.perf_counter(), time.process_time()
            n = execute(replace(s, stepping=mode), out, [s.runs[k]], SerialExecutor(), in_flight=1)
            t = tally[label]
            t["wall_s"] += time.perf_counter() - w0
            t["cpu_s"] += time.process_time() - c0
            t["impacts"] += n
            t["runs"] += 1
    for label, (s, mode, out) in paths.items():
        t = tally[label]
        gather(replace(s, stepping=mode), out, t["wall_s"], t["runs"], t["impacts"])
    return tally


def _busy(n):
    """A pure-Python loop of n steps: CPU work that shares nothing between processes."""
    s = 0
    for i in range(n):
        s += i * i
    return s


def interleaved(timed, n):
    """Parallel efficiencies of ``timed(w)`` (wall clock s of the same work on w workers) by
    the sequence 1, n, 1, …, 1 with PAIRS n-worker runs: each n-worker run against the mean of
    the one-worker runs on either side, sorted; and the walls (ones, alls)."""
    ones, alls = [timed(1)], []
    for _ in range(PAIRS):
        alls.append(timed(n))
        ones.append(timed(1))
    return sorted(0.5 * (ones[k] + ones[k + 1]) / (n * alls[k]) for k in range(PAIRS)), ones, alls


_STEPPED = []  # the control's MuJoCo model, built once in this process (workers fork it)


def _mujoco_steps(n):
    """n RK4 steps of seat A gas (100 %, 70 kg) at 0.2 ms through the native callback, from
    its zero pose: MuJoCo's own work, as in a sweep's stepping, with nothing shared."""
    import mujoco

    from sms_mj.engine import native

    if not _STEPPED:
        import sms_mj

        _STEPPED.append(sms_mj.load_model("seatA-gas", setting_pct=100, occupant_kg=70).compile(dt=2e-4))
    m = _STEPPED[0]
    native.install()
    d = mujoco.MjData(m)
    for _ in range(n):
        mujoco.mj_step(m, d)
    return float(d.qpos[0])


def control(n, work, size, tasks=6):
    """The machine's own parallel efficiency for ``work(size)`` (about 0.5 s): ``tasks`` calls
    in this process and on a fresh pool of n processes, interleaved as the sweeps are."""
    from concurrent.futures import ProcessPoolExecutor

    def timed(w):
        t0 = time.perf_counter()
        if w == 1:
            for _ in range(tasks):
                work(size)
        else:
            with ProcessPoolExecutor(w) as ex:
                list(ex.map(work, [size] * tasks))
        return time.perf_counter() - t0
    return interleaved(timed, n)[0]


def main():
    import pyarrow.parquet as pq

    s, s_occ = spec(), spec(occupant=OCCUPANT)
    n = os.cpu_count() or 1
    with tempfile.TemporaryDirectory() as d:
        for mode in ("reference", "adaptive"):  # warm-up: numba, the first MuJoCo compile, rest states
            sweep.run_one(replace(s, stepping=mode), s.runs[0])
        sweep.run_one(replace(s_occ, stepping="adaptive"), s_occ.runs[0])
        one = one_worker({"reference": (s, "reference", Path(d) / "ref"), "adaptive": (s, "adaptive", Path(d) / "ada"),
                          "occupant": (s_occ, "adaptive", Path(d) / "occ")})
        ref, ada, occ = one["reference"], one["adaptive"], one["occupant"]
        # parallel efficiency: the adaptive sweep on one worker and on all n, in turn
        full, count = spec(EFF_DURATION_S), itertools.count()

        def wall(w):
            return sweep.run_sweep(full, Path(d) / f"eff{next(count)}-{w}", workers=w, progress=False,
                                   stepping="adaptive").wall_s
        effs, ones, alls = interleaved(wall, n)
        _mujoco_steps(10)  # the control's model built before the pools fork
        ctrl = control(n, _busy, 4_000_000)
        ctrl_mj = control(n, _mujoco_steps, 12_000)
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
    c_occ = occ["impacts"] / occ["cpu_s"]
    eff, ctrl_eff, mj_eff = (x[len(x) // 2] for x in (effs, ctrl, ctrl_mj))  # the medians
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
    print(f"controls, in this process and on {n} processes, interleaved the same way: six pure-Python loops, parallel "
          f"efficiency {ctrl_eff:.3f} ({', '.join(f'{e:.3f}' for e in ctrl)}); six MuJoCo stepping loops of seat A, "
          f"{mj_eff:.3f} ({', '.join(f'{e:.3f}' for e in ctrl_mj)}), sorted: what this machine gave such work meanwhile")
    print(f"per impact: {fails} of {len(rows['ref'])} outside 1 % / 0.05 g and 0.5 mm; bottoming counts equal on "
          f"{bottoming_same} of {len(rows['ref'])}")
    print(f"the same runs, adaptive, with the {OCCUPANT} occupant: {occ['impacts']} impacts, {occ['cpu_s']:.2f} s of "
          f"CPU, {occ['wall_s']:.2f} s of wall clock ({c_occ:.2f} impacts per core-second; rigid {c_ada:.2f}, "
          f"{c_ada / c_occ:.2f} times the occupant's)")
    print(f"impacts_per_core_s={c_occ:.2f} occupant={OCCUPANT} impacts_per_core_s_rigid={c_ada:.2f} "
          f"parallel_efficiency={eff:.3f} speedup_vs_reference={c_ada / c_ref:.2f} worst_peak_diff_pct={worst_pk:.3f} "
          f"worst_length_diff_mm={worst_len:.4f}")


if __name__ == "__main__":
    main()
