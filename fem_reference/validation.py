"""Validation suite: every case against an independent reference, never a stored FEM number.

Each case returns rows ``{name, quantity, reference, value, rel_error, tolerance, passed}``.
The references are closed forms, published tables or separately written integrators:

* von Mises truss (C.1): the Green–Lagrange bar's exact limit point, derived here:
  with apex height y, P(y) = E A y (h² − y²)/L0³ (two bars, ε = (l² − L0²)/2L0²), maximal at
  y = h/√3, so P_cr = 2 E A h³/(3√3 L0³) and Q_cr = h (1 − 1/√3); the engineering-strain
  solution of eq. C.5–C.10; the values of tables C.1–C.2.  The tables' "FEM" column is the
  Green–Lagrange solution and their "analytic" column the engineering-strain one: the
  10 % of case A is the difference of strain measures at a 26° bar angle, not a
  discretisation error (one bar element is exact for either measure).
* parallel leaf springs (C.2.1): eq. C.17 and tables C.3–C.5; rotation against spacing h
  (figure C.6) from eq. C.17.
* cantilever (C.3.1): Bisshopp–Drucker elliptic-integral solution; convergence in the number
  of co-rotational elements, observed order asserted.
* diamond frame in tension (C.2.3): the elastica of a quarter member by quadrature of its
  first integral (the tip force is the only load on a half member, whose far end is an
  inflection point by symmetry).
* F.3 linkage (F.4 run): eq. F.31 integrated by DOP853 with restarts where the spring
  crosses L_max (bottoming), linearised for the natural frequency.
* the two-mass sdof seat under a half-sine: closed-form forced response.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from scipy.integrate import quad, solve_ivp
from scipy.optimize import brentq
from scipy.special import ellipe, ellipeinc, ellipk, ellipkinc

from . import assembly, dynamic, modal, static, structure
from .excitation import deck_motion

EXAMPLES = Path(__file__).parent / "examples"


def row(name, quantity, reference, value, tolerance, *, absolute=None):
    """One result row; rel_error relative to |reference| (or to ``absolute`` when given)."""
    denom = absolute if absolute is not None else abs(reference)
    err = abs(value - reference) / denom if denom else abs(value - reference)
    return {"name": name, "quantity": quantity, "reference": float(reference), "value": float(value),
            "rel_error": float(err), "tolerance": float(tolerance), "passed": bool(err <= tolerance)}


# --- von Mises truss ---------------------------------------------------------------------

TABLE_C1 = {5.0: (4.91e7, 4.41e7), 1.0: (4.88e5, 4.85e5), 0.1: (4.93e2, 4.93e2)}  # analytic, FEM [N]
TABLE_C2 = {5.0: (2.22, 2.11), 1.0: (4.24e-1, 4.22e-1), 0.1: (4.23e-2, 4.22e-2)}  # analytic, FEM [m]


def von_mises_exact(h, half_span=10.0, EA=1.28e9, strain="green-lagrange"):
    """(P_cr N, Q_cr m) for the two-bar truss."""
    L0 = math.hypot(half_span, h)
    if strain == "green-lagrange":
        return 2 * EA * h ** 3 / (3 * math.sqrt(3) * L0 ** 3), h * (1 - 1 / math.sqrt(3))
    ca = half_span / L0
    b = math.acos(ca ** (1 / 3))  # eq. C.8
    return 2 * EA * (math.sin(b) - ca * math.tan(b)), h - half_span * math.tan(b)  # eq. C.9–C.10


def _truss(h, strain):
    s = structure.load(EXAMPLES / "von-mises-truss.toml")
    s.X[1, 1] = h
    g = s.group("bar")
    g.params["strain"] = np.array([strain, strain])
    P_ref = 1.5 * von_mises_exact(h, strain=strain)[0]
    s.loads[1, 1] = -P_ref
    return assembly.Model(s), P_ref


def _limit_point(model, P_ref, h):
    """Arc-length path through the snap; the limit point is then refined by displacement
    control: λ(v) maximised over the apex deflection between the path points around the
    first maximum of λ (bounded Brent)."""
    from scipy.optimize import minimize_scalar

    L0 = math.hypot(10.0, h)
    r = static.solve(model, control="arc-length", lambda_end=1.0, arc_length=h / 60, max_steps=4000)
    lam = np.array([p[0] for p in r.path])
    v = np.array([p[1][4] for p in r.path])
    k = int(np.flatnonzero(np.diff(lam) < 0)[0])  # first local maximum (the path climbs again after the snap)
    start = {"q": r.path[k][1]}

    def neg_lam(vc):
        q, lm, ok = static.displacement_control(model, 4, vc, q0=start["q"], lam0=lam[k])
        if not ok:
            raise RuntimeError("displacement control failed near the limit point")
        start["q"] = q
        return -lm

    opt = minimize_scalar(neg_lam, bounds=(v[k + 1], v[k - 1]), method="bounded",
                          options={"xatol": 1e-10 * h})
    return r, lam, v, -opt.fun * P_ref, -opt.x, L0


def case_von_mises():
    rows = []
    for h in (5.0, 1.0, 0.1):
        for strain in ("green-lagrange", "engineering"):
            model, P_ref = _truss(h, strain)
            r, lam, v, P_cr, Q_cr, L0 = _limit_point(model, P_ref, h)
            P_ex, Q_ex = von_mises_exact(h, strain=strain)
            tag = "GL bar" if strain == "green-lagrange" else "engineering-strain bar"
            rows.append(row(f"von Mises truss h={h:g} m", f"limit load, {tag} vs closed form, N", P_ex, P_cr, 1e-5))
            rows.append(row(f"von Mises truss h={h:g} m", f"limit displacement, {tag} vs closed form, m", Q_ex, Q_cr,
                            1e-4))
            col = 1 if strain == "green-lagrange" else 0
            rows.append(row(f"von Mises truss h={h:g} m",
                            f"limit load vs table C.1 {'FEM' if col else 'analytic'} column (3 digits), N",
                            TABLE_C1[h][col], P_cr, 5e-3))
            rows.append(row(f"von Mises truss h={h:g} m",
                            f"limit displacement vs table C.2 {'FEM' if col else 'analytic'} column (3 digits), m",
                            TABLE_C2[h][col], Q_cr, 6e-3))
            if strain == "green-lagrange":
                # every point of the traced path lies on P(y) = EA y (h² − y²)/L0³
                y = h + v
                P_path = 1.28e9 * y * (h * h - y * y) / L0 ** 3
                dev = float(np.max(np.abs(lam * P_ref - P_path)) / P_ex)
                rows.append(row(f"von Mises truss h={h:g} m", "snap-through path: max |P − P(y)| / P_cr", 0.0, dev, 1e-7,
                                absolute=1.0))
                beyond = float(-v.min() / (2 * h))
                rows.append(row(f"von Mises truss h={h:g} m", "path passes the inverted state: max(−v)/2h ≥ 1", 1.0,
                                min(beyond, 1.0), 0.0, absolute=1.0))
                lc = static.solve(model, control="load", steps=200)
                rows.append(row(f"von Mises truss h={h:g} m", "load control stops at the limit: λ_reached·P_ref / P_cr",
                                1.0, lc.lam * P_ref / P_ex, 2e-2))
    return rows


# --- leaf springs ------------------------------------------------------------------------

def leaf_exact(L, E, A, I, h, Px=0.0, Py=0.0, Mp=0.0):
    """Eq. C.17: (u_P, v_P, θ_P)."""
    u = L * Px / (2 * E * A)
    v = L ** 2 * ((16 * Py * L + 24 * Mp) * I + A * L * Py * h ** 2) / (24 * E * I * (A * h ** 2 + 4 * I))
    th = L * (Py * L + 2 * Mp) / (E * (A * h ** 2 + 4 * I))
    return u, v, th


TABLES_C3_C5 = {"Px": (1.0e8, (0.125, 0.0, 0.0)), "Py": (-3.0e3, (0.0, -0.0211, -3.12e-4)),
                "Mp": (-3.0e5, (0.0, -0.0312, -0.104))}


def _leaf(h, Px=0.0, Py=0.0, Mp=0.0, ratio=1e6):
    """u, v, θ of P.  The rigid link's half-members (length l = h/2) are made ``ratio`` times
    stiffer than what they must resist, whatever h: their rotational stiffness EI_l/l
    against the plates' couple stiffness E A h²/L (I_l = r A h² l/L) and their axial one
    against a plate's E A/L (A_l = r A l/L); rigid to ~1/r without an ill-conditioned K."""
    s = structure.load(EXAMPLES / "leaf-springs.toml")
    s.X[s.node_index("B"), 1] = h
    s.X[s.node_index("B2"), 1] = h
    s.X[s.node_index("P"), 1] = h / 2
    g = s.group("beam-linear")
    plate = g.names.index("lower")
    L, A, E = 0.6, g.params["A"][plate], g.params["E"][plate]
    for name in ("link-lower", "link-upper"):
        j = g.names.index(name)
        g.params["E"][j] = E
        g.params["A"][j] = ratio * A * (h / 2) / L
        g.params["I"][j] = ratio * A * h * h * (h / 2) / L
    s.loads[:] = 0
    s.loads[s.node_index("P")] = (Px, Py, Mp)
    m = assembly.Model(s)
    r = static.solve(m, steps=1)
    j = s.node_index("P")
    return r.q[3 * j:3 * j + 3]


