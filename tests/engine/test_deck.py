"""Deck motion: the simulated deck follows the input exactly (closed-form free-body checks)."""
import math

import mujoco
import numpy as np
import pytest

from sms_mj import G
from sms_mj.engine.deck import DeckExcitation, HalfSine, drop_test_deck
from sms_mj.models.base import HINGE, SLIDE, SPHERE, SeatModel, inertial, visual_geom
from sms_mj.engine.physics import SeatPhysics


def free_body():
    """A free body on slide x, slide z and hinge y."""
    def build(spec, model):
        spec.worldbody.add_site(name="anchor", pos=[0, 0, -5.0])
        b = spec.worldbody.add_body(name="body", pos=[0.7, 0, 0.4])
        b.add_joint(name="x", type=SLIDE, axis=[1, 0, 0])
        b.add_joint(name="z", type=SLIDE, axis=[0, 0, 1])
        b.add_joint(name="ry", type=HINGE, axis=[0, 1, 0])
        inertial(b, 3.0, pos=[0.1, 0, 0.05], inertia=[0.2, 0.3, 0.25])
        visual_geom(b, SPHERE, [0.05])
        b.add_site(name="s")
    return SeatModel("free", {}, build, [], "s")


def run(model, deck, t_end, dt):
    m = model.compile(deck=deck, dt=dt)
    ph = SeatPhysics(model, m)
    d = ph.d
    mujoco.mj_forward(m, d)
    # the body starts at rest in the inertial frame; with a pitch rate of 0 at t = 0 that is rest in the deck
    out, ts = [], []
    for i in range(int(round(t_end / dt)) + 1):
        ts.append(d.time)
        out.append((d.xipos[1].copy(), d.qpos[2]))
        mujoco.mj_step(m, d)
    return np.array(ts), np.array([o[0] for o in out]), np.array([o[1] for o in out])


def test_translating_deck_free_body_stays_in_free_fall():
    T = 0.15
    deck = DeckExcitation(ax=HalfSine(3 * G, T, 0.05), az=HalfSine(-5 * G, T))
    t, r, _ = run(free_body(), deck, 0.4, 1e-3)
    r0 = r[0]

    def disp(p, tt):  # ∫∫ of a half-sine from rest, m
        tau = np.clip(tt - p.start, 0, None)
        inside = np.minimum(tau, p.duration)
        s = p.peak * p.duration / math.pi * (inside - p.duration / math.pi * np.sin(math.pi * inside / p.duration))
        return s + np.where(tau > p.duration, p.delta_v * (tau - p.duration), 0.0)

    # inertial: free fall; deck-relative: minus the deck's own displacement
    exp_x = r0[0] - disp(deck.ax, t)
    exp_z = r0[2] - 0.5 * G * t ** 2 - disp(deck.az, t)
    scale = np.max(np.abs(np.stack([exp_x - r0[0], exp_z - r0[2]])))
    assert np.max(np.abs(r[:, 0] - exp_x)) <= 1e-6 * scale
    assert np.max(np.abs(r[:, 2] - exp_z)) <= 1e-6 * scale


def test_pitching_deck_free_body_is_exact():
    """Pitch only: a body at rest in inertial space is seen rotating by −φ(t) about the deck origin
    (gravity off, so the free body is at rest in inertial space)."""
    T = 0.3
    deck = DeckExcitation(pitch_acc=HalfSine(2.0, T))
    model = free_body()
    m = model.compile(deck=deck, dt=5e-4)
    ph = SeatPhysics(model, m)
    m.numeric_data[3] = 0.0  # g = 0 in the callback's block
    d = ph.d
    mujoco.mj_forward(m, d)
    p0 = d.xipos[1].copy()
    errs, scale = [], 0.0
    for i in range(1201):
        st = deck.evaluate([d.time])
        phi = st["pitch"][0]
        c, s = math.cos(phi), math.sin(phi)
        Rt = np.array([[c, 0, -s], [0, 1, 0], [s, 0, c]])  # R_y(φ)ᵀ
        exp = Rt @ p0
        errs.append(np.max(np.abs(d.xipos[1] - exp)))
        errs.append(abs((d.qpos[2] + phi)) * 0.1)  # relative rotation −φ, weighted by the body size
        scale = max(scale, np.max(np.abs(exp - p0)))
        mujoco.mj_step(m, d)
    assert max(errs) <= 1e-6 * scale


