"""A dynamic run on a moving deck: the stepping, once the plan is fixed (:mod:`sms_mj.engine.plan`),
and the outputs on the run's grid (:mod:`sms_mj.engine.result`).

One run passes through each part once: the compile (:func:`~sms_mj.engine.plan.compiled_for`),
the plan (:func:`~sms_mj.engine.plan.plan_steps`, with the rest state of
:mod:`sms_mj.engine.rest`), the steps (the reference path's fixed steps, or
:func:`sms_mj.engine.adaptive.step`), the stability check, and the outputs.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from functools import partial
from typing import TYPE_CHECKING, Any, cast

import mujoco
import numpy as np
from numpy.typing import ArrayLike

from sms_mj.engine import messages, passive
from sms_mj.engine import timestep as _timestep
from sms_mj.engine.deck import DeckExcitation
from sms_mj.engine.physics import SeatPhysics, absolute_acceleration
from sms_mj.engine.plan import (EQ_TC_LARGE, MAX_BYTES, MAX_STEPS, STEPPING, CompiledCache, Start, StepPlan, Stepping,
                                _memo, check_work, compiled_for, plan_steps)
from sms_mj.engine.rest import REST_DT, _cached_static, static_equilibrium
from sms_mj.engine.result import LAZY_FIELDS, Result, Summary, _events, _Grid, summarise
from sms_mj.errors import InputError, InstabilityError
from sms_mj.signal import lowpass

if TYPE_CHECKING:
    from sms_mj.models.base import SeatModel

StopRule = Callable[[SeatPhysics, np.ndarray], bool]  # stop(physics, sensordata row) → True: the run ends there

__all__ = ["simulate", "static_equilibrium", "Result", "Summary", "summarise", "StepPlan", "LAZY_FIELDS",
           "REST_DT", "EQ_TC_LARGE", "STEPPING", "MAX_STEPS", "MAX_BYTES", "check_work", "compiled_for",
           "_cached_static", "_events"]

_WARNINGS = (mujoco.mjtWarning.mjWARN_BADQACC, mujoco.mjtWarning.mjWARN_BADQVEL, mujoco.mjtWarning.mjWARN_BADQPOS)


def _rollout_steps(m: Any, d: Any, ph: SeatPhysics, n: int, sd: np.ndarray, qp: np.ndarray, stop: StopRule | None,
                   k_after: int, chunk: int) -> int:
    """Step n times in chunks with ``mujoco.rollout`` (no Python per step), filling sd (n, nsensordata)
    with the sensor data after each step and qp (n, nq) with the position each step started
    from; checks ``stop`` on the last row of each chunk past k_after.  Returns the steps taken."""
    from mujoco import rollout

    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    size = mujoco.mj_stateSize(m, spec)
    state0 = np.empty(size)
    mujoco.mj_getState(m, d, state0, spec)
    qadr = 1  # FULLPHYSICS: time, then qpos
    k = 0
    while k < n:
        c = min(chunk, n - k)
        st, sens = rollout.rollout(m, d, state0[None, :], nstep=c)
        st, sens = st[0], sens[0]
        sd[k:k + c] = sens
        qp[k] = state0[qadr:qadr + m.nq]
        qp[k + 1:k + c] = st[:c - 1, qadr:qadr + m.nq]
        state0 = st[c - 1].copy()
        k += c
        if stop is not None and k - 1 >= k_after and stop(ph, sd[k - 1]):
            break
    mujoco.mj_setState(m, d, state0, spec)
    return k


def _fixed_steps(m: Any, d: Any, ph: SeatPhysics, h: float, duration: float, record_bodies: bool, stop: StopRule | None,
                 stop_after: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
    """The reference path: ``duration`` s at the fixed step h.  Returns (sensordata (n, ·),
    qpos (n, nq), body positions (n, nbody, 3) or empty, n)."""
    n = int(round(duration / h)) + 1
    sd = np.empty((n, m.nsensordata))
    qp = np.empty((n, m.nq))
    nb = m.nbody
    xp = np.empty((n, nb, 3)) if record_bodies else np.empty((0, nb, 3))
    every = max(1, int(round(0.01 / h)))
    k_after = int(math.ceil(stop_after / h))
    if record_bodies or np.any(d.xfrc_applied):
        for k in range(n):
            qp[k] = d.qpos
            mujoco.mj_step(m, d)
            sd[k] = d.sensordata
            if record_bodies:
                xp[k] = d.xpos  # positions of the state stepped from (mj_step runs forward first)
            if stop is not None and k >= k_after and k % every == 0 and stop(ph, sd[k]):
                n = k + 1
                sd, qp, xp = sd[:n], qp[:n], xp[:n] if record_bodies else xp
                break
    else:
        n = _rollout_steps(m, d, ph, n, sd, qp, stop, k_after, max(every, 256))
        sd, qp = sd[:n], qp[:n]
    return sd, qp, xp, n


def _body_positions(m: Any, qp: np.ndarray) -> np.ndarray:
    """Body positions (n, nbody, 3), m, of the positions ``qp`` (n, nq) (forward kinematics)."""
    d = mujoco.MjData(m)
    out = np.empty((qp.shape[0], m.nbody, 3))
    for k in range(qp.shape[0]):
        d.qpos[:] = qp[k]
        mujoco.mj_kinematics(m, d)
        out[k] = d.xpos
    return out


def simulate(model: SeatModel, deck: DeckExcitation | None = None, *, duration: float | None = None,
             dt: float | None = None, integrator: _timestep.Integrator = "RK4", start: Start = "static",
             loads: bool = True, lowpass_hz: float | None = None, lowpass_order: int = 4, record_bodies: bool = True,
             initial_qpos: ArrayLike | None = None, stop: StopRule | None = None, stop_after: float = 0.0,
             stepping: Stepping = "adaptive", allow_large: bool = False,
             compiled_cache: CompiledCache | None = None) -> Result:
    """Run ``model`` on ``deck`` for ``duration`` s from its unloaded static equilibrium.

    duration: simulated time, s (None: the model's default, :meth:`SeatModel.run_duration`).
    dt: step, s (None: chosen from the stiffest element, :mod:`sms_mj.engine.timestep`).
    stepping: ``"adaptive"`` (default): the large step where no element is near a stiff zone,
    smaller ones where one is (:mod:`sms_mj.engine.adaptive`), output on the uniform grid of
    the small step; ``"reference"``: the step from the stiffest element throughout.  A given
    ``dt``, or step loads, mean the reference path.
    stop: optional ``stop(physics, sensordata_row) -> bool`` checked on the run's samples once
    t ≥ ``stop_after`` s (every 10 ms with step loads or bodies recorded, at the end of each
    chunk of max(10 ms, 256 steps) otherwise, every 50 ms on the adaptive path); the run ends
    (and its arrays are cut) at the first True.
    compiled_cache: optional dict the caller keeps over several runs of one unchanged ``model``
    (a sweep's runs): compiled once per integrator and reused in place (:func:`compiled_for`).
    allow_large: run even past :data:`MAX_STEPS` steps or :data:`MAX_BYTES` of results.
    start: "static" (unloaded static equilibrium) or "reference" (the model's qpos0).
    loads: apply the model's step loads from t = 0.  lowpass_hz: optional zero-phase
    Butterworth low-pass of the reported accelerations, Hz.
    """
    deck = deck or DeckExcitation()
    if duration is None:
        duration = model.run_duration(deck)
    if not (np.isfinite(duration) and duration > 0):
        raise InputError(f"duration {duration!r} s is out of range: accepted duration > 0 s")
    if stepping not in STEPPING:
        raise InputError(f"stepping {stepping!r}: accepted {', '.join(STEPPING)}")
    integ = integrator.upper()
    if integ not in _timestep.STABLE:
        raise InputError(f"integrator {integrator!r}: accepted {sorted(_timestep.STABLE)}")
    integ = cast(_timestep.IntegratorName, integ)
    m = compiled_for(model, deck, integ, compiled_cache)
    memo = _memo(compiled_cache, integ) if initial_qpos is None else {}
    # the Python passive callback where even 1 ms steps make a short run (sms_mj.engine.passive)
    light = passive.choose(m, duration / 1e-3, integ)
    ph = memo.get("physics") or SeatPhysics(model, m, python_passive=light)
    memo["physics"] = ph
    passive.install(python=light)
    try:
        p = plan_steps(model, m, ph, deck, dt=dt, integ=integ, start=start, initial_qpos=initial_qpos,
                       stepping=stepping, loads=loads, memo=memo)
        passive.install(python=light and passive.choose(m, duration / p.h, integ))  # at most this many steps
        check_work(model, m, duration=duration, h=p.h, record_bodies=record_bodies, allow_large=allow_large)
        run = _stepped(model, m, ph, deck, p, duration=duration, stop=stop, stop_after=stop_after,
                       start=start, initial_qpos=initial_qpos, record_bodies=record_bodies)
    finally:
        if light:  # MuJoCo cannot compile while a Python callback is installed: none is left behind
            passive.release()
    return _outputs(model, deck, p, run, lowpass_hz=lowpass_hz, lowpass_order=lowpass_order)


def _stepped(model: SeatModel, m: Any, ph: SeatPhysics, deck: DeckExcitation, p: StepPlan, *, duration: float,
             stop: StopRule | None, stop_after: float, start: Start, initial_qpos: ArrayLike | None,
             record_bodies: bool) -> _Steps:
    """The run's steps on the plan ``p`` (adaptive or fixed), checked for instability."""
    n_warned = messages.count()
    if p.h_large is not None:
        rest = deck.rest_until() if initial_qpos is None and start == "static" else 0.0
        run = _adaptive_steps(m, ph, model, deck, p, duration=duration, stop=stop, stop_after=stop_after,
                              rest_until=rest, record_bodies=record_bodies)
    else:
        sd, qp, xp, n = _fixed_steps(m, ph.d, ph, p.h, duration, record_bodies, stop, stop_after)
        run = _Steps(_Grid(ph, n, sd=sd, qp=qp), xp, {"small": n, "large": 0}, bool(np.all(np.isfinite(sd))))
    _check_stable(model, m, ph.d, p, run, n_warned)
    return run


class _Steps:
    """What the stepping produced: the output ``grid``, the bodies' positions ``xp`` (n, nbody,
    3), the ``steps`` taken, whether the samples are ``finite``; on the adaptive path also the
    steps' own times ``t_raw`` and the absolute seat and body accelerations formed there."""

    def __init__(self, grid: _Grid, xp: np.ndarray, steps: dict[str, int], finite: bool, *,
                 t_raw: np.ndarray | None = None, seat_acc: np.ndarray | None = None,
                 body_acc: dict[str, np.ndarray] | None = None) -> None:
        self.grid, self.xp, self.steps, self.finite = grid, xp, steps, finite
        self.t_raw, self.seat_acc, self.body_acc = t_raw, seat_acc, body_acc


def _adaptive_steps(m: Any, ph: SeatPhysics, model: SeatModel, deck: DeckExcitation, p: StepPlan, *, duration: float,
                    stop: StopRule | None, stop_after: float, rest_until: float, record_bodies: bool) -> _Steps:
    """The adaptive path (:func:`sms_mj.engine.adaptive.step`) and its spline on the small
    step's grid.  The absolute seat acceleration is formed at the steps' own times (the deck
    there, exactly) and then resampled: resampling the relative one would add the deck's sharp
    features smeared over a large step to the deck's exact ones (a bump)."""
    from sms_mj.engine import adaptive

    assert p.h_large is not None and p.meff is not None  # the adaptive path's plan has both
    h, d = p.h, ph.d
    breaks = deck.breakpoints(p.h_large)
    t_raw, sd_raw, qp_raw, n_small, n_large = adaptive.step(
        m, d, model, ph, duration=duration, h_small=h, h_large=p.h_large, meff=p.meff, stop=stop,
        stop_after=stop_after, breaks=breaks, rest_until=rest_until, quiet_from=deck.quiet_from(), h_quiet=p.h_quiet)
    m.opt.timestep = h
    steps = {"small": n_small, "large": n_large}
    finite = bool(t_raw.size) and bool(np.all(np.isfinite(sd_raw))) and bool(np.all(np.isfinite(qp_raw)))
    if not finite:
        sd = sd_raw if sd_raw.size else np.full((1, m.nsensordata), np.nan)
        return _Steps(_Grid(ph, sd.shape[0], sd=sd, qp=qp_raw), np.empty((0, m.nbody, 3)), steps, False, t_raw=t_raw)
    ds_raw = deck.evaluate(t_raw)
    acc_raw = [absolute_acceleration(ds_raw, ph.sensor(f"{site}_pos", sd_raw), ph.sensor(f"{site}_vel", sd_raw),
                                     ph.sensor(f"{site}_acc", sd_raw)) for site in ("seat", *model.body_sites)]
    spline = adaptive.Spline(t_raw, np.hstack([sd_raw, qp_raw, *acc_raw]), h, breaks=breaks)
    n = min(spline.n, int(round(duration / h)) + 1)  # the reference path's samples: 0, h, …, duration
    grid = _Grid(ph, n, spline=spline)
    c0 = m.nsensordata + m.nq
    body = {site: spline.columns(c0 + 3 * (k + 1), c0 + 3 * (k + 2), n) for k, site in enumerate(model.body_sites)}
    xp = _body_positions(m, grid.qpos()) if record_bodies else np.empty((0, m.nbody, 3))
    return _Steps(grid, xp, steps, True, t_raw=t_raw, seat_acc=spline.columns(c0, c0 + 3, n), body_acc=body)


def _check_stable(model: SeatModel, m: Any, d: Any, p: StepPlan, run: _Steps, n_warned: int) -> None:
    """InstabilityError, with the step that would work, where MuJoCo warned of a bad state or
    the samples are not finite (the adaptive output is a spline: finite where its samples are)."""
    bad = [int(d.warning[wi].number) for wi in _WARNINGS]
    if not any(bad) and run.finite:
        return
    sd = run.grid.sd  # None for a spline
    k = None if sd is None or np.all(np.isfinite(sd)) else int(np.argmax(~np.all(np.isfinite(sd), axis=1)))
    t_k = None if k is None else (float(run.t_raw[k]) if run.t_raw is not None and k < run.t_raw.size else k * p.h)
    where = f" at t = {t_k:.4g} s" if k is not None else ""
    said = f"; MuJoCo: {messages.last()}" if messages.count() > n_warned else ""
    raise InstabilityError(
        f"simulation of {model.name!r} became unstable{where} (MuJoCo warnings {bad}{said}, dt = {p.h:.3g} s, "
        f"stiffest element '{p.stiffest}', ω_max = {p.omega_max:.4g} rad/s at the start); "
        f"retry with dt {p.h / 4:.3g} or less, or check that no element is driven past its limits")


def _check_no_collapse(model: SeatModel, grid: _Grid, L: np.ndarray, t: np.ndarray, h: float) -> None:
    """InstabilityError where an element's end points passed through each other: its length
    reached (nearly) zero within one step, a cusp where the length rate flips sign."""
    n = L.shape[0]
    for i, e in enumerate(model.elements):
        k = int(np.argmin(L[:, i]))
        vk = float(np.max(np.abs(grid.sensor_rows(f"{e.name}_rate", [max(k - 1, 0), min(k + 1, n - 1)]))))
        if L[k, i] < 1e-3 * L[0, i] or L[k, i] < 1.5 * vk * h:
            raise InstabilityError(
                f"element '{e.name}' collapsed to zero length at t = {t[k]:.4g} s (from {L[0, i]:.4g} m): "
                "its end points passed through each other, so the result would be wrong; "
                "lengthen the element (for sdof: the parameter spring_length) or add bottoming")


def _outputs(model: SeatModel, deck: DeckExcitation, p: StepPlan, run: _Steps, *, lowpass_hz: float | None,
             lowpass_order: int) -> Result:
    """The :class:`Result` on the grid t = 0, h, …: the absolute seat and body accelerations
    (the adaptive path's, formed at its steps' own times, where they cover the grid), the
    element lengths, zones and zone entries; the other histories read lazily from the grid."""
    grid, h = run.grid, p.h
    n = grid.n
    t = np.arange(n) * h
    ds = deck.evaluate(t)
    if run.seat_acc is not None and run.body_acc is not None and run.seat_acc.shape == (n, 3):
        seat_acc, body_acc = run.seat_acc, run.body_acc
    else:
        seat_acc = absolute_acceleration(ds, grid.sensor("seat_pos"), grid.sensor("seat_vel"), grid.sensor("seat_acc"))
        body_acc = {site: absolute_acceleration(ds, grid.sensor(f"{site}_pos"), grid.sensor(f"{site}_vel"),
                                                grid.sensor(f"{site}_acc")) for site in model.body_sites}
    L = grid.stacked([f"{e.name}_length" for e in model.elements])
    Z = np.stack([np.asarray(e.zone(L[:, i])) for i, e in enumerate(model.elements)], axis=1)
    _check_no_collapse(model, grid, L, t, h)
    rel_acc: np.ndarray | Callable[[], np.ndarray] = partial(grid.sensor, "seat_acc", copy=True)
    if lowpass_hz:
        seat_acc = lowpass(seat_acc, fs=1.0 / h, cutoff_hz=lowpass_hz, order=lowpass_order)
        rel_acc = lowpass(grid.sensor("seat_acc", copy=True), fs=1.0 / h, cutoff_hz=lowpass_hz, order=lowpass_order)
    lazy = dict(seat_rel_pos=partial(grid.sensor, "seat_pos"), seat_rel_vel=partial(grid.sensor, "seat_vel"),
                seat_rel_acc=rel_acc, rates=partial(grid.stacked, [f"{e.name}_rate" for e in model.elements]),
                angle=partial(grid.angle, model.angle_offset) if model.angle_joint is not None else None,
                qpos=grid.qpos)
    return Result(model=model, t=t, dt=h, omega_max=p.omega_max, stiffest=p.stiffest, deck=ds, seat_acc=seat_acc,
                  element_names=[e.name for e in model.elements], lengths=L, zones=Z, events=_events(model, t, Z),
                  body_pos=run.xp, lazy=lazy, lowpass_hz=lowpass_hz,
                  stepping="reference" if p.h_large is None else "adaptive", dt_large=p.h_large, steps=run.steps,
                  deck_input=deck, body_acc=body_acc)
