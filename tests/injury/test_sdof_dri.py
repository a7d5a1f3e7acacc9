"""DRI family against closed forms and an independent ODE solver.

References: the closed-form response of δ'' + 2ζωδ' + ω²δ = A sin(πt/T) (written out
below, not taken from the package), the impulse limit of the same model, table 3.2
(DRI probabilities), tables 3.4–3.5 (IRC) and scipy's DOP853 with events.
"""
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from scipy.optimize import minimize_scalar

from sms_mj import G
from sms_mj.injury import dri
from sms_mj.injury.records import SeatRecord
from sms_mj.injury.sdof import sdof_response

W_DRI = 2 * math.pi * 8.4  # eq. 3.18 / ref. [76]
Z_DRI = 0.224


def halfsine_deflection(A, T, w, z):
    """Closed-form δ(t) for a half-sine of peak A (m/s²) and duration T (s), from rest."""
    W = math.pi / T
    wd = w * math.sqrt(1 - z * z)
    den = (w * w - W * W) ** 2 + (2 * z * w * W) ** 2
    C = A * (w * w - W * W) / den
    D = -2 * z * w * W * A / den
    c1 = -D
    c2 = (-C * W + z * w * c1) / wd

    def forced(t):
        e = math.exp(-z * w * t)
        x = C * math.sin(W * t) + D * math.cos(W * t) + e * (c1 * math.cos(wd * t) + c2 * math.sin(wd * t))
        v = (C * W * math.cos(W * t) - D * W * math.sin(W * t)
             + e * ((-z * w * c1 + wd * c2) * math.cos(wd * t) + (-z * w * c2 - wd * c1) * math.sin(wd * t)))
        return x, v

    xT, vT = forced(T)
    f1 = xT
    f2 = (vT + z * w * xT) / wd

    def delta(t):
        if t <= T:
            return forced(t)[0]
        s = t - T
        return math.exp(-z * w * s) * (f1 * math.cos(wd * s) + f2 * math.sin(wd * s))

    return delta


def closed_form_dri(A, T, w=W_DRI, z=Z_DRI):
    d = halfsine_deflection(A, T, w, z)
    ts = np.linspace(0, T + 2 * math.pi / w, 4000)
    vals = np.array([d(t) for t in ts])
    k = int(np.argmax(vals))
    res = minimize_scalar(lambda t: -d(t), bounds=(ts[max(k - 1, 0)], ts[min(k + 1, len(ts) - 1)]),
                          method="bounded", options={"xatol": 1e-12})
    return w * w * (-res.fun) / G


def sampled_halfsine(A, T, fs, tail):
    t = np.arange(0, T + tail, 1 / fs)
    return t, np.where(t <= T, A * np.sin(np.pi * np.minimum(t, T) / T), 0.0)


@given(peak_g=st.floats(1, 30), duration_ms=st.floats(5, 300))
def test_dri_equals_closed_form_halfsine(peak_g, duration_ms):
    """Eq. 3.17–3.18 on a sampled half-sine equals the closed-form DRI within 0.1 %."""
    T = duration_ms / 1000
    fs = max(200 / T, 2000.0)  # ≥ 200 samples per pulse
    t, a = sampled_halfsine(peak_g * G, T, fs, tail=0.3)
    got = dri.dynamic_response_index(a, 1 / fs)["max"]
    assert got == pytest.approx(closed_form_dri(peak_g * G, T), rel=1e-3)


def test_dri_impulse_limit():
    """Very short pulse: δ_max = (Δv/ω)·exp(−ζ/√(1−ζ²)·atan(√(1−ζ²)/ζ)) for the damped
    model; the issue's ω·Δv/g is its ζ → 0 limit (factor 0.734 at ζ = 0.224)."""
    T, A = 2e-4, 20 * G
    dv = 2 * A * T / math.pi
    t, a = sampled_halfsine(A, T, 2e6 / 2, tail=0.1)
    got = dri.dynamic_response_index(a, t[1] - t[0])["max"]
    s = math.sqrt(1 - Z_DRI ** 2)
    factor = math.exp(-Z_DRI / s * math.atan(s / Z_DRI))
    assert got == pytest.approx(factor * W_DRI * dv / G, rel=2e-3)
    assert factor == pytest.approx(0.734, abs=1e-3)


