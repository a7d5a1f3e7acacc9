"""Closed forms behind a segmented occupant's dynamics on a moving base, in MuJoCo.

Two small rail occupants, written here as structure documents (masses on vertical rails,
fix = ["u"], over a deck node fixed in u and v that is also the seat node), with gravity:

* a 2-DOF chain, base –(contact k1, c1)– m1 –(spring k2 ‖ damper c2)– m2, which stays in
  contact: its steady-state response to a harmonic heave of the base against the analytic
  frequency response (the contact linearised at its rest compression δ_ref, where the
  Hunt–Crossley law is exactly the pair k1, c1), and its response to a half-sine pulse
  against modal superposition of the same linear system (and against the exact contact law
  integrated by scipy to 1e-12);
* a single mass on the contact, thrown off by a short, strong upward pulse: lift-off,
  ballistic flight in the deck frame, landing, impulse–momentum and energy conservation,
  and the run summary's lift-off count and longest flight.

Every expected value is computed here from a closed form written here; both steppings
("reference" and "adaptive") are checked against the same closed forms.  The occupant roles
(pelvis and head sites, the contact element) are looked up by the names the published model's
fragment writes (``sms_mj.occupants.fragment``), so the nodes and the contact carry those
names and the [seat] table names that model; the masses and links are this file's own.
SI units throughout (m, s, kg, N).
"""
import dataclasses
import functools

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import sms_mj
from fem_reference import structure
from sms_mj.engine.deck import DeckExcitation
from sms_mj.models.from_structure import seat_from_structure

G = 9.80665
STEPPINGS = ("reference", "adaptive")

# ---- the 2-DOF occupant -------------------------------------------------------------------
M1, M2 = 20.0, 40.0  # kg: m1 on the contact (the "pelvis" node), m2 above it (the "head" node)
K1, C1 = 6.0e4, 1.2e3  # the contact: N/m, N·s/m at its rest compression
K2, C2 = 1.0e5, 1.5e3  # the link m1–m2
Y1, Y2 = 0.30, 0.60  # rail heights of m1, m2 over the deck node at rest, m (geometry only)
D1 = (M1 + M2) * G / K1  # the contact's static compression: it carries both masses
D2 = M2 * G / K2  # the link's static compression


def two_dof_doc(*, c1=C1, c2=C2):
    """The structure document of the 2-DOF occupant, at static rest as written (the free
    lengths are the rest distances plus the static compressions)."""
    return {
        "schema": "sms-mj-structure/1", "name": "two-dof-occupant", "gravity": G,
        "node": [{"name": "deck", "x": 0.0, "y": 0.0, "fix": ["u", "v"]},
                 {"name": "occupant_pelvis", "x": 0.0, "y": Y1, "fix": ["u"]},
                 {"name": "occupant_head", "x": 0.0, "y": Y2, "fix": ["u"]}],
        "element": [
            {"name": "occupant_contact", "type": "contact", "nodes": ["deck", "occupant_pelvis"], "k": K1, "c": c1,
             "delta_ref": D1, "L0": Y1 + D1, "side": "compression"},
            {"name": "occupant_lumbar", "type": "spring", "nodes": ["occupant_pelvis", "occupant_head"], "k": K2,
             "L0": Y2 - Y1 + D2},
            {"name": "occupant_lumbar_damper", "type": "damper", "nodes": ["occupant_pelvis", "occupant_head"],
             "c": c2}],
        "mass": [{"node": "occupant_pelvis", "m": M1}, {"node": "occupant_head", "m": M2}],
        "seat": {"seat_node": "deck", "occupant_kg": M1 + M2, "occupant_nodes": ["occupant_pelvis", "occupant_head"],
                 "occupant": "boileau-rakheja"},
    }


def two_dof_model():
    return seat_from_structure(structure.parse(two_dof_doc(), "two-dof-occupant"), seat_node="deck")


def linear_two_dof():
    """The 2-DOF linearised about its rest (the contact is k1, c1 there) in the deck frame:
    state y = (x1, x2, ẋ1, ẋ2), x the rails' displacements from rest relative to the deck,
    ẏ = A y + b a0(t) (a0 the deck's heave acceleration), absolute accelerations of m1, m2 =
    Cy y.  Returns (M, Cmat, K, A, b, Cy)."""
    M = np.diag([M1, M2])
    K = np.array([[K1 + K2, -K2], [-K2, K2]])
    Cm = np.array([[C1 + C2, -C2], [-C2, C2]])
    Mi = np.linalg.inv(M)
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-Mi @ K, -Mi @ Cm]])
    b = np.array([0.0, 0.0, -1.0, -1.0])  # the deck's acceleration acts on both masses as −a0
    Cy = np.hstack([-Mi @ K, -Mi @ Cm])  # absolute acceleration ẍ + a0 = M⁻¹(−K x − C ẋ)
    return M, Cm, K, A, b, Cy


