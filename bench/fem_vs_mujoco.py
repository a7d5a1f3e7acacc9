"""MuJoCo model against the reference FEM on the same run: linkage-f3, the F.4 step load.

Both solvers run the 5 s step-load run of appendix F.4 in one process, alternating, after a
warm-up (numba compile, first MuJoCo compile).  MuJoCo: ``sms_mj.simulate`` with its chosen
step (RK4, native passive callback, the whole scenario including the static start).  FEM:
``fem_reference`` HHT-α (α = −0.05, dt = 1 ms) from the static equilibrium, the faster of
its two dynamic methods; Radau is timed once for information.  Throughput = simulated
seconds per wall second.  Last line: speedup = MuJoCo throughput / FEM throughput.
"""
from __future__ import annotations

import time
from pathlib import Path

import fem_reference
from fem_reference import assembly, dynamic, structure
from sms_mj.models import build
from sms_mj.engine.simulate import simulate

DURATION = 5.0
ROUNDS = 3


def run_mujoco():
    t0 = time.perf_counter()
    res = simulate(build("linkage-f3"), duration=DURATION)
    return time.perf_counter() - t0, res.summary["theta_end_deg"]


def run_fem(method="hht"):
    s = structure.load(Path(fem_reference.__file__).parent / "examples" / "linkage-f3.toml")
    t0 = time.perf_counter()
    m = assembly.Model(s, dynamic=True)
    r = dynamic.simulate(m, duration=DURATION, dt=1e-3, method=method, rtol=1e-6, atol=1e-8)
    return time.perf_counter() - t0, r


def main():
    run_mujoco()
    run_fem()
    mj, fe = [], []
    for _ in range(ROUNDS):
        mj.append(run_mujoco()[0])
        fe.append(run_fem()[0])
    w_mj, w_fe = min(mj), min(fe)
    w_radau = run_fem("radau")[0]
    print(f"MuJoCo (sms_mj.simulate, RK4): {w_mj * 1e3:.1f} ms wall for {DURATION:g} s → "
          f"{DURATION / w_mj:.0f} simulated s per s")
    print(f"FEM HHT dt=1 ms: {w_fe:.2f} s wall → {DURATION / w_fe:.2f} simulated s per s")
    print(f"FEM Radau (rtol 1e-6), for information: {w_radau:.2f} s wall")
    print(f"speedup={(DURATION / w_mj) / (DURATION / w_fe):.1f}")


if __name__ == "__main__":
    main()