def test_dri_per_impact_windows():
    """Two separated impacts of different size: each window holds its own closed-form DRI."""
    fs, T = 20000.0, 0.05
    t = np.arange(0, 3.0, 1 / fs)
    a = np.zeros_like(t)
    for t0, A in ((0.5, 10 * G), (2.0, 4 * G)):
        m = (t >= t0) & (t <= t0 + T)
        a[m] = A * np.sin(np.pi * (t[m] - t0) / T)
    w = [(0, int(1.5 * fs)), (int(1.5 * fs), len(t))]
    out = dri.dynamic_response_index(a, 1 / fs, windows=w)
    assert out["per_impact"][0] == pytest.approx(closed_form_dri(10 * G, T), rel=1e-3)
    assert out["per_impact"][1] == pytest.approx(closed_form_dri(4 * G, T), rel=1e-3)
    assert out["max"] == pytest.approx(out["per_impact"][0])


def test_dri_probability_table_3_2():
    """The curve passes through table 3.2's three points and refuses to extrapolate."""
    for d, p in ((15.2, 0.005), (18.0, 0.05), (22.0, 0.50)):
        assert dri.dri_injury_probability(d) == pytest.approx(p, rel=1e-9)
    assert 0.05 < dri.dri_injury_probability(20.0) < 0.5
    assert dri.dri_injury_probability(10.0) is None and dri.dri_injury_probability(25.0) is None


def _piecewise_reference(u, t_end, neg, pos, t_eval=None):
    """δ of the sign-switching model (table 3.4) by DOP853 restarted where δ crosses 0: at the
    solver's steps, or with ``t_eval`` (sorted times in [0, t_end]) at those times from each
    segment's dense output (the solver's own interpolant, not a straight line between its
    steps, which at 1 ms steps is off by about (ωh)²/8 near a peak)."""
    (fn, zn), (fp, zp) = neg, pos
    t0, y0 = 0.0, [0.0, 0.0]
    regime = 1 if u(1e-9) >= 0 else -1
    ts, xs = [], []
    while t0 < t_end and len(ts) < 500:
        f, z = (fp, zp) if regime > 0 else (fn, zn)
        w = 2 * math.pi * f

        def ev(t, y):
            return y[0]

        ev.terminal = True
        ev.direction = -regime  # leave the current side only
        sol = solve_ivp(lambda t, y: [y[1], u(t) - 2 * z * w * y[1] - w * w * y[0]], (t0, t_end), y0,
                        method="DOP853", rtol=1e-11, atol=1e-14, events=ev, max_step=1e-3,
                        dense_output=t_eval is not None)
        if t_eval is None:
            ts.append(sol.t)
            xs.append(sol.y[0])
        else:  # this segment's times: from its start to its end (included for the last one)
            te = t_eval[(t_eval >= t0) & ((t_eval < sol.t[-1]) | (sol.status != 1))]
            ts.append(te)
            xs.append(sol.sol(te)[0] if te.size else te)
        if sol.status != 1:
            break
        t0 = sol.t_events[0][0]
        y0 = [0.0, sol.y_events[0][0][1]]
        regime = -regime
    return np.concatenate(ts), np.concatenate(xs)


@pytest.mark.parametrize("axis", ["ax", "az"])
def test_irc_piecewise_model_against_ode_solver(axis):
    """Sign-dependent ω, ζ (table 3.4): sampled exact stepping equals DOP853 with events."""
    neg, pos = dri.IRC_MODELS[axis][-1], dri.IRC_MODELS[axis][+1]

    def u(t):  # a slam and a rebound, with a 12 Hz ripple to force many sign changes
        return (8 * G * np.sin(np.pi * t / 0.08) * (t < 0.08) - 3 * G * np.sin(np.pi * (t - 0.2) / 0.1) * ((t > 0.2) & (t < 0.3))
                + 0.5 * G * np.sin(2 * np.pi * 12 * t))

    fs = 20000.0
    t = np.arange(0, 0.8, 1 / fs)
    got, _ = sdof_response(u(t), 1 / fs, f_hz=pos[0], zeta=pos[1], f_neg_hz=neg[0], zeta_neg=neg[1])
    tr, xr = _piecewise_reference(lambda s: float(u(np.array(s))), 0.8, neg, pos)
    ref = np.interp(t, tr, xr)
    scale = np.max(np.abs(ref))
    assert np.max(np.abs(got - ref)) < 2e-3 * scale
    assert np.sum(np.diff(np.sign(ref)) != 0) >= 4  # the case really switches regime