def case_leaf_springs():
    rows = []
    L, E, A, I, h = 0.6, 200e9, 0.0012, 6.4e-9, 0.12
    for load, (val, table) in TABLES_C3_C5.items():
        kw = {load: val}
        got = _leaf(h, **kw)
        ex = leaf_exact(L, E, A, I, h, **kw)
        scale = max(abs(x) for x in ex)
        for name, g, e, t in zip(("u_P", "v_P", "θ_P"), got, ex, table):
            nonzero = abs(e) > 1e-12 * scale
            rows.append(row(f"leaf springs {load}={val:g}", f"{name} vs eq. C.17", e, g, 1e-6,
                            absolute=None if nonzero else scale))
            if t != 0.0:
                rows.append(row(f"leaf springs {load}={val:g}", f"{name} vs table C.3–C.5 (3 digits)", t, g, 5e-3))
    hs = np.linspace(0.01, 0.3, 30)
    errs = [abs(_leaf(hh, Py=-3000.0, Mp=-3000.0)[2] / leaf_exact(L, E, A, I, hh, Py=-3000.0, Mp=-3000.0)[2] - 1)
            for hh in hs]
    rows.append(row("leaf springs, figure C.6", "θ_P against spacing h = 0.01–0.3 m: max rel. error vs eq. C.17",
                    0.0, max(errs), 1e-6, absolute=1.0))
    return rows


