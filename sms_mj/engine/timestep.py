"""Time-step choice from the stiffest element (measurements and reasons: ``docs/engine.md``,
"Time step" and "Adaptive stepping").  Units: s, rad/s, 1/s, kg, N/m.

The reference step h_S.  Each element acts on the mass m_eff = 1/(J M⁻¹ Jᵀ) along it at the
starting configuration; a spring's highest frequency is ω = √(k_max/m_eff) (k_max: the
largest tangent stiffness its law reaches, the bottomed one), a damper's rate is c/m_eff,
and the joints' own springs (the hinges of beam segment chains) give the largest eigenvalue
of M⁻¹K.  h_S = min(ACCURATE/ω_max, h_max, shortest input feature/200), ACCURATE = 0.3 (RK4
is accurate at h·ω ≈ 0.2–0.5, notes/mujoco-4.md).  A law whose force jumps by ΔF at the
distance ℓ from its free length (the legacy bottoming) also bounds it (:func:`jump_step`):
h ≤ √(2·JUMP_EPS·ℓ·m_eff/ΔF) (the position error) and h ≤ 2·JUMP_EPS_V·ℓ·√(k0·m_eff)/ΔF
(the velocity error).  A requested step with h·ω_max above the integrator's stability bound
(:data:`STABLE`) is refused.

The adaptive path (:mod:`sms_mj.engine.adaptive`) measures each spring on its constrained
effective mass m_c = 1/(J N (Nᵀ M N)⁻¹ Nᵀ Jᵀ) at the rest state, N the motions the closures
allow.  While the deck moves its ceiling is the large step (:func:`large_step`)

    h_L = min(LARGE_MAX, DAMP_ACCURATE/λ_d, ACCURATE/ω_j, HOT/(REST_MARGIN·ω_rest),
              LINEAR_HOT/ω_lin, feature/FEATURE_STEPS),

λ_d the largest decay rate (a damper's c/m_c, or the linearised system's fastest overdamped
mode where that is faster), ω_j the joints' springs, ω_rest = max √(k(L_0)/m_c) over the
springs at rest, ω_lin the same over a segmented occupant's linear links (which never turn
hot; the other springs' ω_rest leaves them out);
it is taken only where h_L > LARGE_GAIN·h_S.  Once the deck is quiet for
good the ceiling is h_Q = h_L·2^j ≤ min(QUIET_MAX, the same bounds without the input's)
(:func:`quiet_step`).  The bound that decides each step: at a sample (L, V) a spring allows
HOT·√(m_c/k), k its largest tangent stiffness at five probes in L ± 2|V|h, and only h_S where
a probe lies past the law's own limit or the reach crosses a zone boundary of a law whose
force jumps.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from numpy.typing import ArrayLike

from sms_mj import _kernels
from sms_mj.errors import InputError

if TYPE_CHECKING:
    from sms_mj.engine.physics import SeatPhysics
    from sms_mj.models.base import Element, SeatModel

IntegratorName = Literal["RK4", "EULER", "IMPLICITFAST", "IMPLICIT"]  # the keys of STABLE (upper case)
Integrator = Literal["RK4", "euler", "implicitfast", "implicit"] | IntegratorName  # as a caller names it (any case)

ACCURATE = 0.3
STABLE: dict[str, float] = {"RK4": 2.5, "EULER": 1.8, "IMPLICITFAST": 1.8, "IMPLICIT": 1.8}  # h·ω_max bounds
LARGE_MAX = 8e-3  # s: the largest step of the adaptive path while the deck moves
QUIET_MAX = 16e-3  # s: the largest step once the deck is quiet for good (quiet_step)
DAMP_ACCURATE = 2.0  # h·λ bound of a damper's rate c/m_eff on the large step (RK4 is stable to 2.78 on a decaying mode)
FEATURE_STEPS = 50  # large steps per shortest input feature
REST_MARGIN = 1.4  # h_L·ω_rest ≤ 0.3/REST_MARGIN: the rest state's springs leave room before a sample is hot (a speed knob: HOT decides)
HOT = 0.3  # h·ω bound of a spring's tangent stiffness on its constrained mass, on an adaptive step (the detector)
# h·ω bound of a segmented occupant's linear links on the large step (their modes are the
# published model's, damped: ζ 0.19 at 41 Hz, the others overdamped): RK4 at h·ω = 0.6 keeps
# |R| = 0.9997 (0.03 % of amplitude a step) and the frequency within 0.1 %; a linear spring
# never turns hot, so it needs no REST_MARGIN.  The seat's own springs keep HOT/REST_MARGIN.
LINEAR_HOT = 0.6
LARGE_GAIN = 1.5  # the adaptive path is taken only where h_L > LARGE_GAIN·h_S


def stiffest(model: SeatModel, meff: np.ndarray) -> tuple[float, str | None, str]:
    """(ω_max rad/s, element name, description) of the stiffest element; ``meff``: the mass
    along each element, kg, shape (n_elements,) (``SeatPhysics.effective_masses``)."""
    best: tuple[float, str | None, str] = (0.0, None, "")
    for el, me in zip(model.elements, meff):
        if not np.isfinite(me):
            continue
        if el.is_spring:
            w = math.sqrt(el.max_stiffness() / me)
            why = f"k_max={el.max_stiffness():.4g} N/m on m_eff={me:.4g} kg"
        else:
            w = el.params["c"] / me
            why = f"c={el.params['c']:.4g} N·s/m on m_eff={me:.4g} kg"
        if w > best[0]:
            best = (w, el.name, why)
    return best


JUMP_EPS = 1e-6
JUMP_EPS_V = 1e-4


def jump_step(model: SeatModel, meff: np.ndarray) -> float:
    """Largest step that resolves every force jump, s (inf without jumps)."""
    h = math.inf
    for el, me in zip(model.elements, meff):
        fj = getattr(el.module, "force_jump", None)
        if fj is None or not np.isfinite(me):
            continue
        dF, ell = fj(*el.param_tuple())
        if dF > 0:
            h = min(h, math.sqrt(2 * JUMP_EPS * ell * me / dF),
                    2 * JUMP_EPS_V * ell * math.sqrt(el.params["k0"] * me) / dF)
    return h


def joint_stiffest(m: Any, d: Any) -> tuple[float, str | None]:
    """(ω_max rad/s, joint name) of the joints' own springs (MuJoCo joint stiffness: the
    hinges of beam segment chains): the largest eigenvalue of M⁻¹K at the current state,
    K the diagonal of the joint stiffnesses.  (0, None) without stiff joints."""
    import mujoco

    k = np.zeros(m.nv)
    for j in range(m.njnt):
        if m.jnt_stiffness[j] > 0:
            k[m.jnt_dofadr[j]] = m.jnt_stiffness[j]
    if not np.any(k > 0):
        return 0.0, None
    mujoco.mj_forward(m, d)
    M = np.zeros((m.nv, m.nv))
    mujoco.mj_fullM(m, d, M)
    # restrict to the motions the equality constraints allow (a welded closing segment does not
    # rotate against what it is welded to)
    N = equality_null_space(m, d, forward=False)
    K = np.diag(k)
    lam, vec = np.linalg.eig(np.linalg.solve(N.T @ M @ N, N.T @ K @ N))
    i = int(np.argmax(lam.real))
    dof = int(np.argmax(np.abs(N @ vec[:, i].real)))
    jnt = int(m.dof_jntid[dof])
    return float(np.sqrt(max(lam.real[i], 0.0))), mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, jnt)


def equality_null_space(m: Any, d: Any, *, forward: bool = True) -> np.ndarray:
    """(nv, nv − rank): an orthonormal basis of the joint velocities that the equality
    constraints (the closures) allow at the current state (the identity without any)."""
    import mujoco

    if forward:
        mujoco.mj_forward(m, d)
    rows = np.flatnonzero(d.efc_type[:d.nefc] == mujoco.mjtConstraint.mjCNSTR_EQUALITY)
    if not rows.size:
        return np.eye(m.nv)
    J = equality_rows_jacobian(m, d, rows)
    _, sv, vt = np.linalg.svd(J)
    rank = int(np.sum(sv > 1e-9 * (sv[0] if sv.size else 1.0)))
    return vt[rank:].T


def equality_rows_jacobian(m: Any, d: Any, rows: np.ndarray) -> np.ndarray:
    """The constraint Jacobian's ``rows`` (indices into d.efc_*), dense: (len(rows), nv)."""
    return d.efc_J.reshape(d.nefc, m.nv)[rows] if d.efc_J.size == d.nefc * m.nv else _dense_efc_J(m, d)[rows]


