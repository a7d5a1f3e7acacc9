"""Static analysis: Newton–Raphson with load control (eq. 2.19–2.23) and arc-length control.

Residual on the free dofs: R(q, λ) = f_int(q) − λ F_ref (eq. 2.23), F_ref = P + G
(``scale = "all"``, the thesis) or, with ``scale = "loads"``, gravity is first brought to
equilibrium and λ then scales P alone: R = f_int − G − λ P.

* Load control: λ = λ_end·k/steps; Newton on each increment (K_T Δq = −R) until
  ‖R‖ ≤ tol·max(1, ‖F_ref‖) and ‖Δq‖ ≤ tol·max(1, ‖q‖); an increment that fails is halved
  (down to 1/1024 of the nominal one).  At a limit point this stops short: ``converged`` is
  False and ``lambda`` is the last load factor reached (the thesis' C.1 behaviour) — unless
  Newton lands on another branch, which is reported as a probable snap-through jump.
* Displacement control (:func:`displacement_control`): one free dof prescribed, λ unknown.
* Arc-length (Crisfield's cylindrical form): unknowns (q, λ) with the constraint
  ‖Δq‖² = Δs² on the increment; the corrector solves the constraint's quadratic and keeps
  the root closest to the previous direction, so the path is followed through limit points
  and snap-through.  Δs adapts to the number of iterations (target 5).  It stops when λ
  reaches λ_end or after ``max_steps`` increments.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .assembly import Model


@dataclass
class StaticResult:
    """q: (ndof,) m/rad at the last converged point; lam: load factor reached; path: list of
    (λ, q) converged points, λ = 0 first."""

    q: np.ndarray
    lam: float
    converged: bool
    path: list = field(default_factory=list)
    iterations: int = 0
    message: str = ""


def _reference_load(model, scale):
    return model.P + model.G if scale == "all" else model.P


def _solve(K, r):
    """K⁻¹ r, or the least-squares (minimum-norm) step where K is singular — an unloaded
    mechanism, say a slack spring-pendulum, has no stiffness yet in its free direction.
    Non-finite K or r (an overflow) give a step of NaN, which the callers refuse."""
    if not (np.all(np.isfinite(K)) and np.all(np.isfinite(r))):
        return np.full(K.shape[1], np.nan)
    try:
        x = np.linalg.solve(K, r)
        if np.all(np.isfinite(x)):
            return x
    except np.linalg.LinAlgError:
        pass
    return np.linalg.lstsq(K, r, rcond=None)[0]


def _roundoff_floor(model, K):
    """Smallest residual norm (N) the internal forces can resolve: stiff members turn the
    rounding of their positions (eps·|X|) into force errors of order eps·K·|X|."""
    return 100 * np.finfo(float).eps * float(np.max(np.abs(np.diag(K)))) * max(1.0, float(np.max(np.abs(model.X0))))


def _newton(model, q, lam, fref, f0, tol, max_iter):
    free = model.free
    scale = max(1.0, float(np.linalg.norm(fref[free])), float(np.linalg.norm(f0[free])))
    for it in range(1, max_iter + 1):
        f, K = model.internal(q)
        r = f[free] - f0[free] - lam * fref[free]
        dq = _solve(K[np.ix_(free, free)], -r)
        if not np.isfinite(np.linalg.norm(dq)):
            return q, None, it  # None: not converged because the arithmetic overflowed
        q = q.copy()
        q[free] += dq
        small_r = np.linalg.norm(r) <= max(tol * scale, _roundoff_floor(model, K))
        if small_r and np.linalg.norm(dq) <= tol * max(1.0, np.linalg.norm(q[free])):
            return q, True, it
    return q, False, max_iter


def solve(model: Model, *, control="load", steps=10, tol=1e-10, max_iter=30, lambda_end=1.0, scale="all",
          arc_length=None, max_steps=500, q0=None):
    """Static equilibrium path.  Returns :class:`StaticResult`.  A path that leaves the
    floating-point range (loads too large for the structure) stops, not converged, with a
    message saying so; numpy's overflow warnings are not printed on the way."""
    kw = dict(tol=tol, max_iter=max_iter, lambda_end=lambda_end, scale=scale, arc_length=arc_length,
              max_steps=max_steps)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        r = _path(model, control=control, steps=steps, q0=q0, **kw)
        soft = _softened(model) if not r.converged and q0 is None else None
        if soft is not None:
            s = _path(soft, control=control, steps=steps, q0=None, **kw)
            if s.converged:  # Newton at the full load from the soft-bar equilibrium
                r2 = _path(model, control="load", steps=1, q0=s.q, **kw)
                if r2.converged:
                    return StaticResult(r2.q, r2.lam, True, [s.path[0], *r2.path[1:]], s.iterations + r2.iterations,
                                        r2.message)
        return r


SOFT_EA = 1e11  # N: the bars' E·A in the stiffness continuation of :func:`solve`