def transmissibility(f_hz):
    """Absolute acceleration of (m1, m2) per unit base acceleration at f_hz, complex (the
    phase is the lead over the base): (K − Ω²M + iΩC)⁻¹ (k1 + iΩc1) e1."""
    M, Cm, K, _, _, _ = linear_two_dof()
    w = 2 * np.pi * f_hz
    return np.linalg.solve(K - w * w * M + 1j * w * Cm, np.array([K1 + 1j * w * C1, 0.0]))


HOT = 0.3  # the adaptive rule's accurate bound h·ω ≤ 0.3 at a spring (sms_mj/engine/timestep.py)
LINEAR_HOT = 0.6  # its bound on a segmented occupant's linear link (the same file)
DAMP_ACCURATE = 2.0  # its h·λ bound on a decay rate (the same file)


def adaptive_ceiling_two_dof():
    """The largest step the adaptive path can take on the 2-DOF, s: its large step, and the
    quiet step after a pulse, are at most (timestep.py) HOT/(1.4·√(k1/m1)) of the contact (it
    moves m1 alone), LINEAR_HOT/√(k2/μ) of the occupant's linear link (μ = m1·m2/(m1 + m2)),
    and DAMP_ACCURATE/λ, λ the larger of the link damper's c2/μ and the fastest real root of
    the linearised system (none here: both modes are underdamped)."""
    lam = np.linalg.eigvals(linear_two_dof()[3])
    real = -lam.real[np.abs(lam.imag) < 1e-9 * np.abs(lam)]
    rate = float(np.max(real, initial=C2 * (M1 + M2) / (M1 * M2)))
    return min(HOT / (1.4 * np.sqrt(K1 / M1)), LINEAR_HOT / np.sqrt(K2 * (M1 + M2) / (M1 * M2)), DAMP_ACCURATE / rate)


def rk4_error_estimate(h, rate):
    """The relative error RK4 leaves on a linear response whose fastest rate (the largest
    |eigenvalue| of the system matrix, or the forcing frequency) is ``rate``: the step's
    local error is (h·rate)⁵/120 of the state, the steady (or decaying) response carries it
    over about 1/(h·rate) steps, so (h·rate)⁴/120."""
    return (h * rate) ** 4 / 120.0


def fundamental(t, a, w):
    """The complex amplitude p + i q of a(t) ≈ p sin ωt + q cos ωt (least squares over the
    samples, which span a whole number of periods: other harmonics drop out)."""
    B = np.stack([np.sin(w * t), np.cos(w * t)], axis=1)
    p, q = np.linalg.lstsq(B, a, rcond=None)[0]
    return p + 1j * q


def test_the_rails_compile_at_rest_over_a_deck_seat_node():
    """The compiler accepts a deck node (u and v fixed) as the seat node with the rails as
    the only moving bodies: two slide joints along the deck's z, and the document's own
    geometry is the static rest (the contact carries (m1 + m2)·g, the link m2·g)."""
    import mujoco

    from sms_mj.engine.simulate import static_equilibrium

    model = two_dof_model()
    m = model.compile()
    slides = [j for j in range(m.njnt) if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_SLIDE]
    assert m.njnt == len(slides) == 2
    for j in slides:
        np.testing.assert_allclose(m.jnt_axis[j], [0.0, 0.0, 1.0], atol=1e-12)
    assert m.site_bodyid[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, "deck")] == 0  # the world: the deck
    np.testing.assert_allclose(static_equilibrium(model), 0.0, atol=1e-9)
    res = sms_mj.simulate(model, sms_mj.half_sine(peak_g=PULSE_G, duration_ms=PULSE_MS), duration=0.01)
    f0 = dict(zip(res.element_names, res.forces[0]))
    assert f0["occupant_contact"] == pytest.approx((M1 + M2) * G, rel=1e-9)
    assert f0["occupant_lumbar"] == pytest.approx(M2 * G, rel=1e-9)


# ---- 1(a): harmonic heave ---------------------------------------------------------------
A_HARM = 0.002 * G  # m/s²: the base's acceleration amplitude (why so small: below)
DT_RECORD = 2.5e-5  # s: the record's sample spacing (its interpolation error: below)
WINDOW_S = 1.0  # s fitted: a whole number of periods at 2, 5 and 12 Hz