def _dense_efc_J(m: Any, d: Any) -> np.ndarray:
    import mujoco

    J = np.zeros((d.nefc, m.nv))
    mujoco.mju_sparse2dense(J, d.efc_J, d.efc_J_rownnz, d.efc_J_rowadr, d.efc_J_colind)
    return J


def choose(model: SeatModel, physics: SeatPhysics, *, dt: float | None = None, integrator: Integrator = "RK4",
           h_max: float = 1e-3, shortest: float = math.inf) -> tuple[float, float, str | None]:
    """Return (dt s, ω_max rad/s, element name).  Raises InputError for an unstable ``dt``."""
    meff = physics.effective_masses()
    w, name, why = stiffest(model, meff)
    wj, jname = joint_stiffest(physics.m, physics.d)
    if wj > w:
        w, name, why = wj, jname, f"hinge stiffnesses (segment chain), ω = {wj:.4g} rad/s"
    auto = min(h_max, ACCURATE / w if w > 0 else h_max, shortest / 200.0, jump_step(model, meff))
    if dt is None:
        return auto, w, name
    if not (np.isfinite(dt) and dt > 0):
        raise InputError(f"dt {dt!r} is out of range: accepted dt > 0 s")
    limit = STABLE[integrator.upper()]
    if w * dt > limit:
        raise InputError(
            f"dt {dt:g} s is unstable for element '{name}' ({why}): h·ω_max = {w * dt:.3g} > {limit} "
            f"({integrator} stability bound); use dt <= {stable_suggestion(limit, w):.3g} s (accurate: {auto:.3g} s)")
    return float(dt), w, name


