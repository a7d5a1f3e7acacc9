"""State-following time steps: a large step where no element is near a stiff zone, smaller
ones where one is (the rule is in :mod:`sms_mj.engine.timestep`).

The run is stepped in chunks with ``mujoco.rollout`` (no Python per step).  A chunk is
taken optimistically at the current step h (first the large step h_L); its tendon lengths
and rates (sensors) are then checked sample by sample with :func:`needed_step`, the step
each sample's springs allow (a compiled loop over the laws' own scalar kernels).  If a
sample allows less than h, the chunk is cut one sample before it (the step before the
zone), the state is rewound to there and the run goes on at the largest level h_L/2^k that
sample allows (at least the reference step h_S; h_S itself where a force jump of the law, or
its own limit, is within reach); no chunk runs across a breakpoint of the deck input (it
ends on it, with one short step where needed); after a cut the chunks start at 8 steps and double, so a wrong
guess costs little, and each accepted chunk's last sample sets how far the step goes back
up.  Samples come out at non-uniform times; :func:`resample` puts them on the uniform grid
of h_S with a cubic spline (its error on a mode of frequency f is about (2π f h)⁴/384 of the
amplitude, against up to (2π f h)²/8 at a peak for linear interpolation: 1.1 % where
h·ω = 0.3).
"""
from __future__ import annotations

import math

import mujoco
import numpy as np

from sms_mj.engine import timestep as _timestep

LARGE_CHUNK_S = 0.25  # s: the optimistic chunk at the large step
STOP_EVERY_S = 0.05  # s: the cadence of the stop check (on the samples within a chunk)
SMALL_CHUNK_S = 0.02  # s: the chunk at the small step before the state is checked again
PROBES = (-1.0, -0.5, 0.0, 0.5, 1.0)
TC_SPAN = 0.25  # the closures' time constant follows the step down to this share of the run's (see step)
GROWTH = 2  # the chunk grows by this factor per accepted chunk
FIRST_CHUNK = 8  # steps of the first chunk after a cut  # where within ±2|V|h_L of a sample the stiffness is probed


def _level(h, h_small, h_large):
    """The largest of h_L, h_L/2, h_L/4, … not above h (at least h_small)."""
    if h >= h_large * (1 - 1e-9):
        return h_large
    k = math.ceil(math.log2(h_large / h) - 1e-9)
    return max(h_small, h_large / 2 ** k)


_LOOPS = {}


def _stiffness_loop(kernel, nparams):
    """A compiled loop out[i] = |F(L_i + e) − F(L_i − e)|/(2e), e = eps·max(1, |L_i|), over the
    law's own scalar kernel (the one the native callback calls) with scalar parameters."""
    key = (kernel, nparams)
    if key not in _LOOPS:
        from numba import njit

        ps = ", ".join(f"p{i}" for i in range(nparams))
        src = (f"def loop(out, L, V, eps, {ps}):\n"
               f"    for i in range(out.size):\n"
               f"        e = eps * max(1.0, abs(L[i]))\n"
               f"        out[i] = abs(kernel(L[i] + e, V[i], {ps}) - kernel(L[i] - e, V[i], {ps})) / (2.0 * e)\n")
        ns = {"kernel": kernel}
        exec(src, ns)  # noqa: S102 - generated loop over a fixed parameter count
        _LOOPS[key] = njit(ns["loop"])
    return _LOOPS[key]


def tangent_stiffness(el, L, V, eps=1e-7):
    """dF/dL of element ``el`` at lengths ``L`` (m) and rates ``V`` (m/s), N/m, shape of L
    (central difference of the law itself; a force jump within ±eps gives a huge value)."""
    L = np.ascontiguousarray(L, dtype=np.float64)
    V = np.array(np.broadcast_to(V, L.shape), dtype=np.float64)  # a writeable copy
    p = el.param_tuple()
    out = np.empty(L.size)
    _stiffness_loop(el.module.force_kernel, len(p))(out, L.ravel(), V.ravel(), eps, *p)
    return out.reshape(L.shape)


_NEED = {}