@pytest.mark.parametrize("stepping", STEPPINGS)
@pytest.mark.parametrize("f_hz", [2.0, 5.0, 12.0])
def test_harmonic_heave_steady_state_is_the_frequency_response(f_hz, stepping):
    """After the transient, the absolute accelerations of m1 and m2 have the amplitude and
    phase of the analytic 2-DOF frequency response (contact never open)."""
    _, _, _, A, b, Cy = linear_two_dof()
    w = 2 * np.pi * f_hz
    lam, V = np.linalg.eig(A)
    # from rest, y = y_ss + e^{At}(0 − y_ss(0)), y_ss(t) = a·Im(Y e^{iωt}), Y = (iω − A)⁻¹ b;
    # in modes the transient's accelerations are bounded by Σ_j |Cy V_j| |(V⁻¹ y_ss(0))_j|
    # e^{Re λ_j t}: the window starts where that is below 1e-8 of the steady amplitude
    Y = np.linalg.solve(1j * w * np.eye(4) - A, b)
    modal = np.abs(Cy @ V).max(axis=0) * np.abs(np.linalg.solve(V, Y.imag))
    steady = float(np.min(np.abs(Cy @ Y)))

    def transient(t):
        return float(np.sum(modal * np.exp(lam.real * t))) / steady

    t_window = 0.0
    while transient(t_window) > 1e-8:
        t_window += 0.05
    duration = t_window + WINDOW_S
    t_rec = np.arange(0.0, duration + 10 * DT_RECORD, DT_RECORD)
    deck = DeckExcitation(t=t_rec, az=A_HARM * np.sin(w * t_rec), label=f"harmonic {f_hz:g} Hz")
    res = sms_mj.simulate(two_dof_model(), deck, duration=duration, stepping=stepping)
    t = res.t
    on = (t >= duration - WINDOW_S - 1e-9) & (t < duration - 1e-9)  # [start, end): whole periods
    assert np.isclose(np.count_nonzero(on) * res.dt, WINDOW_S, rtol=1e-9)
    want = transmissibility(f_hz)
    got = np.array([fundamental(t[on], res.body_acc[s][on, 2], w) / A_HARM for s in ("occupant_pelvis",
                                                                                   "occupant_head")])
    err = np.abs(got / want - 1.0)  # amplitude and phase together: |Z/T − 1| ≥ both |ΔA/A| and |Δφ|

    # the contact stays closed: force > 0 at every sample, no lift-off in the summary
    ic = res.element_names.index("occupant_contact")
    assert np.min(res.forces[:, ic]) > 0
    assert res.summary.lift_off_events == 0
    # Error budget (relative to |T|):
    # * the step: RK4's (h·λ)⁴/120 with λ the largest rate of the system or the forcing (the
    #   modes' |λ| ≈ 98 rad/s here), h the run's step (the reference step; on the adaptive
    #   path its ceiling, adaptive_ceiling_two_dof, which is its large step here).  RK4's
    #   discrete steady state on this linear system, evaluated exactly (the periodic
    #   solution of one step's linear map), is 0.65–0.67 of this estimate at 12 Hz and far
    #   less at 2 and 5 Hz, so the estimate with a factor 4 bounds it;
    # * the adaptive path's output is a not-a-knot cubic spline through its steps,
    #   resampled: (h·Ω)⁴/384 on the fitted sinusoid (Spline's own bound), ×4;
    # * the record: linear interpolation between samples Δ apart misses a sine by at most
    #   (Ω·Δ)²/8 of it (4e-7 at 12 Hz);
    # * the contact law is linear only at δ_ref: its damping is c1·δ/δ_ref.  With the
    #   relative motion u = δ − δ_ref of amplitude ε·δ_ref the extra force c1·u·u̇/δ_ref is a
    #   pure second harmonic (u u̇ = ½ d(u²)/dt), which the whole-period fit rejects; it
    #   feeds back into the fundamental only at ε² (integrating the exact law with scipy at
    #   0.02 g, ε ≈ 3 %, leaves 2.2e-5 at 5 Hz, 0.024·ε², and a hundredth of that at 0.002 g;
    #   so the small amplitude).  Allowed: ε², ε from the analytic amplitude;
    # * the transient left at the window: below 1e-8 by the choice of the window.
    rate = max(float(np.max(np.abs(lam))), w)
    h = adaptive_ceiling_two_dof() if stepping == "adaptive" else res.dt
    assert stepping == "reference" or res.dt_large <= h * (1 + 1e-12)
    eps = abs((transmissibility(f_hz)[0] - 1.0) / (-w * w)) * A_HARM / D1  # |x1| / δ_ref
    tol = (4 * rk4_error_estimate(h, rate) + (4 * (h * w) ** 4 / 384 if stepping == "adaptive" else 0.0)
           + (w * DT_RECORD) ** 2 / 8 + eps ** 2 + 1e-8)
    assert np.all(err < tol), (err, tol)