# --- cantilever --------------------------------------------------------------------------

def cantilever_exact(alpha):
    """Tip (rotation rad, horizontal shortening / L, vertical deflection / L) for P L²/EI = α."""
    def g(th0):
        k2 = (1 + math.sin(th0)) / 2
        return ellipk(k2) - ellipkinc(math.asin(1 / math.sqrt(2 * k2)), k2) - math.sqrt(alpha)

    th0 = brentq(g, 1e-12, math.pi / 2 - 1e-12)
    k2 = (1 + math.sin(th0)) / 2
    phi1 = math.asin(1 / math.sqrt(2 * k2))
    v = 1 - 2 / math.sqrt(alpha) * (ellipe(k2) - ellipeinc(phi1, k2))
    return th0, 1 - math.sqrt(2 * math.sin(th0) / alpha), v


def line_structure(n, *, typ, A, E=1.0, I=1.0, length=1.0, angle=0.0, fix_end=None, load=None):
    """A straight member of n elements from (0, 0), as a TOML-equivalent dict."""
    c, s = math.cos(angle), math.sin(angle)
    nodes = [{"name": f"n{i}", "x": length * i / n * c, "y": length * i / n * s} for i in range(n + 1)]
    nodes[0]["fix"] = ["u", "v", "theta"]
    if fix_end:
        nodes[-1]["fix"] = fix_end
    d = {"schema": structure.SCHEMA,
         "node": nodes,
         "element": [{"type": typ, "nodes": [f"n{i}", f"n{i + 1}"], "E": E, "A": A, "I": I} for i in range(n)]}
    if load:
        d["load"] = [{"node": f"n{n}", **load}]
    return d


