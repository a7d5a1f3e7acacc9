"""The rest state a run starts from: the static equilibrium of a model under gravity, its
springs' preload and (optionally) its step loads, solved on the compiled MuJoCo model.

A closed linkage's equality constraints (its closures) are solved with the time constant
the run will use: MuJoCo clamps it to 2·dt, and a closure's rest violation scales with its
square, so a rest state solved at another step starts the run with a spurious closure force
(a kick).  Units: qpos in MuJoCo's generalised coordinates (m, rad).
"""
from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np
from numpy.typing import ArrayLike

from sms_mj.engine.physics import SeatPhysics
from sms_mj.errors import InstabilityError

if TYPE_CHECKING:
    from sms_mj.models.base import SeatModel

REST_DT = 1e-4  # s: the largest step a rest state is solved at (static_equilibrium)
REST_POSITION_NOISE = 1e-12  # m or rad: the position error a rest state is taken to within (static_equilibrium)


def static_equilibrium(model: SeatModel, *, with_loads: bool = False,
                       extra_load: Mapping[str, Sequence[float]] | None = None, qpos0: ArrayLike | None = None,
                       dt: float = 1e-3, eq_tc: float | None = None) -> np.ndarray:
    """Static equilibrium under gravity, spring preload and (optionally) the static loads.

    Solves qacc(qpos, qvel = 0) = 0 (Newton–Powell, scipy ``root``) on the compiled model, so
    the returned state is an exact rest state of the simulated system.  ``extra_load``
    replaces the model's loads: {body: (fx, fy, fz)} in N.  ``eq_tc``: the equality
    constraints' time constant, s (None: the model's, clamped by MuJoCo to 2·step).  Returns
    qpos, shape (nq,).
    """
    m = model.compile(dt=dt)
    _set_eq_tc(m, eq_tc)
    ph = SeatPhysics(model, m)
    d = ph.d
    loads = model.loads if extra_load is None else extra_load
    # no step is taken here: a tiny step lifts MuJoCo's 2·dt floor on the constraints' time
    # constant, so the rest state is that of (nearly) hard constraints
    m.opt.timestep = min(dt, REST_DT)

    def set_loads() -> None:
        d.xfrc_applied[:] = 0
        if with_loads:
            for body, f in loads.items():
                d.xfrc_applied[m.body(body).id, :3] = f

    q = m.qpos0.copy() if qpos0 is None else np.asarray(qpos0, float).copy()

    def resid(x: np.ndarray) -> np.ndarray:
        d.qpos[:] = x
        d.qvel[:] = 0
        set_loads()
        mujoco.mj_forward(m, d)
        return d.qacc.copy()

    r0 = resid(q)
    scale = max(1.0, float(np.max(np.abs(r0))))
    # the residual cannot fall below the closures' noise floor: a 1e-12 m violation through an
    # equality of time constant tc = 2·dt (clamped) shows as (1/tc)²·1e-12 m/s² of acceleration
    tol = 1e-7 * scale + (1.0 / (2.0 * m.opt.timestep)) ** 2 * REST_POSITION_NOISE * (m.neq > 0)
    if np.all(np.isfinite(r0)) and np.max(np.abs(r0), initial=0.0) <= 1e-3 * tol:
        return q  # at rest already (a model built at its equilibrium): nothing to solve
    from scipy import optimize
    sol = optimize.root(resid, q, method="hybr", options=dict(xtol=1e-13))
    r = resid(sol.x)
    if not np.all(np.isfinite(r)) or np.max(np.abs(r)) > tol:
        # far from the start (a soft setting): settle by damped relaxation, then Newton again
        sol.x = _relax(model, m, d, q, set_loads)
        sol = optimize.root(resid, sol.x, method="hybr", options=dict(xtol=1e-13))
        r = resid(sol.x)
    for _ in range(3):  # polish (stiff closures make the finite-difference Jacobian poor)
        if np.all(np.isfinite(r)) and np.max(np.abs(r)) <= tol:
            break
        sol = optimize.root(resid, sol.x, method="lm", options=dict(xtol=1e-15, ftol=1e-15))
        r = resid(sol.x)
    if m.neq > 0 and m.nq == m.nv and np.all(np.isfinite(r)) and np.max(np.abs(r)) > tol:
        # stiff closures spoil the finite-difference Jacobian: Newton in the motions the closures
        # allow, then the floor of the closures' own directions measured (:func:`_polish_free`)
        sol.x, floor = _polish_free(m, d, resid, sol.x)
        r = resid(sol.x)
        tol = max(tol, floor)
    if not np.all(np.isfinite(sol.x)) or not np.all(np.isfinite(r)) or np.max(np.abs(r)) > tol:
        raise InstabilityError(f"static equilibrium of {model.name!r} not found (residual qacc {np.max(np.abs(r)):.3g})")
    return sol.x