def test_irc_next_limit_rule():
    """IRC levels follow table 3.5: a pure +z pulse whose DRI_z lies in each band."""
    fs, T = 20000.0, 0.1
    t = np.arange(0, 1.0, 1 / fs)
    # DRI_z on the z+ model scales linearly with amplitude: find the unit response first
    base = np.where(t <= T, np.sin(np.pi * np.minimum(t, T) / T), 0.0)
    unit = dri.injury_risk_criterion(SeatRecord(t, {"az": base}))["dri_max"]["az"]
    for target, level in ((10.0, "low"), (16.0, "medium"), (20.0, "high"), (25.0, "very high")):
        rec = SeatRecord(t, {"az": base * target / unit})
        out = dri.injury_risk_criterion(rec)
        assert out["dri_max"]["az"] == pytest.approx(target, rel=1e-9)
        assert out["risk_level"] == level
        assert out["value"] == pytest.approx(max(target / 15.2, out["dri_min"]["az"] / -13.4), rel=1e-9)


def test_cdrr_single_axis_is_dri_over_limit():
    """CDRR of a vertical-only record = DRI (table 3.3 z model = eq. 3.17 model) / 15.2."""
    fs, T = 20000.0, 0.06
    t, a = sampled_halfsine(12 * G, T, fs, tail=0.5)
    c, per_axis = dri.combined_dynamic_response_ratio(SeatRecord(t, {"az": a}))
    ref = closed_form_dri(12 * G, T)
    assert per_axis["az"] == pytest.approx(ref, rel=1e-3)
    assert c == pytest.approx(ref / 15.2, rel=1e-3)


# Thesis table 3.4 (Brinkley/IRC models), typed here from the thesis: axis → {sign: (f_n Hz, ζ)}
TABLE_3_4 = {"ax": {-1: (8.91, 0.040), +1: (10.0, 0.200)}, "ay": {-1: (9.23, 0.070), +1: (9.23, 0.070)},
             "az": {-1: (7.50, 0.240), +1: (8.42, 0.224)}}


def test_irc_models_are_table_3_4():
    assert dri.IRC_MODELS == TABLE_3_4


@pytest.mark.parametrize("axis", ["ax", "az"])
def test_irc_dri_both_sides_against_ode_solver(axis):
    """DRI_k = ω_side² δ / g with the side's own ω (eq. 3.21): both extremes of the IRC output,
    for an input that changes sign, against DOP853 with events written in this test's helper."""
    neg, pos = TABLE_3_4[axis][-1], TABLE_3_4[axis][+1]

    def u(t):
        return (8 * G * np.sin(np.pi * t / 0.08) * (t < 0.08) - 3 * G * np.sin(np.pi * (t - 0.2) / 0.1)
                * ((t > 0.2) & (t < 0.3)))

    fs = 20000.0
    t = np.arange(0, 0.8, 1 / fs)
    out = dri.injury_risk_criterion(SeatRecord(t, {axis: u(t)}))
    tr, xr = _piecewise_reference(lambda s: float(u(np.array(s))), 0.8, neg, pos)
    w_neg, w_pos = 2 * math.pi * neg[0], 2 * math.pi * pos[0]
    assert xr.min() < 0 < xr.max()
    assert out["dri_max"][axis] == pytest.approx(w_pos ** 2 * xr.max() / G, rel=2e-3)
    assert out["dri_min"][axis] == pytest.approx(w_neg ** 2 * xr.min() / G, rel=2e-3)