def cantilever_tip(n, alpha, *, typ="beam-corotational", A=1e8, steps=10):
    s = structure.parse(line_structure(n, typ=typ, A=A, load={"fy": -float(alpha)}), f"cantilever n={n}")
    r = static.solve(assembly.Model(s), steps=steps)
    return r.converged, r.q[-3:]


def case_cantilever():
    rows = []
    alpha = 3.0
    th0, du, dv = cantilever_exact(alpha)
    ns = (4, 8, 16, 32)
    errs = []
    for n in ns:
        ok, q = cantilever_tip(n, alpha)
        errs.append(abs(-q[1] - dv))
    order = np.polyfit(np.log(ns), np.log(errs), 1)[0]
    rows.append(row("cantilever PL²/EI=3", "observed convergence order of the tip deflection (co-rotational, n=4–32)",
                    2.0, -order, 0.1))
    for a in (0.5, 1.0, 2.0, 3.0, 5.0):
        th0, du, dv = cantilever_exact(a)
        ok, q = cantilever_tip(32, a)
        rows.append(row(f"cantilever PL²/EI={a:g}", "tip deflection v/L, 32 co-rotational elements", dv, -q[1], 1e-3))
        rows.append(row(f"cantilever PL²/EI={a:g}", "tip shortening u/L", du, -q[0], 2e-3))
        rows.append(row(f"cantilever PL²/EI={a:g}", "tip rotation, rad", th0, -q[2], 1e-3))
    # the thesis' large-rotation beam (A = 1000 as in C.3.1) with 25 elements: membrane
    # locking leaves it stiff; reported so that the limit is visible, tolerance 15 %
    th0, du, dv = cantilever_exact(alpha)
    ok, q = cantilever_tip(25, alpha, typ="beam-large-rotation", A=1000.0)
    rows.append(row("cantilever PL²/EI=3", "thesis large-rotation beam (B.5), 25 elements, A=1000: tip deflection",
                    dv, -q[1], 0.15))
    return rows


# --- diamond frame -----------------------------------------------------------------------

def diamond_exact(P, L=1.0, EI=1.0):
    """(u_B inward, v_C up) of the diamond of side L pulled apart by P at C and its mirror."""
    F = P / 2  # each member carries half the load
    ell = L / 2  # half member: clamp at B (45°), tip at the inflection point
    k = math.sqrt(2 * F / EI)
    top = math.pi / 4

    def integral(phi_t, fun):
        # ∫_{φt}^{π/4} fun(φ) dφ / √(cos φt − cos φ), φ = φt + (π/4 − φt) u²
        w = top - phi_t

        def f(u):
            if u == 0.0:
                return fun(phi_t) * 2 * math.sqrt(w) / math.sqrt(math.sin(phi_t))
            half = 0.5 * w * u * u
            # cos φt − cos φ = 2 sin(φt + half) sin(half), free of cancellation
            den = 2 * math.sin(phi_t + half) * math.sin(half)
            return fun(phi_t + 2 * half) * 2 * w * u / math.sqrt(den)

        return quad(f, 0.0, 1.0, epsabs=1e-14, epsrel=1e-12, limit=200)[0]

    phi_t = brentq(lambda pt: integral(pt, lambda p: 1.0) / k - ell, 1e-9, top - 1e-12, xtol=1e-15)
    xt = 2 * math.sqrt(math.cos(phi_t) - math.cos(top)) / k  # ∫ sin φ ds in closed form
    yt = integral(phi_t, math.cos) / k
    a = L / math.sqrt(2)
    return a - 2 * xt, 2 * yt - a