def _softened(model):
    """``model`` with every bar's E·A capped at SOFT_EA (same nodes, masses and loads), or
    None where no bar is stiffer.  From a far start, Newton on a mechanism of very stiff bars
    fails: a step's rotation stretches them by its square, which at E·A = 1e13 N gives a
    residual of 1e9 N (seat A's identified links, from the file's geometry with its spring
    preloaded).  Their equilibrium with softer bars is within force/E·A of the stiff one,
    from where :func:`solve` takes Newton at the full load."""
    import copy
    import dataclasses

    groups, changed = [], False
    for g, dofs, Xe in model.groups:
        if g.type == "bar" and np.any(g.params["E"] * g.params["A"] > SOFT_EA):
            g = dataclasses.replace(g, params={**g.params, "E": np.minimum(g.params["E"], SOFT_EA / g.params["A"])})
            changed = True
        groups.append((g, dofs, Xe))
    if not changed:
        return None
    soft = copy.copy(model)
    soft.groups = groups
    return soft


def _path(model, *, control, steps, tol, max_iter, lambda_end, scale, arc_length, max_steps, q0):
    q = np.zeros(model.ndof) if q0 is None else q0.copy()
    f0 = np.zeros(model.ndof)
    if scale == "loads":
        g = solve(model_with_loads(model, P=np.zeros(model.ndof)), control="load", steps=steps, tol=tol,
                  max_iter=max_iter, scale="all")
        if not g.converged:
            return StaticResult(g.q, 0.0, False, [], g.iterations, "gravity alone did not converge")
        q = g.q
        f0 = model.G.copy()
    fref = _reference_load(model, scale)
    if control == "arc-length":
        return _arc_length(model, q, fref, f0, tol, max_iter, lambda_end, arc_length, max_steps)
    path = [(0.0, q.copy())]
    lam, dlam_nom = 0.0, lambda_end / steps
    dlam, total_it = dlam_nom, 0
    jumps, last_move, overflow = [], None, False
    while abs(lam) < abs(lambda_end) - 1e-14 * abs(lambda_end):
        target = lam + dlam
        if (dlam > 0 and target > lambda_end) or (dlam < 0 and target < lambda_end):
            target = lambda_end
        qn, ok, it = _newton(model, q, target, fref, f0, tol, max_iter)
        total_it += it
        overflow = ok is None
        if ok:
            move = float(np.linalg.norm(qn[model.free] - q[model.free])) / abs(target - lam)
            if last_move is not None and move > 20 * last_move:
                jumps.append(lam)
            last_move = move
            q, lam = qn, target
            path.append((lam, q.copy()))
            dlam = min(dlam_nom, 2 * dlam) if dlam_nom > 0 else max(dlam_nom, 2 * dlam)
        else:
            dlam /= 2
            if abs(dlam) < abs(dlam_nom) / 1024:
                return StaticResult(q, lam, False, path, total_it, _overflow(fref) if overflow else
                                    f"no equilibrium beyond λ = {lam:.6g} under load control (limit point?); "
                                    "use control = \"arc-length\" to follow the path")
    msg = ""
    if jumps:
        msg = (f"the increment after λ = {jumps[0]:.6g} moved the structure over 20 times further per unit load than "
               "the one before: probably a snap-through jump to another branch; use control = \"arc-length\" to "
               "follow the path")
    return StaticResult(q, lam, True, path, total_it, msg)


def displacement_control(model, dof, value, *, q0=None, lam0=0.0, tol=1e-10, max_iter=50, scale="all"):
    """Equilibrium with free dof ``dof`` held at ``value`` (m or rad) and the load factor λ
    unknown (displacement control): Newton on (q_free∖dof, λ) with the Jacobian
    [K_T(:, free∖dof) | −F_ref].  Returns (q (ndof,), λ, converged)."""
    free = model.free
    if dof not in free:
        raise ValueError(f"dof {dof} is not free")
    fref = _reference_load(model, scale)
    f0 = model.G if scale == "loads" else np.zeros(model.ndof)
    others = free[free != dof]
    q = np.zeros(model.ndof) if q0 is None else q0.copy()
    q[dof] = value
    lam = lam0
    for _ in range(max_iter):
        f, K = model.internal(q)
        r = f[free] - f0[free] - lam * fref[free]
        J = np.concatenate([K[np.ix_(free, others)], -fref[free][:, None]], axis=1)
        dx = _solve(J, -r)
        q[others] += dx[:-1]
        lam += dx[-1]
        if np.linalg.norm(dx[:-1]) <= tol * max(1.0, np.linalg.norm(q[free])) and abs(dx[-1]) <= tol * max(1.0, abs(lam)):
            return q, lam, True
    return q, lam, False


