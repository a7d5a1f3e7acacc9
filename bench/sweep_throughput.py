"""Sweep throughput: impacts simulated per second on 1 worker and on all local cores.

The seat is seat A with the gas spring (library seat ``seatA-gas``, 70 kg), the sea state
frisc at 35 kn in H1/3 = 1 m, 4 runs of 120 s sea time each (settings 75 and 125 % × 2
repeats).  Both sweeps run in this process, one after the other, into fresh directories.
Peak memory: the largest resident set of this process and its workers (ru_maxrss).
Raw MuJoCo rate: the same model and step stepped by ``mujoco.rollout`` with the native
callback (simulated seconds per wall second); the sweep's per-core rate is its simulated
seconds (all windows) per wall second on one worker.
Last line: impacts_per_core_s = impacts/s on one worker; parallel_efficiency =
(impacts/s on N workers) / (N × impacts/s on one).
"""
from __future__ import annotations

import os
import resource
import tempfile
from pathlib import Path

from sms_mj import sweep

SPEC = {"schema": sweep.SCHEMA, "model": "seatA-gas", "duration_s": 120.0, "seed": 11, "repeats": 2,
        "params": {"setting_pct": [75.0, 125.0]}, "sea": {"craft": "frisc", "speed_kn": 35.0, "hs_m": 1.0}}


def raw_rate(dt, seconds=20.0):
    """Simulated seconds per wall second of plain stepping (rollout, native callback)."""
    import time

    import mujoco
    import numpy as np
    from mujoco import rollout

    from sms_mj.engine import native
    from sms_mj.engine.simulate import static_equilibrium

    model, _ = sweep.build_model(SPEC["model"], {"setting_pct": 75.0})
    m = model.compile(dt=dt)
    native.install()
    d = mujoco.MjData(m)
    d.qpos[:] = static_equilibrium(model)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state = np.empty((1, mujoco.mj_stateSize(m, spec)))
    mujoco.mj_getState(m, d, state[0], spec)
    n = int(seconds / dt)
    rollout.rollout(m, d, state, nstep=1000)
    t = time.perf_counter()
    rollout.rollout(m, d, state, nstep=n)
    return seconds / (time.perf_counter() - t)


def main():
    import pyarrow.parquet as pq

    spec = sweep.parse(SPEC, "bench")
    n = os.cpu_count() or 1
    with tempfile.TemporaryDirectory() as d:
        sweep.run_one(spec, spec["runs"][0])  # warm-up: numba compile, first MuJoCo compile
        one = sweep.run_sweep(spec, Path(d) / "one", workers=1, progress=False)
        many = sweep.run_sweep(spec, Path(d) / "many", workers=n, progress=False)
        dt = min(pq.read_table(Path(d) / "one" / "runs.parquet").column("dt_s").to_pylist())
    r1, rn = one["impacts_per_s"], many["impacts_per_s"]
    sim_rate = one["simulated_s"] / one["wall_s"]
    raw = raw_rate(dt)
    mem = max(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
    print(f"{one['impacts']} impacts in {one['runs']} runs; 1 worker: {one['wall_s']:.2f} s ({r1:.1f} impacts/s); "
          f"{n} workers: {many['wall_s']:.2f} s ({rn:.1f} impacts/s); peak memory {mem / 1024:.0f} MiB")
    print(f"per core: {sim_rate:.0f} simulated s per s in the sweep vs {raw:.0f} for raw stepping at dt = {dt:g} s "
          f"(ratio {sim_rate / raw:.2f})")
    print(f"impacts_per_core_s={r1:.2f} parallel_efficiency={rn / (n * r1):.3f}")


if __name__ == "__main__":
    main()