def diamond_fem(P, n=16, A=1e8):
    a = 1 / math.sqrt(2)
    d = line_structure(n, typ="beam-corotational", A=A, angle=math.pi / 4, fix_end=["u", "theta"],
                       load={"fy": P / 2})
    for nd in d["node"]:
        nd["x"] -= a  # B at (−a, 0), C at (0, a)
    d["node"][0]["fix"] = ["v", "theta"]
    s = structure.parse(d, "diamond quarter")
    r = static.solve(assembly.Model(s), steps=10)
    return r.converged, r.q[0], r.q[3 * n + 1]


def case_diamond():
    rows = []
    for P in (1.0, 2.5, 5.0, 10.0):
        uB, vC = diamond_exact(P)
        ok, u, v = diamond_fem(P)
        rows.append(row(f"diamond frame tension PL²/EI={P:g}", "u_B (inward), 16 co-rotational elements per member",
                        uB, u, 2e-3))
        rows.append(row(f"diamond frame tension PL²/EI={P:g}", "v_C (upward)", vC, v, 2e-3))
    return rows


# --- F.3 linkage -------------------------------------------------------------------------

F31 = dict(L_AB=100.0, L_BC=200.0, k=1500.0, L0=275.0, L_max=281.0, factor=2.0, c=100.0, m=36.0, P=-5000.0)


def f31_reference(theta0, duration, g, p=F31):
    """Eq. F.31 by DOP853, restarted each time L_AC crosses L_max.  Returns (t, θ, events)."""
    LAB, LBC = p["L_AB"], p["L_BC"]

    def lac(th):
        return math.sqrt(LAB ** 2 + 2 * LAB * LBC * math.cos(th) + LBC ** 2)

    def rhs(t, y, hard):
        th, om = y
        L = lac(th)
        keff = p["k"] * (p["factor"] if hard else 1.0)
        acc = -(p["m"] * g * LAB * math.cos(th) - keff * (L - p["L0"]) * LAB * LBC * math.sin(th) / L
                + p["c"] * LAB ** 2 * LBC ** 2 * om * math.sin(th) ** 2 / L ** 2 - p["P"] * LAB * math.cos(th)) \
            / (p["m"] * LAB ** 2)
        return [om, acc]

    def crossing(t, y, hard):
        return lac(y[0]) - p["L_max"]

    crossing.terminal = True
    t0, y0, hard, ts, ths, events = 0.0, [theta0, 0.0], False, [], [], 0
    while t0 < duration:
        if len(ts) > 200:
            raise RuntimeError("eq. F.31 reference: the motion slides along L_max (over 200 crossings)")
        sol = solve_ivp(rhs, (t0, duration), y0, method="DOP853", rtol=1e-12, atol=1e-12, events=crossing,
                        args=(hard,), max_step=1e-3)
        ts.append(sol.t)
        ths.append(sol.y[0])
        if sol.status != 1:
            break
        t_ev, y_ev = sol.t_events[0][0], sol.y_events[0][0]
        hard = not hard
        events += hard
        nudge = solve_ivp(rhs, (t_ev, t_ev + 1e-9), y_ev, args=(hard,), rtol=1e-12, atol=1e-14)
        t0, y0 = nudge.t[-1], nudge.y[:, -1]
    return np.concatenate(ts), np.concatenate(ths), events, rhs


def _episodes(t, L, t_end, gap=0.05):
    """Upward crossings of L_max before t_end, merging those less than ``gap`` s after the
    previous downward crossing (the stiff bars' axial ripple makes the FEM length chatter
    across the threshold inside one bottoming)."""
    above = L > F31["L_max"]
    ups = np.flatnonzero(~above[:-1] & above[1:]) + 1
    downs = np.flatnonzero(above[:-1] & ~above[1:]) + 1
    count, last_down = 0, -np.inf
    for i in ups:
        if t[i] > t_end:
            break
        if t[i] - last_down > gap:
            count += 1
        later = downs[downs > i]
        last_down = t[later[0]] if later.size else np.inf
    return count