# ---- 1(b): a half-sine pulse in contact --------------------------------------------------
PULSE_G, PULSE_MS = 0.005, 100.0  # small: the contact's compression moves by ε ≈ 0.5 % of δ_ref
RUN_S = 0.8


def half_sine_modal(t, peak, T):
    """The linear 2-DOF's response from rest to a0 = peak·sin(πt/T) on [0, T], by modal
    superposition: with A = V Λ V⁻¹, each mode η_j' = λ_j η_j + β_j a0 (β = V⁻¹ b) has
    η_j(t) = β_j·peak·(Ω e^{λt} − λ sin Ωt − Ω cos Ωt)/(λ² + Ω²) on the pulse (Ω = π/T) and
    η_j(T) e^{λ(t−T)} after it.  Returns the states (n, 4) and the absolute accelerations of
    m1, m2 (n, 2)."""
    _, _, _, A, b, Cy = linear_two_dof()
    lam, V = np.linalg.eig(A)
    beta = np.linalg.solve(V, b)
    w = np.pi / T

    def during(tt):
        tt = np.asarray(tt)[:, None]
        return beta * peak * (w * np.exp(lam * tt) - lam * np.sin(w * tt) - w * np.cos(w * tt)) / (lam ** 2 + w ** 2)

    t = np.asarray(t, dtype=float)
    after = during([T]) * np.exp(lam * (np.maximum(t, T) - T)[:, None])
    eta = np.where((t <= T)[:, None], during(np.minimum(t, T)), after)
    y = (eta @ V.T).real
    return y, y @ Cy.T


def hunt_crossley_two_dof(t, peak, T):
    """The 2-DOF with the contact's own law, P = max(0, k1 δ + c1 (δ/δ_ref) δ̇) (δ = δ_ref − x1),
    the spring and the damper, integrated by scipy (DOP853, rtol 1e-12) on [0, T] and after
    it (the input's kink at T is a segment end).  Returns the absolute accelerations (n, 2)."""
    w = np.pi / T

    def acc(y):
        x1, x2, v1, v2 = y
        d, dd = D1 - x1, -v1
        p = max(0.0, K1 * d + C1 * (d / D1) * dd) if d > 0 else 0.0
        f = K2 * (x2 - x1 - D2) + C2 * (v2 - v1)  # the link's tension
        return np.array([(p + f) / M1 - G, -f / M2 - G])  # absolute: the relative ones + a0

    def rhs(tt, y, on):
        a0 = peak * np.sin(w * tt) if on else 0.0
        return np.concatenate([y[2:], acc(y) - a0])

    out = np.empty((t.size, 2))
    y0 = np.zeros(4)
    for on, (a, b) in ((True, (0.0, T)), (False, (T, t[-1]))):
        sel = (t >= a) & (t <= b) if on else t > a
        sol = solve_ivp(rhs, (a, b), y0, method="DOP853", rtol=1e-12, atol=1e-15, t_eval=t[sel], args=(on,),
                        dense_output=True)
        out[sel] = np.array([acc(y) for y in sol.y.T])
        y0 = sol.sol(b)
    return out


