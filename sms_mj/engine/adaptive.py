"""State-following time steps: a large step where no element is near a stiff zone, the
reference step where one is (the rule is in :mod:`sms_mj.engine.timestep`).

The run is stepped in chunks with ``mujoco.rollout`` (no Python per step).  A chunk is first
taken optimistically at the large step h_L; its tendon lengths and rates (sensors) are then
checked sample by sample with :func:`hot`.  If a sample is hot, the chunk is cut one sample
before it (the step before the zone), the state is rewound to there and the run goes on at
the small step h_S in chunks of ``SMALL_CHUNK_S``, until the last sample of a small chunk is
no longer hot; then it goes back up.  Samples come out at non-uniform times;
:func:`resample` puts them on the uniform grid of h_S (linear interpolation inside the
large-step stretches: the peak sampling error is about (2π f h_L)²/8, 4e-4 at 10 Hz content
and h_L = 1 ms).
"""
from __future__ import annotations

import math

import mujoco
import numpy as np

from sms_mj.engine import timestep as _timestep

LARGE_CHUNK_S = 0.05  # s: the optimistic chunk (and the cadence of the stop check)
SMALL_CHUNK_S = 0.02  # s: the chunk at the small step before the state is checked again
PROBES = (-1.0, -0.5, 0.0, 0.5, 1.0)  # where within ±2|V|h_L of a sample the stiffness is probed


def tangent_stiffness(el, L, V, eps=1e-7):
    """dF/dL of element ``el`` at lengths ``L`` (m) and rates ``V`` (m/s), N/m, shape of L
    (central difference of the law itself; a force jump within ±eps gives a huge value)."""
    e = eps * np.maximum(1.0, np.abs(L))
    return np.abs(np.asarray(el.force(L + e, V)) - np.asarray(el.force(L - e, V))) / (2.0 * e)


def hot(model, L, V, meff, h_large):
    """Boolean (n,): the samples at which the large step would be inaccurate.

    L, V: (n, n_elements) element lengths (m) and rates (m/s).  A sample is hot when, for any
    spring e, somewhere within ±2|V|h_L of its length (five probes), h_L·√(k_e/m_eff,e) exceeds
    :data:`~sms_mj.engine.timestep.ACCURATE` (k_e the tangent stiffness), or when a law with a
    force jump (the legacy bottoming) changes zone within that reach.  Springs whose largest
    stiffness stays below the bound are never hot."""
    n = L.shape[0]
    out = np.zeros(n, dtype=bool)
    probes = np.asarray(PROBES)
    for i, el in enumerate(model.elements):
        if not el.is_spring or not np.isfinite(meff[i]):
            continue
        k_bound = meff[i] * (_timestep.ACCURATE / h_large) ** 2  # k above which h_L is too large
        jumps = getattr(el.module, "force_jump", None) is not None
        if not jumps and el.max_stiffness() <= k_bound:
            continue
        reach = 2.0 * np.abs(V[:, i]) * h_large
        Lp = (L[:, i][None, :] + probes[:, None] * reach[None, :]).ravel()  # (5n,)
        Vp = np.tile(V[:, i], probes.size)
        out |= (tangent_stiffness(el, Lp, Vp) > k_bound).reshape(probes.size, n).any(axis=0)
        if jumps:
            z = np.asarray(el.zone(Lp)).reshape(probes.size, n)
            out |= (z != z[probes.size // 2][None, :]).any(axis=0)
    return out


def step(m, d, model, ph, *, duration, h_small, h_large, meff, stop=None, stop_after=0.0):
    """Step ``m``/``d`` for ``duration`` s by the rule above.

    Returns (t (N,) s, sensordata (N, nsensordata), qpos (N, nq), small_steps, large_steps):
    the sensors of the state each step starts from, at that state's time."""
    from mujoco import rollout

    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    size = mujoco.mj_stateSize(m, spec)
    state = np.empty(size)
    mujoco.mj_getState(m, d, state, spec)
    t0 = float(state[0])
    ilen = [ph.sensor_slice(f"{e.name}_length") for e in model.elements]
    irate = [ph.sensor_slice(f"{e.name}_rate") for e in model.elements]
    n_large = max(1, int(round(LARGE_CHUNK_S / h_large)))
    n_small = max(1, int(round(SMALL_CHUNK_S / h_small)))
    ts, sds, qps = [], [], []
    counts = {"small": 0, "large": 0}
    small = False
    end = t0 + duration * (1 + 1e-12)

    def lv(sens):
        return (np.stack([sens[:, s] for s in ilen], axis=1), np.stack([sens[:, s] for s in irate], axis=1))

    while True:
        now = float(state[0])
        left = end - now
        h = h_small if small else h_large
        if left < 0.5 * h:
            break
        nstep = max(1, min(n_small if small else n_large, int(math.floor(left / h + 0.5))))
        m.opt.timestep = h
        st, sens = rollout.rollout(m, d, state[None, :], nstep=nstep)
        st, sens = st[0], sens[0]
        starts = np.vstack([state[None, :], st[:-1]])  # the state each step starts from
        keep = nstep
        if not small:
            L, V = lv(sens)
            bad = hot(model, L, V, meff, h_large)
            if bad.any():
                keep = max(int(np.argmax(bad)) - 1, 0)  # cut one sample before the first hot one
                small = True
        else:
            L, V = lv(sens[-1:])
            small = bool(hot(model, L, V, meff, h_large)[0])
        if keep:
            ts.append(starts[:keep, 0])
            sds.append(sens[:keep])
            qps.append(starts[:keep, 1:1 + m.nq])
            counts["small" if h == h_small else "large"] += keep
        state = st[keep - 1].copy() if keep else starts[0].copy()
        if not np.all(np.isfinite(state)):
            break
        if stop is not None and keep and float(state[0]) - t0 >= stop_after and stop(ph, sens[keep - 1]):
            break
    mujoco.mj_setState(m, d, state, spec)
    if not ts:
        return np.zeros(0), np.zeros((0, m.nsensordata)), np.zeros((0, m.nq)), 0, 0
    return (np.concatenate(ts) - t0, np.concatenate(sds), np.concatenate(qps), counts["small"], counts["large"])


def resample(t, columns, h):
    """``columns`` (N, k) at increasing times ``t`` (N,) on the uniform grid 0, h, 2h, … up to
    t[-1]: returns (grid (n,), (n, k)), linear interpolation."""
    n = int(math.floor(t[-1] / h * (1 + 1e-12))) + 1
    grid = np.arange(n) * h
    out = np.empty((n, columns.shape[1]))
    for j in range(columns.shape[1]):
        out[:, j] = np.interp(grid, t, columns[:, j])
    return grid, out