def _linkage_angle(s, q):
    b = s.node_index("B")
    return np.arctan2(s.X[b, 1] + q[..., 3 * b + 1], s.X[b, 0] + q[..., 3 * b])


def case_linkage(*, method="hht", dt=5e-4):
    rows = []
    s = structure.load(EXAMPLES / "linkage-f3.toml")
    m = assembly.Model(s, dynamic=True)
    st = static.solve(static.model_with_loads(m, P=np.zeros(m.ndof)))
    th0 = float(_linkage_angle(s, st.q))
    rows.append(row("F.3 linkage", "unloaded equilibrium angle, deg (F.4: 49.88)", 49.88, math.degrees(th0), 1e-4))
    ld = static.solve(m)
    rows.append(row("F.3 linkage", "loaded equilibrium angle, deg (F.4: 44.71)", 44.71,
                    math.degrees(float(_linkage_angle(s, ld.q))), 1e-4))
    # natural frequency about the loaded equilibrium from eq. F.31 linearised (finite difference)
    th_eq = float(_linkage_angle(s, ld.q))
    t_r, th_r, _, rhs = f31_reference(th_eq, 1e-9, s.gravity)
    dth = 1e-6
    w2 = -(rhs(0, [th_eq + dth, 0.0], False)[1] - rhs(0, [th_eq - dth, 0.0], False)[1]) / (2 * dth)
    fm = modal.modes(m, count=1).frequencies_hz[0]
    rows.append(row("F.3 linkage", "first natural frequency about the loaded equilibrium, Hz (F.31 linearised)",
                    math.sqrt(w2) / (2 * math.pi), fm, 1e-4))
    duration = 5.0
    res = dynamic.simulate(m, duration=duration, dt=dt, method=method)
    th = _linkage_angle(s, res.q)
    t_r, th_r, _, _ = f31_reference(th0, duration, s.gravity)
    ref = np.interp(res.t, t_r, th_r)
    swing = float(th_r.max() - th_r.min())
    early = res.t <= 4.0
    rows.append(row("F.3 linkage", "max |θ − θ_F31| over 0–4 s (two bottoming events) / swing", 0.0,
                    float(np.max(np.abs(th - ref)[early])) / swing, 2e-3, absolute=1.0))
    rows.append(row("F.3 linkage", "max |θ − θ_F31| over 0–5 s / swing (a 0.9 mm graze of L_max at 4.11 s "
                    "makes the last second ill-conditioned)", 0.0, float(np.max(np.abs(th - ref))) / swing, 1e-2,
                    absolute=1.0))
    lac_ref = np.sqrt(F31["L_AB"] ** 2 + 2 * F31["L_AB"] * F31["L_BC"] * np.cos(th_r) + F31["L_BC"] ** 2)
    rows.append(row("F.3 linkage", "maximum spring length, m", float(lac_ref.max()), float(res.lengths["spring"].max()),
                    1e-5))
    rows.append(row("F.3 linkage", "minimum angle, rad", float(th_r.min()), float(th.min()), 1e-4))
    rows.append(row("F.3 linkage", "bottoming episodes (L_AC above L_max) in 0–4 s", _episodes(t_r, lac_ref, 4.0),
                    _episodes(res.t, res.lengths["spring"], 4.0), 0.0))
    return rows


# --- sdof under a half-sine -----------------------------------------------------------------