@pytest.mark.parametrize("stepping", STEPPINGS)
def test_half_sine_in_contact_is_the_modal_superposition(stepping):
    """The absolute accelerations of m1 and m2 under a small half-sine pulse of the base:
    the whole time response, the peak and the time of the peak, against modal superposition
    of the linear 2-DOF and against the exact contact law integrated to 1e-12."""
    T = PULSE_MS / 1000.0
    peak = PULSE_G * G
    res = sms_mj.simulate(two_dof_model(), sms_mj.half_sine(peak_g=PULSE_G, duration_ms=PULSE_MS), duration=RUN_S,
                          stepping=stepping)
    t = res.t
    got = np.stack([res.body_acc[s][:, 2] for s in ("occupant_pelvis", "occupant_head")], axis=1)
    y, lin = half_sine_modal(t, peak, T)
    exact = hunt_crossley_two_dof(t, peak, T)
    ic = res.element_names.index("occupant_contact")
    assert np.min(res.forces[:, ic]) > 0 and res.summary.lift_off_events == 0
    eps = float(np.max(np.abs(y[:, 0]))) / D1  # the compression's excursion / δ_ref
    scale = np.max(np.abs(lin), axis=0)
    err_lin = np.max(np.abs(got - lin), axis=0) / scale
    err_exact = np.max(np.abs(got - exact), axis=0) / scale
    lam = float(np.max(np.abs(np.linalg.eigvals(linear_two_dof()[3]))))
    h = adaptive_ceiling_two_dof() if stepping == "adaptive" else res.dt
    assert stepping == "reference" or res.dt_large <= h * (1 + 1e-12)
    # Tolerances, relative to each mass's peak |a|:
    # * against the exact law: RK4's (h·λ)⁴/120 (λ ≈ 98 rad/s the fastest mode, h the run's
    #   step; on the adaptive path its ceiling, also after the pulse), ×4 (measured: 0.08 of
    #   the estimate on the reference path, 0.14 on the adaptive one), with the adaptive
    #   output spline's (h·λ)⁴/384 ×4, and scipy's 1e-10;
    # * against the linear closed form, in addition the law's linearisation: its damping is
    #   c1·δ/δ_ref, within c1·(1 ± ε) over the run (ε the compression's excursion over δ_ref
    #   from the closed form), so the dropped force c1·u·u̇/δ_ref is at most ε of the contact's
    #   damping force, and the response it drives at most ε of the response (measured 0.26 ε).
    tol_exact = (4 * rk4_error_estimate(h, lam) + (4 * (h * lam) ** 4 / 384 if stepping == "adaptive" else 0.0)
                 + 1e-10)
    tol_lin = tol_exact + eps
    assert np.all(err_exact < tol_exact), (err_exact, tol_exact)
    assert np.all(err_lin < tol_lin), (err_lin, tol_lin)
    # the peak and its time.  The closed form's own peak (t*, a*) on a 1 µs grid; MuJoCo's
    # is the largest of its samples, h_out = res.dt apart: that sample lies within h_out/2 of
    # t* and below a* by at most ½|ä(t*)|(h_out/2)², once the response's error is allowed for.
    # The linearisation's error e(t) (|e| ≤ ε·scale, |ė| ≤ ε·max|ȧ|) moves the peak by at most
    # ε·max|ȧ|/|ä(t*)| and its value by ε·scale.  Against the exact law on the same samples:
    # the same sample, the same value to tol_exact.
    tf = np.arange(0.0, 0.3, 1e-6)
    _, fine = half_sine_modal(tf, peak, T)
    for j in range(2):
        k, kx, kf = int(np.argmax(got[:, j])), int(np.argmax(exact[:, j])), int(np.argmax(fine[:, j]))
        a_dot = np.gradient(fine[:, j], tf)
        a_ddot = float(np.gradient(a_dot, tf)[kf])
        shift = eps * float(np.max(np.abs(a_dot))) / abs(a_ddot)
        assert k == kx
        assert abs(got[k, j] - exact[k, j]) <= tol_exact * scale[j]
        assert abs(t[k] - tf[kf]) <= res.dt / 2 + shift
        sag = 0.5 * abs(a_ddot) * (res.dt / 2) ** 2
        assert -(tol_lin * scale[j] + sag) <= got[k, j] - fine[kf, j] <= tol_lin * scale[j]


# ---- 2: a drop with lift-off and landing -------------------------------------------------
MASS, K_C = 60.0, 6.0e4  # kg, N/m: one mass on the contact (ω = 31.6 rad/s)
D_REF = MASS * G / K_C  # its rest compression
L0_C = Y1 + D_REF  # the contact's free length: it is apart above it
THROW_G, THROW_MS = 10.0, 20.0  # the base's upward half-sine: short against the contact's 0.2 s period
DROP_S = 0.8


def drop_model(c):
    """The single mass on the contact of damping c (N·s/m at δ_ref).  The run's occupant roles
    name the published model's pelvis and head nodes; with one segment the head is the
    pelvis (set here on the roles: the lift-off keys read the contact, and the head's peak
    is then the pelvis's)."""
    doc = {
        "schema": "sms-mj-structure/1", "name": "drop-occupant", "gravity": G,
        "node": [{"name": "deck", "x": 0.0, "y": 0.0, "fix": ["u", "v"]},
                 {"name": "occupant_pelvis", "x": 0.0, "y": Y1, "fix": ["u"]}],
        "element": [{"name": "occupant_contact", "type": "contact", "nodes": ["deck", "occupant_pelvis"], "k": K_C,
                     "c": c, "delta_ref": D_REF, "L0": L0_C, "side": "compression"}],
        "mass": [{"node": "occupant_pelvis", "m": MASS}],
        "seat": {"seat_node": "deck", "occupant_kg": MASS, "occupant_nodes": ["occupant_pelvis"],
                 "occupant": "boileau-rakheja"},
    }
    model = seat_from_structure(structure.parse(doc, "drop-occupant"), seat_node="deck")
    return dataclasses.replace(model, occupant={**model.occupant, "head": "occupant_pelvis"})