def rest(model):
    """The static equilibrium of ``model`` under its own loads (gravity and P), found as a
    seat file is drawn: near its rest state.  Newton at the full load from the drawn state
    first, then load control in ten steps (a preloaded spring on a stop has no equilibrium at
    λ = 0, so the path must start loaded), then arc-length control to λ = 1 (a limit point on
    the way, or a one-sided contact the iterates open).  Returns the first converged
    :class:`StaticResult`, or the last one tried (``converged`` False) where none converges."""
    st = solve(model, control="load", steps=1)
    if not st.converged:
        st = solve(model, control="load", steps=10)
    if not st.converged:
        st = solve(model, control="arc-length", steps=10)
    return st


def model_with_loads(model, *, P):
    """A shallow copy of ``model`` with a different load vector P (ndof,)."""
    m = object.__new__(Model)
    m.__dict__.update(model.__dict__)
    m.P = P
    return m


def _arc_length(model, q, fref, f0, tol, max_iter, lambda_end, ds, max_steps):
    free = model.free
    fr = fref[free]
    scale = max(1.0, float(np.linalg.norm(fr)))
    lam = 0.0
    path = [(0.0, q.copy())]
    # first predictor: tangent displacement for a small load factor
    _, K = model.internal(q)
    dq_t = _solve(K[np.ix_(free, free)], fr)
    if not np.isfinite(np.linalg.norm(dq_t)):
        return StaticResult(q, lam, False, path, 0, _overflow(fref))
    if ds is None:
        ds = 0.05 * abs(lambda_end) * float(np.linalg.norm(dq_t))
    prev = dq_t / np.linalg.norm(dq_t) * np.sign(lambda_end)
    prev_dlam_sign = np.sign(lambda_end)
    total_it = 0
    ds_min = ds * 1e-6
    overflow = False
    for _step in range(max_steps):
        _, K = model.internal(q)
        Kf = K[np.ix_(free, free)]
        dq_t = _solve(Kf, fr)
        # predictor direction: keep going the way the path went
        sign = np.sign(prev @ dq_t) if prev is not None and abs(prev @ dq_t) > 1e-14 else prev_dlam_sign
        dlam = sign * ds / np.linalg.norm(dq_t)
        Dq = dlam * dq_t
        Dlam = dlam
        qi = q.copy()
        qi[free] += Dq
        ok = False
        for it in range(1, max_iter + 1):
            f, K = model.internal(qi)
            r = f[free] - f0[free] - (lam + Dlam) * fr
            overflow = not (np.isfinite(np.linalg.norm(r)) and np.all(np.isfinite(K)))
            if overflow:
                break
            if np.linalg.norm(r) <= max(tol * scale, _roundoff_floor(model, K)) and it > 1:
                ok = True
                break
            Kf = K[np.ix_(free, free)]
            a = _solve(Kf, -r)
            b = _solve(Kf, fr)
            # ‖Dq + a + δλ b‖² = ds²
            c2 = b @ b
            c1 = 2 * b @ (Dq + a)
            c0 = (Dq + a) @ (Dq + a) - ds * ds
            disc = c1 * c1 - 4 * c2 * c0
            if disc < 0:
                break
            roots = [(-c1 + np.sqrt(disc)) / (2 * c2), (-c1 - np.sqrt(disc)) / (2 * c2)]
            cand = [(Dq + a + r_ * b) for r_ in roots]
            k = int(np.argmax([c @ Dq for c in cand]))
            dl = roots[k]
            step = cand[k] - Dq
            Dq = cand[k]
            Dlam += dl
            qi[free] += step
        total_it += it
        if not ok:
            ds /= 2
            if ds < ds_min:
                return StaticResult(q, lam, False, path, total_it,
                                    _overflow(fref) if overflow else "arc-length step could not converge")
            continue
        prev = Dq
        prev_dlam_sign = np.sign(Dlam) if Dlam != 0 else prev_dlam_sign
        lam_new = lam + Dlam
        if (lam - lambda_end) * (lam_new - lambda_end) <= 0 and _step > 0 and lam_new != lam:
            # crossed λ_end: land on it exactly with a load-controlled Newton from here
            qn, okn, itn = _newton(model, qi, lambda_end, fref, f0, tol, max_iter)
            total_it += itn
            if okn:
                path.append((lambda_end, qn.copy()))
                return StaticResult(qn, lambda_end, True, path, total_it, "")
        q, lam = qi, lam_new
        path.append((lam, q.copy()))
        ds = ds * min(2.0, max(0.5, np.sqrt(5.0 / max(it, 1))))
    return StaticResult(q, lam, False, path, total_it, f"λ_end not reached in {max_steps} arc-length steps")


def _overflow(fref):
    """The message of a path that left the floating-point range."""
    return (f"the solution is not finite (the arithmetic overflowed): the loads ([[load]] fx, fy, m and gravity; "
            f"the largest is {float(np.max(np.abs(fref))):.3g}) are too large for this structure; accepted loads "
            "whose displacements stay finite")