def sdof_exact(t, k, c, m, A, T):
    """Relative displacement z(t) of m z̈ + c ż + k z = −m a(t), a = A sin(πt/T) on [0, T]."""
    w2, two_zw = k / m, c / m
    W = math.pi / T
    den = (w2 - W * W) ** 2 + (two_zw * W) ** 2
    C = -A * (w2 - W * W) / den
    D = A * two_zw * W / den
    roots = np.roots([1.0, two_zw, w2]).astype(complex)

    def free(t, x0, v0):
        r1, r2 = roots
        if abs(r1 - r2) < 1e-9 * abs(r1):
            r = r1.real
            return ((x0 + (v0 - r * x0) * t) * np.exp(r * t)).real, \
                (((v0 - r * x0) + r * (x0 + (v0 - r * x0) * t)) * np.exp(r * t)).real
        a = (v0 - r2 * x0) / (r1 - r2)
        b = x0 - a
        return (a * np.exp(r1 * t) + b * np.exp(r2 * t)).real, (a * r1 * np.exp(r1 * t) + b * r2 * np.exp(r2 * t)).real

    t = np.asarray(t, dtype=float)
    tin = np.minimum(t, T)
    xh, vh = free(tin, -D, -C * W)
    x = C * np.sin(W * tin) + D * np.cos(W * tin) + xh
    v = C * W * np.cos(W * tin) - D * W * np.sin(W * tin) + vh
    xT = float(np.interp(T, tin, x)) if np.any(t >= T) else None
    if xT is not None:
        vT = C * W * math.cos(W * T) - D * W * math.sin(W * T) + free(np.array([T]), -D, -C * W)[1][0]
        xT = C * math.sin(W * T) + D * math.cos(W * T) + free(np.array([T]), -D, -C * W)[0][0]
        xa, va = free(t - T, xT, vT)
        x = np.where(t > T, xa, x)
        v = np.where(t > T, va, v)
    return x, v


def case_sdof():
    rows = []
    s = structure.load(EXAMPLES / "sdof.toml")
    m = assembly.Model(s, dynamic=True)
    sp, dp = s.group("spring").params, s.group("damper").params
    k, c, mass = float(sp["k"][0]), float(dp["c"][0]), float(s.masses["m"][0])
    pu = s.excitation["pulse"]
    A, T = pu["peak_g"] * 9.80665, pu["duration_ms"] / 1000
    res = dynamic.simulate(m, deck_motion(s.excitation), duration=1.5, dt=5e-4, method="newmark")
    j = s.node_index("seat")
    z_fem = res.q[:, 3 * j + 1] - res.q[0, 3 * j + 1] - res.q[:, 1]
    a_fem = res.qdd[:, 3 * j + 1]
    z, v = sdof_exact(res.t, k, c, mass, A, T)
    a_ex = -(c * v + k * z) / mass  # absolute seat acceleration = a_deck + z̈
    i = int(np.argmax(a_ex))
    rows.append(row("sdof half-sine 4 g/200 ms", "peak seat acceleration, m/s²", a_ex[i], a_fem.max(), 1e-4))
    rows.append(row("sdof half-sine 4 g/200 ms", "time of the peak, s", res.t[i], res.t[int(np.argmax(a_fem))], 1e-3))
    rows.append(row("sdof half-sine 4 g/200 ms", "max spring compression, m", float(-z.min()), float(-z_fem.min()), 1e-4))
    rows.append(row("sdof half-sine 4 g/200 ms", "max |a_FEM − a_exact| / peak", 0.0,
                    float(np.max(np.abs(a_fem - a_ex)) / a_ex[i]), 1e-3, absolute=1.0))
    f_modes = modal.modes(m, count=1).frequencies_hz[0]
    rows.append(row("sdof", "natural frequency, Hz (√(k/m)/2π)", math.sqrt(k / mass) / (2 * math.pi), f_modes, 1e-9))
    return rows


CASES = {"von-mises": case_von_mises, "leaf-springs": case_leaf_springs, "cantilever": case_cantilever,
         "diamond": case_diamond, "linkage-f3": case_linkage, "sdof": case_sdof}


def run_suite(names=None):
    """All (or the named) cases: list of row dicts."""
    out = []
    for name in names or CASES:
        out.extend(CASES[name]())
    return out