def stable_suggestion(limit: float, w: float, digits: int = 3) -> float:
    """The step that a refusal suggests, s: limit/ω rounded down to ``digits`` significant
    digits, and one unit of the last digit lower where ω times it (as printed) still rounds
    above ``limit`` (limit/ω a short decimal to a float step), so that the suggested step is
    itself accepted."""
    x = limit / w
    e = 10.0 ** (math.floor(math.log10(x)) - digits + 1)
    n = math.floor(x / e)
    while n > 1 and w * float(f"{n * e:.{digits}g}") > limit:
        n -= 1
    return float(f"{n * e:.{digits}g}")


_LOOPS: dict[tuple[Any, int], Callable[..., Any]] = {}


def _stiffness_loop(kernel: Callable[..., float], nparams: int) -> Callable[..., Any]:
    """A compiled loop out[i] = |F(L_i + e) − F(L_i − e)|/(2e), e = eps·max(1, |L_i|), over the
    law's own scalar kernel (the one the native callback calls) with scalar parameters."""
    key = (kernel, nparams)
    if key not in _LOOPS:
        ps = ", ".join(f"p{i}" for i in range(nparams))
        src = (f"def loop(out, L, V, eps, {ps}):\n"
               f"    for i in range(out.size):\n"
               f"        e = eps * max(1.0, abs(L[i]))\n"
               f"        out[i] = abs(kernel(L[i] + e, V[i], {ps}) - kernel(L[i] - e, V[i], {ps})) / (2.0 * e)\n")
        from sms_mj._jit import generated

        _LOOPS[key] = generated("loop", src, {"kernel": kernel})
    return _LOOPS[key]