def _set_eq_tc(m: Any, eq_tc: float | None) -> None:
    """Hold the equality constraints' time constant at ``eq_tc`` s (None: leave it)."""
    if eq_tc is not None and m.neq:
        m.eq_solref[:, 0] = np.maximum(m.eq_solref[:, 0], eq_tc)


def _cached_static(model: SeatModel, dt: float = 1e-3, qpos0: ArrayLike | None = None,
                   eq_tc: float | None = None) -> np.ndarray:
    """The unloaded static equilibrium, computed once per model description and step (a sweep
    simulates one model window after window; the rest state does not depend on the deck input).

    The step matters where the model has equality constraints: MuJoCo clamps their time
    constant to 2·dt, and a closure's rest violation scales with its square, so a rest state
    solved at another step starts the run with a spurious closure force (a kick)."""
    h = min(float(dt), REST_DT)
    key = (tuple(model.equality_solref), tuple(model.equality_solimp), model.gravity, h, eq_tc)
    cache = model.__dict__.setdefault("_static_cache", {})
    if key not in cache:
        cache[key] = static_equilibrium(model, dt=h, qpos0=qpos0, eq_tc=eq_tc)
    return cache[key].copy()


def _polish_free(m: Any, d: Any, resid: Callable[[np.ndarray], np.ndarray], q: np.ndarray, *,
                 h: float = 1e-6, iterations: int = 4) -> tuple[np.ndarray, float]:
    """Newton steps on the static residual (qacc) in the motions the closures allow: q + N s,
    N the closures' null space at q, the free-coordinate residual Np·qacc (Np = (NᵀMN)⁻¹NᵀM,
    which drops the closures' forces) and its Jacobian by central differences along N (a
    step along N violates the closures at second order only, alike in both directions).
    Returns (q, floor): floor = the largest row sum of |∂qacc/∂q| times REST_POSITION_NOISE,
    the residual that rounding of the positions alone leaves in the closures' directions
    (seat C's eight-element leaves with the segmented occupant: 1.8e10 (m/s²)/m, where the
    unit-inertia floor (1/τ)² is 8e8)."""
    from sms_mj.engine.timestep import equality_null_space

    M = np.zeros((m.nv, m.nv))
    for _ in range(iterations):
        r = resid(q)  # leaves d at q, forward done
        N = equality_null_space(m, d, forward=False)
        mujoco.mj_fullM(m, d, M)
        Np = np.linalg.solve(N.T @ M @ N, N.T @ M)
        J = np.column_stack([(Np @ resid(q + h * N[:, k]) - Np @ resid(q - h * N[:, k])) / (2 * h)
                             for k in range(N.shape[1])])
        step = N @ np.linalg.lstsq(J, -(Np @ r), rcond=None)[0]
        q = q + step
        if np.max(np.abs(step)) < REST_POSITION_NOISE:
            break
    r = resid(q)
    S = np.column_stack([(resid(q + h * e) - r) / h for e in np.eye(q.size)])
    return q, float(np.max(np.sum(np.abs(S), axis=1))) * REST_POSITION_NOISE


def _relax(model: SeatModel, m: Any, d: Any, q: np.ndarray, set_loads: Callable[[], None], *,
           seconds: float = 20.0) -> np.ndarray:
    """Rest state reached by integrating with added joint damping (the static path's start for
    Newton when the equilibrium is far from the model's reference pose).  Returns qpos."""
    from sms_mj.engine.timestep import joint_stiffest

    saved, saved_h, saved_i = m.dof_damping.copy(), m.opt.timestep, m.opt.integrator
    try:
        mujoco.mj_resetData(m, d)
        d.qpos[:] = q
        mujoco.mj_forward(m, d)
        # about critical damping for a 2 Hz suspension mode: c = 2 ω M_ii, ω = 4π rad/s
        m.dof_damping[:] = np.maximum(saved, 4 * np.pi * 2 * np.diag(_dense_mass(m, d)))
        wj, _ = joint_stiffest(m, d)
        m.opt.timestep = min(1e-3, 1.0 / wj) if wj > 0 else 1e-3  # stable for segment chains' hinges
        # joint damping on chain coordinates is stiff: integrate it implicitly
        m.opt.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
        n = int(seconds / m.opt.timestep)
        for _ in range(n):
            set_loads()
            mujoco.mj_step(m, d)
            if not np.all(np.isfinite(d.qpos)):
                break
            if np.max(np.abs(d.qvel)) < 1e-9:
                break
        return d.qpos.copy()
    finally:
        m.dof_damping[:] = saved
        m.opt.timestep = saved_h
        m.opt.integrator = saved_i


def _dense_mass(m: Any, d: Any) -> np.ndarray:
    M = np.zeros((m.nv, m.nv))
    mujoco.mj_fullM(m, d, M)
    return M