def _need_loop(kernel, zone_kernel, nparams):
    """A compiled loop over samples: out[i] = min(out[i], the step sample i allows) for one
    spring (the rule of :func:`needed_step`), over the law's own scalar kernels; with a
    ``zone_kernel`` (given for a law whose force jumps) any zone change within the reach
    allows only h_small."""
    key = (kernel, zone_kernel, nparams)
    if key not in _NEED:
        from numba import njit

        ps = ", ".join(f"p{i}" for i in range(nparams))
        zone = zone_kernel is not None
        src = (f"def loop(out, L, V, h, acc, me, h_small, probes, eps, {ps}):\n"
               f"    for i in range(out.size):\n"
               f"        reach = 2.0 * abs(V[i]) * h\n"
               f"        kmax = 0.0\n"
               f"        crossed = False\n"
               + (f"        z0 = zone(L[i], {ps})\n" if zone else "")
               + f"        for q in probes:\n"
               f"            x = L[i] + q * reach\n"
               f"            e = eps * max(1.0, abs(x))\n"
               f"            k = abs(kernel(x + e, V[i], {ps}) - kernel(x - e, V[i], {ps})) / (2.0 * e)\n"
               f"            if k != k:\n"  # past the law's own limit (a zero gas column): not smooth
               f"                crossed = True\n"
               f"            elif k > kmax:\n"
               f"                kmax = k\n"
               + (f"            z = zone(x, {ps})\n"
                  f"            if z != z0:\n"
                  f"                crossed = True\n" if zone else "")
               + f"        s = acc * math.sqrt(me / kmax) if kmax > 0.0 else math.inf\n"
               f"        if crossed:\n"
               f"            s = h_small\n"
               f"        if s < out[i]:\n"
               f"            out[i] = s\n")
        ns = {"kernel": kernel, "zone": zone_kernel, "math": math}
        exec(src, ns)  # noqa: S102 - generated loop over a fixed parameter count
        _NEED[key] = njit(ns["loop"])
    return _NEED[key]


class _Checked:
    """The springs a run must check, prepared once: (index, compiled loop, parameters, m_eff);
    springs without zones whose largest stiffness allows h_large
    everywhere, and dampers, are left out (a law with zones can stiffen past its
    ``max_stiffness``: a gas spring beyond 10 % of its stroke)."""

    def __init__(self, model, meff, h_large):
        acc = _timestep.HOT
        self.items = []
        for i, el in enumerate(model.elements):
            if not el.is_spring or not np.isfinite(meff[i]):
                continue
            jumps = getattr(el.module, "force_jump", None) is not None
            zoned = getattr(el.module, "zone_kernel", None)
            # only a law without zones is bounded by its max_stiffness (a gas spring stiffens
            # without bound past its bottoming zone)
            if not (jumps or zoned) and el.max_stiffness() <= meff[i] * (acc / h_large) ** 2:
                continue
            zk = zoned if jumps else None  # zone crossings force h_small only where the force jumps
            p = el.param_tuple()
            self.items.append((i, _need_loop(el.module.force_kernel, zk, len(p)), p, float(meff[i])))


def needed_step(model, L, V, meff, h, *, h_small, h_large, checked=None):
    """The largest accurate step at each sample, s, shape (n,), clipped to [h_small, h_large].

    L, V: (n, n_elements) element lengths (m) and rates (m/s); h: the step being taken (it sets
    the reach ±2|V|h probed around each length).  For each spring e: HOT·√(m_eff,e/k_e), k_e
    the largest tangent stiffness at five probes within the reach
    (:data:`~sms_mj.engine.timestep.HOT`), m_eff the constrained effective mass; h_small
    (the reference step, which resolves the jumps) where the reach crosses any zone boundary
    of a law with a force jump, or where a probe lies past the law's own limit (no finite
    force there).  Springs without zones whose largest stiffness allows h_large everywhere
    are skipped."""
    n = L.shape[0]
    out = np.full(n, float(h_large))
    checked = checked or _Checked(model, meff, h_large)
    probes = np.asarray(PROBES)
    for i, loop, p, me in checked.items:
        loop(out, np.ascontiguousarray(L[:, i]), np.ascontiguousarray(V[:, i]), float(h), _timestep.HOT, me,
             float(h_small), probes, 1e-7, *p)
    return np.clip(out, h_small, h_large)


