"""Cost of the native passive callback on linkage-f3.

Runs linkage-f3 with the custom element laws through the native mjcb_passive (bottoming
spring + damper + gravity, all in the callback) and the same model with MuJoCo's built-in
linear tendon spring/damper, built-in gravity and no callback, alternating in one process,
each stepped by ``mujoco.rollout`` (native loop, so Python overhead does not hide the cost).
The built-in spring cannot bottom, so the custom run is the harder one.
Last line: overhead_ratio = custom throughput / built-in throughput (goal >= 0.85).
"""
from __future__ import annotations

import time

import mujoco
import numpy as np

from sms_mj import G

from sms_mj.engine import native
from sms_mj.models import build
from sms_mj.engine.simulate import static_equilibrium

NSTEP = 20000
ROUNDS = 7


def custom_model():
    lk = build("linkage-f3")
    m = lk.compile(dt=1e-3)
    return m, static_equilibrium(lk)


def builtin_model():
    lk = build("linkage-f3")
    spec = lk.spec(dt=1e-3)
    spec.option.gravity = [0, 0, -G]
    for t in spec.tendons:
        t.userdata = [0.0] * native.NUSER_TENDON
    sp, dp = spec.tendons[0], spec.tendons[1]
    sp.stiffness = [lk.params["k"], 0.0, 0.0]
    sp.springlength = [lk.params["L0"], lk.params["L0"]]
    dp.damping = [lk.params["c"], 0.0, 0.0]
    m = spec.compile()
    return m


def run(m, q0, n):
    """Steps per second of one ``mujoco.rollout`` of n steps (native loop, one thread)."""
    from mujoco import rollout

    d = mujoco.MjData(m)
    d.qpos[:] = q0
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state = np.empty((1, mujoco.mj_stateSize(m, spec)))
    mujoco.mj_getState(m, d, state[0], spec)
    t = time.perf_counter()
    st, _ = rollout.rollout(m, d, state, nstep=n)
    return n / (time.perf_counter() - t), st


def main():
    mc, q0 = custom_model()
    mb = builtin_model()
    rates_c, rates_b = [], []
    for r in range(ROUNDS):
        native.install()
        rc, dc = run(mc, q0, NSTEP)
        native.uninstall()
        rb, db = run(mb, q0, NSTEP)
        if r:  # the first round warms up
            rates_c.append(rc)
            rates_b.append(rb)
    native.install()
    c, b = float(np.median(rates_c)), float(np.median(rates_b))
    ms_per_s = 1000.0 / (c * mc.opt.timestep)
    print(f"custom (native callback): {c:,.0f} steps/s; built-in (no callback): {b:,.0f} steps/s")
    print(f"custom: {ms_per_s:.2f} ms of wall time per simulated second (dt = {mc.opt.timestep:g} s, RK4)")
    print(f"overhead_ratio={c / b:.3f}")


if __name__ == "__main__":
    main()