def tangent_stiffness(el: Element, L: ArrayLike, V: ArrayLike, eps: float = 1e-7) -> np.ndarray:
    """dF/dL of element ``el`` at lengths ``L`` (m) and rates ``V`` (m/s), N/m, shape of L
    (central difference of the law itself; a force jump within ±eps gives a huge value)."""
    L = np.ascontiguousarray(L, dtype=np.float64)
    V = np.array(np.broadcast_to(V, L.shape), dtype=np.float64)  # a writeable copy
    p = el.param_tuple()
    out = np.empty(L.size)
    kernel = el.module.force_kernel  # a dispatcher once the law's module is compiled
    plain = getattr(kernel, "py_func", kernel)
    if _kernels.fast(plain, 2 * L.size) is plain:  # a few lengths, numba not loaded: in Python
        for i, (x, v) in enumerate(zip(L.ravel().tolist(), V.ravel().tolist())):
            e = eps * max(1.0, abs(x))
            out[i] = abs(plain(x + e, v, *p) - plain(x - e, v, *p)) / (2.0 * e)
    else:
        _stiffness_loop(kernel, len(p))(out, L.ravel(), V.ravel(), eps, *p)
    return out.reshape(L.shape)



Rates = tuple[float, float, float, float]


def is_linear(model: SeatModel, el: Element) -> bool:
    """Whether ``el`` is one of a segmented occupant's linear links (``model.occupant``'s
    ``links``): one stiffness everywhere, no zones, bound by LINEAR_HOT on the large step."""
    return el.law == "linear_spring" and el.name in (model.occupant or {}).get("links", ())


def rates(model: SeatModel, physics: SeatPhysics, meff: np.ndarray) -> Rates:
    """(λ_d 1/s, ω_j rad/s, ω_rest rad/s, ω_lin rad/s): the largest decay rate (a damper's
    c/m_c, or :func:`overdamped_rate` of the system where dampers share a mass), the joints'
    own springs' frequency, the springs' frequency at the starting (rest) state (an occupant's
    linear links apart: ω_lin, :func:`is_linear`), the rates that bound :func:`large_step` and
    :func:`quiet_step`."""
    lam_d = 0.0
    for el, me in zip(model.elements, meff):
        if not el.is_spring and np.isfinite(me):
            lam_d = max(lam_d, el.params["c"] / me)
    wj, _ = joint_stiffest(physics.m, physics.d)
    L, V = physics.element_lengths(), physics.element_rates()
    springs = [(i, el, me) for i, (el, me) in enumerate(zip(model.elements, meff)) if el.is_spring and np.isfinite(me)]
    w_rest = max([math.sqrt(float(tangent_stiffness(el, np.array([L[i]]), np.array([V[i]]))[0]) / me)
                  for i, el, me in springs if not is_linear(model, el)] or [0.0])
    # a linear spring's one stiffness, as adaptive._Checked reads it (its bound then holds exactly)
    w_lin = max([math.sqrt(el.max_stiffness() / me) for i, el, me in springs if is_linear(model, el)] or [0.0])
    return max(lam_d, overdamped_rate(physics.m, physics.d)), wj, w_rest, w_lin