def hot(model, L, V, meff, h_large, *, h_small=0.0):
    """Boolean (n,): the samples at which the large step h_L would be inaccurate
    (:func:`needed_step` < h_L)."""
    return needed_step(model, L, V, meff, h_large, h_small=h_small, h_large=h_large) < h_large * (1 - 1e-9)


def step(m, d, model, ph, *, duration, h_small, h_large, meff, stop=None, stop_after=0.0, breaks=None):
    """Step ``m``/``d`` for ``duration`` s (on until a step starts at or after it) by the rule
    above, the step following the state: each chunk is taken at the current step h; the first sample whose :func:`needed_step` is
    below h cuts it one sample before, and the run goes on from there at the step that sample
    needs (at least h_small, where nothing is rejected); after an accepted chunk the step
    becomes what its last sample allows.

    The closures' (equality constraints') time constant τ_L, as the caller set it on ``m``
    (τ_L = max(2 h_small, h_large/2)), follows the step: h/2 on a step h, but within
    [TC_SPAN·τ_L, τ_L].  Under a stiff spike (a gas spring's deep bottoming: 180 g
    unfiltered in 2 ms) closures as soft as τ_L = 2 ms let the linkage give by 0.6 mm of
    spring length against the reference path's 0.4 ms; a change of time constant while a
    closure is violated by r changes its restoring acceleration by r(1/τ₂² − 1/τ₁²), so the
    span is bounded (a legacy coil's 2.5 µs step gave a 416 g kick at a 400× span).

    breaks: optional sorted times (s, on the run's clock ``d.time``, where the callback reads
    the deck) that no step crosses: a chunk that would reach past the next one ends on it,
    with one short step where less than one step of h is left, and a run of breaks spaced
    equally closer than h (a noisy record's samples) is stepped at their spacing in one
    chunk (:meth:`~sms_mj.engine.deck.DeckExcitation.breakpoints`).  The stop is first
    asked at max(stop_after, STOP_EVERY_S) from the start.

    Returns (t (N,) s, sensordata (N, nsensordata), qpos (N, nq), small_steps, large_steps):
    the sensors of the state each step starts from, at that state's time; small steps are all
    those below h_large."""
    from mujoco import rollout

    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    size = mujoco.mj_stateSize(m, spec)
    state = np.empty(size)
    mujoco.mj_getState(m, d, state, spec)
    t0 = float(state[0])
    ilen = np.array([ph.sensor_slice(f"{e.name}_length") for e in model.elements])
    irate = np.array([ph.sensor_slice(f"{e.name}_rate") for e in model.elements])
    ts, sds, qps = [], [], []
    counts = {"small": 0, "large": 0}
    checked = _Checked(model, meff, h_large)
    h = h_large
    n_chunk = max(1, int(round(LARGE_CHUNK_S / h_large)))
    end = t0 + (duration + h_large) * (1 + 1e-12)  # the last step then starts at or after ``duration``
    tiny = 1e-6 * h_small  # s: a breakpoint closer than this to the current time is reached
    if breaks is not None:
        breaks = np.asarray(breaks, dtype=float)
    next_check = t0 + max(stop_after, STOP_EVERY_S)  # s: the next sample the stop is asked about
    tc_large = m.eq_solref[:, 0].copy()  # τ_L of each closure, the run's (simulate sets it)

    def lv(sens):  # (n, n_elements) lengths and rates, each element's column contiguous
        return sens[:, ilen].T.copy().T, sens[:, irate].T.copy().T

    while True:
        left = end - float(state[0])
        if left < 0.5 * h:
            if left < 0.5 * h_small:
                break
            h = max(h_small, left)
        chunk = LARGE_CHUNK_S if h >= h_large else SMALL_CHUNK_S
        nstep = max(1, min(n_chunk, int(round(chunk / h)), int(math.floor(left / h + 0.5))))
        h_take = h
        if breaks is not None:  # no step across a breakpoint of the input: the chunk ends on it
            now = float(state[0])
            b = int(np.searchsorted(breaks, now + tiny, side="right"))
            if b < breaks.size and now + nstep * h > breaks[b] + tiny:
                k = int(math.floor((breaks[b] - now) / h + 1e-9))
                if k >= 1:
                    nstep = k
                else:  # one short step onto it, or a run of equally spaced breaks at their spacing
                    gap = float(breaks[b] - now)
                    run = 1
                    while (b + run < breaks.size and run < max(1, int(round(chunk / gap)))
                           and abs(breaks[b + run] - breaks[b + run - 1] - gap) < tiny):
                        run += 1
                    nstep, h_take = run, gap
        m.opt.timestep = h_take
        if m.neq:  # the closures' time constant: h/2 of the level (not of a short step onto a break), within [TC_SPAN·τ_L, τ_L]
            m.eq_solref[:, 0] = np.maximum(2.0 * h_small, np.maximum(TC_SPAN * tc_large, np.minimum(tc_large, h / 2.0)))
        st, sens = rollout.rollout(m, d, state[None, :], nstep=nstep)
        st, sens = st[0], sens[0]
        L, V = lv(sens if h > h_small else sens[-1:])
        need = (needed_step(model, L, V, meff, h, h_small=h_small, h_large=h_large, checked=checked)
                if h > h_small else None)
        bad = need < h * (1 - 1e-9) if need is not None else None
        keep = nstep
        n_chunk = min(GROWTH * n_chunk, 1 << 16)
        if bad is not None and bad.any():
            j = int(np.argmax(bad))
            keep = max(j - 1, 0)  # cut one sample before the first that needs a smaller step
            # on at the step that sample needs (or the reference step)
            h_next = _level(need[j], h_small, h_large)
            n_chunk = FIRST_CHUNK  # feel the way back up in short chunks
        elif h >= h_large:
            h_next = h
        else:  # up again as far as the last sample allows at h_L's reach
            up = needed_step(model, L[-1:], V[-1:], meff, h_large, h_small=h_small, h_large=h_large, checked=checked)
            h_next = max(_level(up[0], h_small, h_large), h)
        if keep:  # the states the kept steps start from: this chunk's start, then st[:keep - 1]
            ts.append(np.concatenate([state[:1], st[:keep - 1, 0]]))
            sds.append(sens[:keep])
            qps.append(np.vstack([state[None, 1:1 + m.nq], st[:keep - 1, 1:1 + m.nq]]))
            counts["large" if h_take >= h_large else "small"] += keep
        state = st[keep - 1].copy() if keep else state
        h = h_next
        if not np.all(np.isfinite(state)):
            break
        if stop is not None and keep:  # on the kept samples, every STOP_EVERY_S from stop_after
            t_row = ts[-1]  # the times of the states sens[:keep] belong to
            hit = None
            for i in np.flatnonzero(t_row >= next_check - tiny):
                if t_row[i] < next_check - tiny:
                    continue
                if stop(ph, sens[i]):
                    hit = i
                    break
                next_check = float(t_row[i]) + STOP_EVERY_S
            if hit is not None:
                cut = keep - (hit + 1)  # drop the samples after the stop
                if cut:
                    ts[-1], sds[-1], qps[-1] = ts[-1][:hit + 1], sds[-1][:hit + 1], qps[-1][:hit + 1]
                    counts["large" if h_take >= h_large else "small"] -= cut
                state = st[hit].copy()
                break
    mujoco.mj_setState(m, d, state, spec)
    m.eq_solref[:, 0] = tc_large
    if not ts:
        return np.zeros(0), np.zeros((0, m.nsensordata)), np.zeros((0, m.nq)), 0, 0
    return (np.concatenate(ts) - t0, np.concatenate(sds), np.concatenate(qps), counts["small"], counts["large"])


def resample(t, columns, h):
    """``columns`` (N, k) at increasing times ``t`` (N,) on the uniform grid 0, h, 2h, … up to
    t[-1]: returns (grid (n,), (n, k)), a not-a-knot cubic spline through the samples (its
    error on a mode of frequency ω sampled at step h is about (hω)⁴/384 of its amplitude;
    linear interpolation would lose up to (hω)²/8 at a peak)."""
    n = int(math.floor(t[-1] / h * (1 + 1e-12))) + 1
    grid = np.arange(n) * h
    if t.size >= 4:
        from scipy.interpolate import CubicSpline

        return grid, CubicSpline(t, columns, axis=0)(grid)
    out = np.empty((n, columns.shape[1]))
    for j in range(columns.shape[1]):
        out[:, j] = np.interp(grid, t, columns[:, j])
    return grid, out
