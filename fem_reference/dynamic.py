"""Dynamic analysis: M q̈ + f_int(q) + f_d(q, q̇) = P + G with prescribed (deck) dofs.

Partition into free (f) and prescribed (p) dofs; q_p(t), q̇_p(t), q̈_p(t) come from the
deck motion (zero for plain supports).  On the free dofs

    M_ff q̈_f = P_f + G_f − f_int,f(q) − f_d,f(q, q̇) − M_fp q̈_p(t).

Two integrators:

* ``radau`` / ``bdf``: scipy's stiff implicit methods (the counterparts of MATLAB's ode15s,
  appendix F.2) on y = (q_f, q̇_f) with the analytic Jacobian
  [[0, I], [−M_ff⁻¹ (K_T + ∂f_d/∂q)_ff, −M_ff⁻¹ (∂f_d/∂q̇)_ff]]; every free dof needs mass.
* ``hht`` (α ∈ [−1/3, 0], β = (1 − α)²/4, γ = ½ − α) and ``newmark`` (α = 0, average
  acceleration): fixed step, Newton on q_{n+1} with the consistent tangent
  M/(βh²) + (1 + α)(K_T + ∂f_d/∂q + γ/(βh) ∂f_d/∂q̇).  Massless dofs are allowed.

The loads P are applied as a step at t = 0 (in deck axes: on a pitching deck they turn with
it); the start is the static equilibrium under
gravity (``start = "static"``) or the undeformed state.  Outputs may be low-passed with a
zero-phase Butterworth filter (appendix F.2).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy import linalg
from scipy.integrate import solve_ivp

from .errors import ConvergenceError, StructureError
from .static import model_with_loads, rest as static_rest


@dataclass
class DynamicResult:
    """t (nt,) s; q, qd, qdd (nt, ndof) in m, m/s, m/s² (rad for θ); lengths/forces: element
    name → (nt,) m / N; stats of the integrator."""

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    lengths: dict = field(default_factory=dict)
    forces: dict = field(default_factory=dict)
    stats: dict = field(default_factory=dict)


def _load_function(model, motion):
    """External load P(t) + G: the [[load]] forces are in deck axes, so on a pitching deck
    they turn with it (P(t) = R(θ_d) P0 per node; moments unchanged); gravity stays vertical."""
    P0, G = model.P, model.G
    if motion is None or not getattr(motion, "has_pitch", False) or not np.any(P0):
        return lambda t: P0 + G
    Pxy = P0.reshape(-1, 3)

    def fext(t):
        th = float(motion.origin(np.array([t]))[3][0])
        c, s = np.cos(th), np.sin(th)
        out = Pxy.copy()
        out[:, 0] = c * Pxy[:, 0] - s * Pxy[:, 1]
        out[:, 1] = s * Pxy[:, 0] + c * Pxy[:, 1]
        return out.ravel() + G

    return fext


class _Prescribed:
    """q_p, q̇_p, q̈_p on the fixed dofs: each fixed dof of a deck (excitation) node follows
    the deck in its own direction, the fixed dofs of other nodes stay at 0 (supports).

    A deck node fixed in u and v is carried by the deck: (u, v) = O + R(θ_d) ρ − ρ, and θ,
    where fixed, = θ_d.  A deck node fixed in one translation only (a carriage on a rail
    fixed to the deck) has that inertial displacement prescribed from the same deck motion,
    the other free: exact while the deck does not pitch, for then the deck axes stay
    parallel to the inertial ones.  Under pitch such a rail turns with the deck, and its
    constraint acts along the rotated axis, a combination of the node's inertial u and v
    that the dof layout (three inertial dofs per node, each free or prescribed) cannot
    express; the case is refused (:class:`StructureError`) rather than run with the rail
    held along the inertial axis."""

    def __init__(self, model, motion):
        self.model, self.motion = model, motion
        s = model.structure
        self.nodes = s.excitation["nodes"] if (motion is not None and s.excitation) else np.zeros(0, int)
        fm = model.fixed_mask.reshape(-1, 3)
        self.mask = np.array([[fm[j, 0], fm[j, 1], fm[j, 2] and j not in model.inactive_theta]
                              for j in self.nodes], dtype=bool).reshape(-1, 3)
        if getattr(motion, "has_pitch", False):
            for j, (fu, fv, _) in zip(self.nodes, self.mask):
                if fu != fv:
                    name = s.node_names[j]
                    raise StructureError(f"{s.path}: deck node {name!r} has only {'u' if fu else 'v'} fixed (a rail "
                                         "on the deck) and the deck pitches: the FEM cannot hold a node on a rail "
                                         "that turns with the deck; accepted for this structure: heave and surge "
                                         "(the channels az and ax; no pitch_acc)")

    def __call__(self, t):
        m = self.model
        q = np.zeros(m.ndof)
        v = np.zeros(m.ndof)
        a = np.zeros(m.ndof)
        if self.nodes.size:
            d, vel, acc, th, om, al = self.motion.node_motion(np.array([t]), m.X0[self.nodes])
            for k, j in enumerate(self.nodes):
                fu, fv, ft = self.mask[k]
                for i, fixed in ((0, fu), (1, fv)):
                    if fixed:
                        q[3 * j + i], v[3 * j + i], a[3 * j + i] = d[0, k, i], vel[0, k, i], acc[0, k, i]
                if ft:
                    q[3 * j + 2], v[3 * j + 2], a[3 * j + 2] = th[0], om[0], al[0]
        return q, v, a


MAX_OUTPUT_STEPS = 2_000_000  # output samples of one run, unless allow_large
MAX_RESULT_BYTES = 4 * 2 ** 30  # bytes of result arrays of one run, unless allow_large


def check_work(model, *, duration, dt, allow_large=False):
    """Refuse, before anything is allocated, a run whose output grid (duration/dt + 1
    samples) exceeds MAX_OUTPUT_STEPS or whose result arrays (q, v, a of every degree of
    freedom, plus a length and a force per element) exceed MAX_RESULT_BYTES.  Raises
    :class:`StructureError` with the numbers; ``allow_large=True`` skips the check."""
    if not (math.isfinite(duration) and math.isfinite(dt) and 0 < dt <= duration):
        raise StructureError(f"duration {duration!r} s and dt {dt!r} s: need finite 0 < dt ≤ duration")
    nt = duration / dt + 1
    n_el = sum(len(g.names) for g in model.structure.groups)
    nbytes = nt * (3 * model.ndof + 2 * n_el + 1) * 8
    if not allow_large and (nt > MAX_OUTPUT_STEPS or nbytes > MAX_RESULT_BYTES):
        raise StructureError(f"a FEM run of duration {duration:g} s at dt {dt:g} s is {nt:.3g} output steps and about "
                             f"{nbytes / 2 ** 30:.3g} GiB of results: the limits are {MAX_OUTPUT_STEPS:.0e} steps "
                             f"and {MAX_RESULT_BYTES / 2 ** 30:g} GiB; shorten the run, take a larger dt, or pass "
                             "allow_large (--allow-large) if you mean it")


def simulate(model, motion=None, *, duration, dt=1e-3, method="radau", alpha=-0.05, rtol=1e-8, atol=1e-10,
             start="static", lowpass_hz=None, q0=None, allow_large=False):
    """Integrate the equations of motion.  Returns :class:`DynamicResult`.

    lowpass_hz: zero-phase 4th-order Butterworth applied to the accelerations only (``qdd``);
    displacements, velocities, lengths and forces are the integrated ones.  The run is
    bounded first (:func:`check_work`; ``allow_large`` lifts the bound)."""
    check_work(model, duration=duration, dt=dt, allow_large=allow_large)
    f, p = model.free, model.fixed
    presc = _Prescribed(model, motion)
    if q0 is None:
        q0 = np.zeros(model.ndof)
        if start == "static":
            st = static_rest(model_with_loads(model, P=np.zeros(model.ndof)))
            if not st.converged:
                raise ConvergenceError(f"{model.structure.path}: no static equilibrium under gravity to start from "
                                       f"({st.message})")
            q0 = st.q
    qd0 = np.zeros(model.ndof)
    M = model.M
    Mff, Mfp = M[np.ix_(f, f)], M[np.ix_(f, p)]
    fext_t = _load_function(model, motion)
    nt = int(round(duration / dt)) + 1
    t_out = np.arange(nt) * dt

    def full(t, qf, vf):
        qp, vp, ap = presc(t)
        q = qp.copy()
        v = vp.copy()
        q[f], v[f] = qf, vf
        return q, v, ap

    def accel(t, q, v, ap):
        fi, K = model.internal(q)
        fd, Dq, Dv = model.damping(q, v)
        rhs = fext_t(t)[f] - fi[f] - fd[f] - Mfp @ ap[p]
        return rhs, K, Dq, Dv

    if method in ("radau", "bdf"):
        massless = np.flatnonzero(np.diag(Mff) <= 0)
        if massless.size:
            d = f[massless[0]]
            node = model.structure.node_names[d // 3]
            raise StructureError(f"{model.structure.path}: dof {('u', 'v', 'theta')[d % 3]} of node {node!r} has no "
                                 f"mass; method {method!r} needs mass on every free dof (add [[mass]] or rho, "
                                 "or use method = \"hht\")")
        lu = linalg.lu_factor(Mff)
        n = len(f)

        def rhs(t, y):
            q, v, ap = full(t, y[:n], y[n:])
            r, *_ = accel(t, q, v, ap)
            return np.concatenate([y[n:], linalg.lu_solve(lu, r)])

        def jac(t, y):
            q, v, ap = full(t, y[:n], y[n:])
            _, K, Dq, Dv = accel(t, q, v, ap)
            J = np.zeros((2 * n, 2 * n))
            J[:n, n:] = np.eye(n)
            J[n:, :n] = -linalg.lu_solve(lu, (K + Dq)[np.ix_(f, f)])
            J[n:, n:] = -linalg.lu_solve(lu, Dv[np.ix_(f, f)])
            return J

        y0 = np.concatenate([q0[f], qd0[f]])
        sol = solve_ivp(rhs, (0.0, t_out[-1]), y0, method="Radau" if method == "radau" else "BDF", t_eval=t_out,
                        jac=jac, rtol=rtol, atol=atol)
        if sol.status != 0 or not np.all(np.isfinite(sol.y)):
            raise ConvergenceError(f"{model.structure.path}: {method} failed at t = {sol.t[-1]:.6g} s ({sol.message})")
        Q = np.zeros((nt, model.ndof))
        V = np.zeros_like(Q)
        A = np.zeros_like(Q)
        for k, t in enumerate(t_out):
            q, v, ap = full(t, sol.y[:n, k], sol.y[n:, k])
            r, *_ = accel(t, q, v, ap)
            A[k] = ap
            A[k, f] = linalg.lu_solve(lu, r)
            Q[k], V[k] = q, v
        stats = {"nfev": int(sol.nfev), "njev": int(sol.njev), "nlu": int(sol.nlu), "method": method}
    elif method in ("hht", "newmark"):
        Q, V, A, stats = _hht(model, presc, q0, qd0, t_out, dt, 0.0 if method == "newmark" else alpha, accel, full,
                              fext_t)
        stats["method"] = method
    else:
        raise StructureError(f"[dynamic] method {method!r}: accepted radau, bdf, hht, newmark")
    res = DynamicResult(t_out, Q, V, A, stats=stats)
    if lowpass_hz:
        fs = 1.0 / dt
        if lowpass_hz >= fs / 2:
            raise StructureError(f"[dynamic] lowpass_hz {lowpass_hz} must be below the Nyquist frequency {fs / 2:g} Hz")
        from scipy import signal  # only here: it loads scipy.stats

        sos = signal.butter(4, lowpass_hz, fs=fs, output="sos")
        res.qdd = signal.sosfiltfilt(sos, A, axis=0)  # accelerations only: lengths and velocities stay physical
    res.lengths = model.axial_lengths_history(res.q)
    res.forces = model.axial_forces_history(res.q)
    return res


def _hht(model, presc, q0, qd0, t_out, h, alpha, accel, full, fext_t):
    f, p = model.free, model.fixed
    beta, gamma = (1 - alpha) ** 2 / 4, 0.5 - alpha
    M = model.M
    Mff, Mfp = M[np.ix_(f, f)], M[np.ix_(f, p)]
    nt = len(t_out)
    Q = np.zeros((nt, model.ndof))
    V = np.zeros_like(Q)
    A = np.zeros_like(Q)
    q, v, ap = full(0.0, q0[f], qd0[f])
    r, *_ = accel(0.0, q, v, ap)
    a0 = np.linalg.lstsq(Mff, r, rcond=None)[0]
    counters = {"newton_iterations": 0, "substeps": 0, "relaxed": 0}

    def forces(qq, vv):
        fi, K = model.internal(qq)
        fd, Dq, Dv = model.damping(qq, vv)
        return fi[f] + fd[f], K, Dq, Dv

    def step(state, t0, hs, last_resort):
        """One HHT step of size hs from state (q_f, v_f, a_f, g_n, F_n, t0) → new state or None."""
        qf_n, vf_n, a_f, g_n, F_n = state
        qp, vp, app = presc(t0 + hs)
        F_np1 = fext_t(t0 + hs)[f] - Mfp @ app[p]
        qf = qf_n + hs * vf_n + 0.5 * hs * hs * a_f
        dq_prev = None
        for it in range(1, 41):
            an = (qf - qf_n - hs * vf_n) / (beta * hs * hs) - (0.5 / beta - 1) * a_f
            vn = vf_n + hs * ((1 - gamma) * a_f + gamma * an)
            qq, vv = qp.copy(), vp.copy()
            qq[f], vv[f] = qf, vn
            g, K, Dq, Dv = forces(qq, vv)
            res = Mff @ an + (1 + alpha) * g - alpha * g_n - ((1 + alpha) * F_np1 - alpha * F_n)
            J = Mff / (beta * hs * hs) + (1 + alpha) * ((K + Dq)[np.ix_(f, f)] + gamma / (beta * hs) * Dv[np.ix_(f, f)])
            dq = np.linalg.solve(J, -res)
            if not np.all(np.isfinite(dq)):
                return None
            qf = qf + dq
            counters["newton_iterations"] += 1
            size = float(np.linalg.norm(dq))
            scale = 1.0 + float(np.linalg.norm(qf))
            if size <= 1e-12 * scale:
                break
            # a force law with a jump (legacy bottoming) can leave no root inside the step:
            # Newton then cycles between the two sides; at the finest substep accept the
            # cycle when its amplitude is negligible
            if last_resort and dq_prev is not None and size <= 1e-7 * scale and it > 8:
                counters["relaxed"] += 1
                break
            dq_prev = size
        else:
            return None
        an = (qf - qf_n - hs * vf_n) / (beta * hs * hs) - (0.5 / beta - 1) * a_f
        vn = vf_n + hs * ((1 - gamma) * a_f + gamma * an)
        qq, vv = qp.copy(), vp.copy()
        qq[f], vv[f] = qf, vn
        g, *_ = forces(qq, vv)
        return (qf, vn, an, g, F_np1), (qq, vv, app)

    def advance(state, t0, hs, depth=0):
        out = step(state, t0, hs, depth == 8)
        if out is not None:
            return out
        if depth == 8:
            raise ConvergenceError(f"{model.structure.path}: HHT Newton did not converge at t = {t0:.6g} s even "
                                   f"with {2 ** depth} substeps; try a smaller dt than {h:g} s")
        counters["substeps"] += 1
        mid, _ = advance(state, t0, hs / 2, depth + 1)
        return advance(mid, t0 + hs / 2, hs / 2, depth + 1)

    g0, *_ = forces(q, v)
    state = (q[f], v[f], a0, g0, fext_t(0.0)[f] - Mfp @ ap[p])
    Q[0], V[0], A[0] = q, v, ap
    A[0, f] = a0
    for k in range(1, nt):
        state, (qq, vv, app) = advance(state, t_out[k - 1], h)
        Q[k], V[k], A[k] = qq, vv, app
        A[k, f] = state[2]
    return Q, V, A, {"alpha": alpha, **counters}


def mechanical_energy(model, res):
    """Kinetic + strain − work of the constant loads and gravity, (nt,) J (conserved when
    there is no damping and the supports do not move)."""
    kin = 0.5 * np.einsum("ti,ij,tj->t", res.qd, model.M, res.qd)
    strain = np.array([model.energy(q) for q in res.q])
    work = res.q @ (model.P + model.G)
    return kin + strain - work