# Thesis table 3.5 (IRC dynamic response limits [15]), typed here: the outer |DRI_k| limit of
# each level, (negative side, positive side).  The thesis prints the inner bounds of two
# cells inconsistently (x− high "−46.0 ≤ DRI_x ≤ −28.0", z− high "… ≤ −16.4"); only the
# outer limits enter the IRC.
TABLE_3_5 = {"low": {"ax": (28.0, 35.0), "ay": (15.0, 15.0), "az": (13.4, 15.2)},
             "medium": {"ax": (35.0, 40.0), "ay": (20.0, 20.0), "az": (16.5, 18.0)},
             "high": {"ax": (46.0, 46.0), "ay": (30.0, 30.0), "az": (20.4, 22.8)}}
# Thesis table 3.3 (CDRR models [14] [13]): axis → (f_n Hz, ζ)
TABLE_3_3 = {"ax": (10.0, 0.100), "ay": (9.2, 0.090), "az": (8.4, 0.224)}


def test_irc_limits_and_cdrr_models_are_tables_3_5_and_3_3():
    assert dri.IRC_LIMITS == TABLE_3_5
    assert dri.CDRR_MODELS == TABLE_3_3


def test_dri_risk_words_change_at_table_3_2():
    """Table 3.2: 15.2 (0.5 %), 18.0 (5 %), 22.0 (50 %)."""
    assert dri.dri_risk(15.19).startswith("below low") and dri.dri_risk(15.2).startswith("low to moderate")
    assert dri.dri_risk(17.99).startswith("low to moderate") and dri.dri_risk(18.0).startswith("moderate to high")
    assert dri.dri_risk(22.0).startswith("moderate to high") and dri.dri_risk(22.01).startswith("above high")


def test_irc_three_axes_with_sign_changes_against_ode_solver():
    """IRC(t) = √Σ (DRI_k/DRI_k^lim)² (eq. 3.20) with each side's ω (table 3.4) and each side's
    limit (table 3.5), on x, y and z inputs that all change sign: every level's maximum
    against DOP853 with events (the helper above) and the tables typed here."""
    fs, t_end = 20000.0, 0.7
    t = np.arange(0, t_end, 1 / fs)
    pulses = {"ax": ((-9.0, 0.0, 0.06), (6.0, 0.25, 0.08)), "ay": ((4.0, 0.0, 0.05), (-5.0, 0.30, 0.07)),
              "az": ((9.0, 0.0, 0.09), (-6.0, 0.33, 0.06))}  # each starts at t = 0 (the helper starts on the input's side)

    def u_of(axis):
        def u(s):
            s = np.asarray(s, dtype=float)
            return sum(A * G * np.sin(np.pi * (s - t0) / T) * ((s > t0) & (s < t0 + T)) for A, t0, T in pulses[axis])
        return u

    out = dri.injury_risk_criterion(SeatRecord(t, {k: u_of(k)(t) for k in pulses}))
    dri_ref = {}
    for k in pulses:
        neg, pos = TABLE_3_4[k][-1], TABLE_3_4[k][+1]
        tr, xr = _piecewise_reference(lambda s, u=u_of(k): float(u(s)), t_end, neg, pos)
        order = np.argsort(tr, kind="stable")
        x = np.interp(t, tr[order], xr[order])
        w = np.where(x >= 0, 2 * math.pi * pos[0], 2 * math.pi * neg[0])
        dri_ref[k] = w * w * x / G
        assert dri_ref[k].min() < 0 < dri_ref[k].max()  # both sides reached on every axis
        # measured: ≤ 2.5e-4 (the sampled exact stepping vs DOP853 at 20 kHz); 1e-3 demanded
        assert out["dri_max"][k] == pytest.approx(dri_ref[k].max(), rel=1e-3)
        assert out["dri_min"][k] == pytest.approx(dri_ref[k].min(), rel=1e-3)
    for level, lim in TABLE_3_5.items():
        irc = np.sqrt(sum((d / np.where(d >= 0, lim[k][1], lim[k][0])) ** 2 for k, d in dri_ref.items()))
        assert out["by_level"][level] == pytest.approx(irc.max(), rel=1e-3)  # measured ≤ 1e-4
    assert out["value"] == out["by_level"]["low"]