def undamped_throw(peak, T):
    """The closed form of the undamped (c = 0) contact thrown by a0 = peak·sin(πt/T): x the
    mass's rise from rest relative to the deck, ẍ + ω²x = −a0 while in contact (x < δ_ref).
    From rest, x = −peak/(ω² − Ω²)·(sin Ωt − (Ω/ω) sin ωt) on the pulse (Ω = π/T); after it
    x = X cos(ω(t − T) − φ).  It leaves the contact rising through x = δ_ref, at
    v = ω√(X² − δ_ref²), flies 2v/g, lands at −v and is in contact again for
    2(π − arccos(δ_ref/X))/ω, with no loss: the same flight again and again."""
    w, W = np.sqrt(K_C / MASS), np.pi / T
    s = -peak / (w * w - W * W)
    xT = s * (np.sin(W * T) - W / w * np.sin(w * T))
    vT = s * (W * np.cos(W * T) - W * np.cos(w * T))
    X, phi = np.hypot(xT, vT / w), np.arctan2(vT / w, xT)
    r = D_REF / X
    theta = phi - np.arccos(r)  # ω(t − T) at the first rising crossing, mod 2π
    t_off = T + np.mod(theta, 2 * np.pi) / w
    v = w * np.sqrt(X * X - D_REF * D_REF)
    return {"t_off": t_off, "v": v, "flight": 2 * v / G, "contact": 2 * (np.pi - np.arccos(r)) / w, "xT": xT, "vT": vT,
            "X": X, "energy": 0.5 * MASS * vT ** 2 + MASS * G * (Y1 + xT) + 0.5 * K_C * (D_REF - xT) ** 2}


def stretches(mask):
    """[(first, last) sample index] of the runs of True in ``mask``."""
    m = np.concatenate([[False], mask, [False]]).astype(int)
    d = np.diff(m)
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1) - 1))


@functools.lru_cache(maxsize=None)
def spline_through_a_kink():
    """(c_z, c_v): the largest error of a not-a-knot cubic spline through unit-spaced samples
    of the truncated cubic (t − θ)₊³/6 and of the truncated quadratic (t − θ)₊²/2, over the
    offsets θ of the kink within a step: a motion whose acceleration's slope jumps by J at a
    point between the samples h apart is interpolated to c_z·J·h³ in position and (its rate
    to) c_v·J·h² in velocity."""
    from scipy.interpolate import CubicSpline

    knots = np.arange(-12.0, 13.0)
    fine = np.linspace(-12.0, 12.0, 4801)
    cz = cv = 0.0
    for th in np.linspace(0.0, 1.0, 41):
        for p, c in ((3, "z"), (2, "v")):
            f = lambda x: np.where(x > th, (x - th) ** p / (6 if p == 3 else 2), 0.0)  # noqa: E731
            e = float(np.max(np.abs(CubicSpline(knots, f(knots), bc_type="not-a-knot")(fine) - f(fine))))
            cz, cv = (max(cz, e), cv) if c == "z" else (cz, max(cv, e))
    return cz, cv