def overdamped_rate(m: Any, d: Any, eps: float = 1e-6) -> float:
    """The largest decay rate −λ, 1/s, of the real negative eigenvalues of the model linearised
    about its current state, on the motions the closures allow (0 where there is none).

    The first-order system [[0, I], [−K, −C]], with K = −∂q̈/∂q and C = −∂q̈/∂q̇ (central
    differences of step ``eps``) projected on the closures' null space N by the mass-weighted
    (NᵀMN)⁻¹NᵀM, as :func:`sms_mj.engine.modes.linearised_modes` forms it.  Two dampers that
    share a light mass (a segmented occupant's lumbar and thoracic links on its lower torso)
    decay faster than either damper's own c/m_c says; RK4 is stable on a decaying mode only to
    h·λ = 2.785.  ``d``'s state is restored (hinge and slide joints: nq = nv; 0 otherwise)."""
    import mujoco

    nv = m.nv
    if m.nq != nv or nv == 0:
        return 0.0
    q0, v0 = d.qpos.copy(), d.qvel.copy()

    def qacc(q: np.ndarray, v: np.ndarray) -> np.ndarray:
        d.qpos[:], d.qvel[:] = q, v
        mujoco.mj_forward(m, d)
        return d.qacc.copy()

    Aq, Av = np.empty((nv, nv)), np.empty((nv, nv))
    for i in range(nv):
        e = np.zeros(nv)
        e[i] = eps
        Aq[:, i] = (qacc(q0 + e, v0) - qacc(q0 - e, v0)) / (2 * eps)
        Av[:, i] = (qacc(q0, v0 + e) - qacc(q0, v0 - e)) / (2 * eps)
    d.qpos[:], d.qvel[:] = q0, v0
    N = equality_null_space(m, d)  # runs mj_forward at the restored state
    M = np.zeros((nv, nv))
    mujoco.mj_fullM(m, d, M)
    Np = np.linalg.solve(N.T @ M @ N, N.T @ M)
    r = N.shape[1]
    lam = np.linalg.eigvals(np.block([[np.zeros((r, r)), np.eye(r)], [Np @ Aq @ N, Np @ Av @ N]]))
    real = lam.real[(np.abs(lam.imag) <= 1e-9 * np.abs(lam)) & (lam.real < 0)]
    return max(0.0, float(-real.min(initial=0.0)))


def _bounded(h_max: float, lam_d: float, wj: float, w_rest: float, w_lin: float = 0.0) -> float:
    """min(h_max, DAMP_ACCURATE/λ_d, ACCURATE/ω_j, HOT/(REST_MARGIN·ω_rest), LINEAR_HOT/ω_lin),
    s; each bound only where it is below h_max (a vanishing rate would overflow the division)."""
    return min(h_max, DAMP_ACCURATE / lam_d if lam_d * h_max > DAMP_ACCURATE else h_max,
               ACCURATE / wj if wj * h_max > ACCURATE else h_max,
               HOT / (REST_MARGIN * w_rest) if REST_MARGIN * w_rest * h_max > HOT else h_max,
               LINEAR_HOT / w_lin if w_lin * h_max > LINEAR_HOT else h_max)


def large_step(model: SeatModel, physics: SeatPhysics, meff: np.ndarray, *, h_small: float, shortest: float = math.inf,
               h_max: float = LARGE_MAX, rates_: Rates | None = None) -> float | None:
    """The adaptive path's large step h_L, s (rule in the module docstring), or None where it
    would not pay (h_L ≤ LARGE_GAIN·h_small).  meff: the elements' effective masses, kg
    (``physics.effective_masses(constrained=True)`` at the starting state); rates_: their
    :func:`rates`, computed here when not given."""
    # the springs at the starting state (the rest state): h_L must leave it inside the
    # accurate bound, or every sample near rest would be hot
    h = min(_bounded(h_max, *(rates_ or rates(model, physics, meff))), shortest / FEATURE_STEPS)
    return h if h > LARGE_GAIN * h_small else None


def quiet_step(model: SeatModel, physics: SeatPhysics, meff: np.ndarray, *, h_large: float, h_max: float = QUIET_MAX,
               rates_: Rates | None = None) -> float:
    """The largest step once the deck is quiet for good (the free settling after a window's
    impacts, :func:`sms_mj.engine.adaptive.step`'s ``h_quiet``): the bounds of h_L without
    the input's (there is none), up to ``h_max``, rounded down to h_large·2^j (≥ h_large), s;
    rates_ as for :func:`large_step`."""
    h = _bounded(h_max, *(rates_ or rates(model, physics, meff)))
    return h_large * 2.0 ** max(0, math.floor(math.log2(h / h_large) + 1e-9))