def test_pitch_kinematics_are_the_integrals_of_the_half_sine():
    """The deck's pitch rate and angle for a half-sine pitch acceleration (2 rad/s², 0.3 s):
    φ̇ = (aT/π)(1 − cos πτ/T), φ = (aT/π)(τ − (T/π) sin πτ/T), then constant rate 2aT/π."""
    T = 0.3
    deck = DeckExcitation(pitch_acc=HalfSine(2.0, T))
    t = np.linspace(0, 0.6, 601)
    st = deck.evaluate(t)
    tau = np.clip(t, 0, T)
    rate = 2.0 * T / math.pi * (1 - np.cos(math.pi * tau / T))
    ang = 2.0 * T / math.pi * (tau - T / math.pi * np.sin(math.pi * tau / T)) + np.where(t > T, 4.0 * T / math.pi * (t - T), 0)
    np.testing.assert_allclose(st["pitch_rate"], rate, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(st["pitch"], ang, rtol=1e-12, atol=1e-12)


def test_sampled_record_interpolation_and_exact_pitch_integrals():
    t = np.array([0.0, 0.1, 0.25, 0.3, 0.5])
    pa = np.array([0.0, 1.0, -2.0, 0.5, 0.0])
    deck = DeckExcitation(t=t, az=pa * 3, pitch_acc=pa)
    tq = np.linspace(-0.1, 0.7, 801)
    st = deck.evaluate(tq)
    np.testing.assert_allclose(st["az"], np.interp(tq, t, pa * 3, left=0, right=0), atol=1e-12)
    # at the samples themselves, the first and the last included, the record's own values
    np.testing.assert_allclose(deck.evaluate(t)["az"], pa * 3, rtol=0, atol=1e-12)
    # exact integrals of the piecewise-linear interpolant, by fine trapezoids (converges as h²)
    tf = np.linspace(0, 0.7, 700001)
    a = np.interp(tf, t, pa, left=0, right=0)
    rate = np.concatenate([[0], np.cumsum(0.5 * np.diff(tf) * (a[1:] + a[:-1]))])
    ang = np.concatenate([[0], np.cumsum(0.5 * np.diff(tf) * (rate[1:] + rate[:-1]))])
    sel = tq >= 0
    np.testing.assert_allclose(st["pitch_rate"][sel], np.interp(tq[sel], tf, rate), atol=1e-9)
    np.testing.assert_allclose(st["pitch"][sel], np.interp(tq[sel], tf, ang), atol=1e-9)


def test_drop_mode_deck_falls_at_delta_v_and_stops():
    hs = HalfSine(4 * G, 0.2)
    deck = drop_test_deck(hs)
    v = deck.deck_velocity(np.array([0.0, 0.1, 0.2, 1.0]))
    assert v[0, 1] == pytest.approx(-2 * 4 * G * 0.2 / math.pi)
    assert v[-1, 1] == pytest.approx(0.0, abs=1e-12)
    assert v[-2, 1] == pytest.approx(0.0, abs=1e-12)


def test_bad_records_are_rejected():
    with pytest.raises(ValueError, match="not increasing at sample 2"):
        DeckExcitation(t=[0.0, 0.1, 0.1], az=[0, 1, 2])
    with pytest.raises(ValueError, match="not finite at sample 1"):
        DeckExcitation(t=[0.0, 0.1, 0.2], az=[0, np.nan, 2])
    with pytest.raises(ValueError, match="duration"):
        HalfSine(10.0, 0.0)


def test_sampled_record_deck_velocity_is_the_exact_integral():
    """deck_velocity of a sampled record: the initial velocity plus the exact integral of the
    piecewise-linear interpolant (fine trapezoids here, converging as h²); zero acceleration
    before the record, constant velocity after it."""
    t = np.array([0.05, 0.1, 0.25, 0.3, 0.5])
    ax = np.array([0.5, 1.0, -2.0, 0.5, 0.2])
    az = np.array([1.0, -3.0, 4.0, 2.0, -1.0])
    deck = DeckExcitation(t=t, ax=ax, az=az, initial_velocity=(0.3, -0.7))
    tq = np.linspace(-0.1, 0.7, 801)
    v = deck.deck_velocity(tq)
    tf = np.linspace(-0.1, 0.7, 800001)
    for i, (a, v0) in enumerate(((ax, 0.3), (az, -0.7))):
        af = np.interp(tf, t, a, left=0, right=0)
        ref = v0 + np.concatenate([[0], np.cumsum(0.5 * np.diff(tf) * (af[1:] + af[:-1]))])
        # the record starts with a step (0.5, 1.0 at t = 0.05): the fine trapezoids smear it over
        # one 1e-6 s step, ≤ 5e-7 m/s; 1e-6 demanded
        np.testing.assert_allclose(v[:, i], np.interp(tq, tf, ref), rtol=0, atol=1e-6)


def test_absolute_acceleration_is_the_rigid_frame_formula():
    """The seat's absolute acceleration in deck axes against a = a_O + Ω̇×r + Ω×(Ω×r) + 2Ω×v
    + a_rel written with cross products, Ω = (0, ω, 0) and Ω̇ = (0, α, 0), on random
    states with pitch rate and pitch acceleration."""
    from sms_mj.engine.physics import absolute_acceleration

    rng = np.random.default_rng(3)
    n = 50
    r, v, a = (rng.normal(0, s, (n, 3)) for s in (0.5, 2.0, 30.0))
    deck = {"ax": rng.normal(0, 5, n), "az": rng.normal(0, 20, n), "pitch_rate": rng.normal(0, 1, n),
            "pitch_acc": rng.normal(0, 10, n), "pitch": np.zeros(n)}
    Om = np.stack([np.zeros(n), deck["pitch_rate"], np.zeros(n)], axis=1)
    Al = np.stack([np.zeros(n), deck["pitch_acc"], np.zeros(n)], axis=1)
    aO = np.stack([deck["ax"], np.zeros(n), deck["az"]], axis=1)
    want = aO + np.cross(Al, r) + np.cross(Om, np.cross(Om, r)) + 2 * np.cross(Om, v) + a
    assert absolute_acceleration(deck, r, v, a) == pytest.approx(want, rel=1e-12, abs=1e-12)