@pytest.mark.parametrize("stepping", STEPPINGS)
@pytest.mark.parametrize("c", [0.0, 300.0])
def test_drop_lift_off_flight_landing(c, stepping):
    """A short strong upward pulse throws the mass off the contact: ballistic flight in the
    deck frame, flight 2v/g, impulse = momentum change + m·g·T, energy conserved without
    damping, and the summary's lift-offs are the flights."""
    peak, T = THROW_G * G, THROW_MS / 1000.0
    res = sms_mj.simulate(drop_model(c), sms_mj.half_sine(peak_g=THROW_G, duration_ms=THROW_MS), duration=DROP_S,
                          stepping=stepping)
    t, ho = res.t, res.dt
    ic = res.element_names.index("occupant_contact")
    L, V, F = res.lengths[:, ic], res.rates[:, ic], res.forces[:, ic]
    w = np.sqrt(K_C / MASS)
    vmax = float(np.max(np.abs(V[t > T])))
    # The step at the contact's edge.  Just inside it the law's tangent stiffness is
    # k + c·δ̇/δ_ref (its rate term): at most k_hi = k + c·v/δ_ref (landing, v ≤ vmax),
    # ω_hi = √(k_hi/m).  The reference path steps h = res.dt.  The adaptive path steps its
    # large step on the pulse and, once the deck is quiet, at most HOT/(1.4·ω) (its quiet
    # ceiling: the rest-state bound of this one spring, timestep.py); the contact itself is
    # not probed there (its max_stiffness k allows that step), so ω_e·h ≤ ω_hi·HOT/(1.4·ω).
    w_hi = np.sqrt((K_C + c * vmax / D_REF) / MASS)
    h = ho if stepping == "reference" else HOT / (1.4 * w)
    assert stepping == "reference" or res.dt_large <= h
    wh = w_hi * h
    # With separation slower than k·δ_ref/c = m·g/c the Hunt–Crossley force vanishes exactly
    # where the mass is above the contact's free length: force record and positions agree at
    # every sample
    assert c == 0 or vmax < MASS * G / c
    assert np.array_equal(F > 0, L < L0_C)

    # Crossing error.  The contact's stiffness jumps from 0 to k at δ = 0 (its force does
    # not), so a step across the edge is a quadrature of a kinked acceleration: RK4's stages
    # (Simpson's weights at 0, h/2, h) on the ramp J·(t − t*)₊, J = ω_e²·v, miss its
    # integral by J·h²·(θ − 3θ²)/6 for a crossing at θ·h (θ ≤ ½; symmetric beyond), at most
    # J·h²/24: a velocity error (ω_e·h)²/24 of v and an energy error (ω_e·h)²/12 of ½mv² per
    # crossing (a stand-alone RK4 on this mass reaches that bound to 0.1 % over θ).
    # Allowed: 2× that, per crossing.
    dv_cross = 2 * wh ** 2 / 24  # of v, per crossing
    # The adaptive output is a not-a-knot spline through its steps, resampled: through the
    # kink it is off by c_z·J·h³ in position and c_v·J·h² in velocity (spline_through_a_kink);
    # the reference output is the steps themselves
    cz, cv = spline_through_a_kink() if stepping == "adaptive" else (0.0, 0.0)

    # the flights from the force record: the stretches with no contact force after contact
    flights = [(i, j) for i, j in stretches(F <= 0) if np.any(F[:i] > 0)]
    assert flights and t[flights[0][0]] > T  # the first lift-off comes after the pulse: the deck is inertial
    crossings = 0  # edges crossed so far
    tol_t_max = 0.0
    complete = []  # 2v/g of the flights that landed within the run
    for i, j in flights:
        # (i) the flight.  From the lift-off sample (the first with no force) the ballistic
        # parabola in the deck frame (only gravity acts: the deck moves at constant velocity)
        # gives the speed through the free length v = √(V² + 2g(L − L0)) and the time it
        # passed it; the mass then follows that parabola and lands at t_off + 2v/g.
        vc = float(np.sqrt(V[i] ** 2 + 2 * G * (L[i] - L0_C)))
        tc = t[i] - (vc - V[i]) / G
        t_land = tc + 2 * vc / G
        tt = t[i:j + 1]
        z_err = float(np.max(np.abs(L[i:j + 1] - (L0_C + vc * (tt - tc) - 0.5 * G * (tt - tc) ** 2))))
        v_err = float(np.max(np.abs(V[i:j + 1] - (vc - G * (tt - tc)))))
        # Tolerances: the lift-off sample's state is the step's (reference: RK4 is exact on
        # the free flight from it on, to rounding) or the spline's, off by c_z·J·h³ and
        # c_v·J·h² (J ≤ ω_e²·v); that velocity error carries over the flight, and the
        # landing end adds the spline's error again
        J = wh ** 2 / h ** 2 * vc
        dv0 = cv * J * h ** 2
        tol_z = 2 * cz * J * h ** 3 + dv0 * (t[j] - tc) + 1e-12
        tol_v = 2 * cv * J * h ** 2 + 1e-12
        tol_t = 2 * dv0 / G + tol_z / vc + 1e-9
        assert z_err <= tol_z and v_err <= tol_v, (z_err, tol_z, v_err, tol_v)
        # lift-off between the last sample with force and the first without; landing
        # between the last without and the next with
        assert t[i - 1] - tol_t < tc <= t[i] + tol_t
        tol_t_max = max(tol_t_max, tol_t)
        crossings += 1
        if j + 1 < t.size:
            assert t[j] - tol_t < t_land <= t[j + 1] + tol_t
            crossings += 1
            complete.append(2 * vc / G)

    # (iv) the summary against the flights found from the positions: the stretches where
    # the mass is at or above the contact's free length (L ≥ L0), after contact.  The summary
    # counts a lift-off per stretch of zero force and measures each by its zero-force
    # samples, so its longest is within one output sample of the longest flight's 2v/g.
    above = [(i, j) for i, j in stretches(L >= L0_C) if np.any(L[:i] < L0_C)]
    s = res.summary
    assert above == flights
    assert s.lift_off_events == len(above)
    assert abs(s.longest_lift_off_s - max(complete)) <= ho + 2 * tol_t_max

    # (ii) impulse–momentum over the whole run, from rest (deck and mass) to the end: the
    # deck's velocity change is the half-sine's 2·peak·T/π, the mass's absolute velocity is
    # the deck's plus its rate V, so ∫F dt = m·(2·peak·T/π + V(end)) + m·g·duration.
    # Tolerances: each crossing's quadrature of the kinked force (dv_cross·m·v); the
    # trapezoid on the output samples (h_out²/12 times the jumps of dF/dt = k·v at the edges,
    # Euler–Maclaurin); on the adaptive path the spline's force error, k·c_z·J·h³ over about
    # two steps at each edge, and (ωh)⁴/384 of the impulse where it is smooth.
    impulse = float(np.sum(0.5 * (F[1:] + F[:-1]) * np.diff(t)))
    want = MASS * (2 * peak * T / np.pi + V[-1]) + MASS * G * t[-1]
    tol_imp = (crossings * (MASS * dv_cross * vmax + ho ** 2 / 12 * K_C * vmax + K_C * cz * wh ** 2 * vmax * h * 2 * h)
               + (w * h) ** 4 / 384 * want * (stepping == "adaptive") + 1e-9 * want)
    assert abs(impulse - want) <= tol_imp

    if c > 0:
        return
    # The undamped contact: the closed form of the throw (undamped_throw)
    cf = undamped_throw(peak, T)
    period = cf["flight"] + cf["contact"]
    offs = cf["t_off"] + period * np.arange(10)
    assert s.lift_off_events == int(np.sum(offs < t[-1]))
    assert min(abs(offs - t[-1])) > 0.02 and min(abs(offs + cf["flight"] - t[-1])) > 0.02  # no flight cut at the end
    # (i) first lift-off: its time and speed.  Tolerances: the crossing's velocity error
    # (dv_cross·v, and the spline's c_v·J·h²) moves the back-extrapolated time by δv/g; RK4's
    # phase error over the contact, (ωh)⁴/120 per radian, moves it by t_off·(ωh)⁴/120.
    i0 = flights[0][0]
    v0 = float(np.sqrt(V[i0] ** 2 + 2 * G * (L[i0] - L0_C)))
    t0 = t[i0] - (v0 - V[i0]) / G
    dv = (dv_cross + cv * wh ** 2) * cf["v"]
    assert abs(v0 - cf["v"]) <= dv
    assert abs(t0 - cf["t_off"]) <= dv / G + cf["t_off"] * (w * h) ** 4 / 120 + 1e-9
    # the flights: each lasts 2v/g, the closed form's v (the crossings' errors add up: the
    # k-th flight has seen 2k + 1 crossings), and the summary's longest is one of them
    for k, d in enumerate(complete):
        assert abs(d - cf["flight"]) <= 2 * (2 * k + 1) * dv / G, (k, d, cf["flight"])
    assert abs(s.longest_lift_off_s - cf["flight"]) <= ho + 2 * (2 * len(complete) - 1) * dv / G
    # (iii) energy: with c = 0 the mechanical energy in the deck frame after the pulse,
    # ½mV² + m·g·L + ½k·max(0, L0 − L)², is the closed form's, at every flight's apex and
    # every deepest compression (samples far from the edges, where the output is the steps'
    # own or a spline through smooth motion).  Tolerance: (ω_e·h)²/12 of ½mv² per crossing
    # before it (×2), and on the adaptive path the spline's (ωh)⁴/384 of the oscillation's
    # energy ½mω²X² (twice: position and rate).
    E = 0.5 * MASS * V ** 2 + MASS * G * L + 0.5 * K_C * np.maximum(L0_C - L, 0.0) ** 2
    contacts = [(a, b) for a, b in stretches(F > 0) if t[a] > T]
    marks = sorted([(i + int(np.argmax(L[i:j + 1])), 2 * n + 1) for n, (i, j) in enumerate(flights)]
                   + [(a + int(np.argmin(L[a:b + 1])), 2 * n + 2) for n, (a, b) in enumerate(contacts)])
    ke = 0.5 * MASS * cf["v"] ** 2
    e_osc = 0.5 * MASS * w * w * cf["X"] ** 2
    for k, ncross in marks:
        tol_e = ncross * 2 * wh ** 2 / 12 * ke + 2 * (w * h) ** 4 / 384 * e_osc * (stepping == "adaptive") \
            + 1e-12 * cf["energy"]
        assert abs(E[k] - cf["energy"]) <= tol_e
