"""Element laws: continuity, C¹ transitions, F = −dU/dL, gas monotonicity, parameter checks."""
import math

import numpy as np
import pytest
from hypothesis import given, strategies as st

from sms_mj.elements import (bottoming_spring, bottoming_spring_energy, bottoming_spring_force, damper_force, gas_spring, gas_spring_energy, gas_spring_force, legacy_bottoming_force, linear_spring_energy, linear_spring_force)


def fd(f, x, h):
    return (f(x + h) - f(x - h)) / (2 * h)


@st.composite
def coil(draw):
    lmin = draw(st.floats(0.01, 1.0))
    span = draw(st.floats(0.05, 2.0))
    lmax = lmin + span
    l0 = lmin + draw(st.floats(0.1, 0.9)) * span
    k0 = draw(st.floats(10.0, 1e5))
    return dict(k0=k0, L0=l0, L_min=lmin, L_max=lmax, delta_min=draw(st.floats(0.05, 0.95)),
                delta_max=draw(st.floats(0.05, 0.95)), k_min=k0 * draw(st.floats(1.0, 1e3)),
                k_max=k0 * draw(st.floats(1.0, 1e3)))


@st.composite
def gas(draw):
    g = draw(st.floats(1.05, 1.67))
    s = draw(st.floats(0.02, 0.3))
    p = dict(p0=draw(st.floats(1e4, 2e6)), A0=draw(st.floats(1e-4, 1e-2)), stroke=s,
             L_pr=draw(st.floats(0.0, 0.3)), L_br=draw(st.floats(0.0, 0.1)), gamma=g,
             delta=draw(st.floats(0.001, 3 / (2 * g + 3))), k_stop=draw(st.floats(1e3, 1e7)),
             delta_stop=draw(st.floats(0.001, 0.2)))
    if draw(st.booleans()):
        p.update(k_series=draw(st.floats(1e3, 1e6)), L_series=draw(st.floats(0.05, 0.5)))
    return p


def test_linear_spring_closed_form():
    L = np.linspace(0.1, 0.5, 9)
    np.testing.assert_allclose(linear_spring_force(L, k=2000.0, L0=0.3), -2000.0 * (L - 0.3))
    np.testing.assert_allclose(linear_spring_energy(L, k=2000.0, L0=0.3), 1000.0 * (L - 0.3) ** 2)


def test_damper_closed_form():
    v = np.array([-2.0, 0.0, 0.5])
    np.testing.assert_allclose(damper_force(v, c=150.0), -150.0 * v)


@given(coil())
def test_coil_force_is_minus_energy_gradient(p):
    L = np.linspace(p["L_min"] - 0.2 * (p["L_max"] - p["L_min"]), p["L_max"] * 1.2, 301)
    h = 1e-6 * (p["L_max"] - p["L_min"])
    F = bottoming_spring_force(L, **p)
    dU = fd(lambda x: bottoming_spring_energy(x, **p), L, h)
    scale = max(p["k_min"], p["k_max"]) * (p["L_max"] - p["L_min"])
    np.testing.assert_allclose(F, -dU, atol=1e-6 * scale)


@given(coil())
def test_coil_force_and_slope_continuous_at_every_zone_boundary(p):
    lrmin = p["L_min"] + p["delta_min"] * (p["L0"] - p["L_min"])
    lrmax = p["L_max"] - p["delta_max"] * (p["L_max"] - p["L0"])
    kmax = max(p["k_min"], p["k_max"], p["k0"])
    for b in (p["L_min"], lrmin, lrmax, p["L_max"]):
        e = 1e-9 * (p["L_max"] - p["L_min"])
        fl, fr = bottoming_spring_force(b - e, **p), bottoming_spring_force(b + e, **p)
        assert abs(fl - fr) <= 4 * kmax * e + 1e-9 * kmax * p["L_max"]
        # slope from each side (tangent stiffness) agrees: C¹
        h = 1e-7 * (p["L_max"] - p["L_min"])
        sl = (bottoming_spring_force(b - h, **p) - bottoming_spring_force(b - 2 * h, **p)) / h
        sr = (bottoming_spring_force(b + 2 * h, **p) - bottoming_spring_force(b + h, **p)) / h
        assert abs(sl - sr) <= 1e-3 * kmax


@given(coil())
def test_coil_stiffness_limits(p):
    k = bottoming_spring.bottoming_spring_stiffness
    assert math.isclose(k(p["L_min"] - 1e-3, **p), p["k_min"], rel_tol=1e-12)
    assert math.isclose(k(p["L_max"] + 1e-3, **p), p["k_max"], rel_tol=1e-12)
    assert math.isclose(k(p["L0"], **p), p["k0"], rel_tol=1e-12)
    assert math.isclose(float(bottoming_spring_force(p["L0"], **p)), 0.0, abs_tol=1e-12)


def test_coil_matches_eq_2_41_power_form():
    # the thesis' coefficients (eq. 2.41) evaluated directly: an independent form of the cubic
    kmin, k0, lmin, lr = 5e4, 1e3, 0.1, 0.16
    den = (lmin - lr) ** 3
    a0 = (3 * kmin * lmin * lr ** 2 - lr ** 3 * kmin + lmin ** 3 * k0 - 3 * lmin ** 2 * lr * k0) / den
    a1 = 6 * lr * lmin * (k0 - kmin) / den
    a2 = -3 * (lmin + lr) * (k0 - kmin) / den
    a3 = 2 * (k0 - kmin) / den
    p = dict(k0=k0, L0=0.4, L_min=lmin, L_max=0.6, delta_min=0.2, delta_max=0.2, k_min=kmin, k_max=kmin)
    L = np.linspace(lmin, lr, 11)
    np.testing.assert_allclose(bottoming_spring.bottoming_spring_stiffness(L, **p),
                               a0 + a1 * L + a2 * L ** 2 + a3 * L ** 3, rtol=1e-9)


def test_legacy_doubles_beyond_281():
    p = dict(k0=1500.0, L0=275.0, L_min=1.0, L_max=281.0, factor=2.0)
    assert legacy_bottoming_force(280.0, **p) == pytest.approx(-1500.0 * 5.0)
    assert legacy_bottoming_force(282.0, **p) == pytest.approx(-3000.0 * 7.0)


@given(gas())
def test_gas_force_is_minus_energy_gradient(p):
    top = p["L_pr"] + p["L_br"] + p["stroke"] + p.get("L_series", 0.0)
    L = np.linspace(top - 0.9 * p["stroke"], top + 0.05 * p["stroke"], 211)
    h = 1e-7 * p["stroke"]
    F = gas_spring_force(L, **p)
    dU = fd(lambda x: gas_spring_energy(x, **p), L, h)
    scale = np.max(np.abs(F)) + p["p0"] * p["A0"]
    np.testing.assert_allclose(F, -dU, atol=2e-5 * scale)


@given(gas())
def test_gas_force_monotonic_in_compression(p):
    top = p["L_pr"] + p["L_br"] + p["stroke"] + p.get("L_series", 0.0)
    L = np.linspace(top - 0.95 * p["stroke"], top + 0.1 * p["stroke"], 2001)
    F = gas_spring_force(L, **p)
    assert np.all(np.diff(F) <= 1e-9 * np.max(np.abs(F)))


@given(gas())
def test_gas_transition_is_c1_and_reaches_isentropic_law(p):
    p = {k: v for k, v in p.items() if k not in ("k_series", "L_series")}
    s, d = p["stroke"], p["delta"]
    base = p["L_pr"] + p["L_br"]
    lm = base + s * (1 - d)
    f_iso = p["p0"] * p["A0"] * (1 / (1 - d)) ** p["gamma"]
    assert gas_spring_force(lm, **p) == pytest.approx(f_iso, rel=1e-12)
    mid = base + 0.5 * s * (1 - d)
    assert gas_spring_force(mid, **p) == pytest.approx(p["p0"] * p["A0"] * (2 / (1 - d)) ** p["gamma"], rel=1e-12)
    stiff = gas_spring.gas_spring_stiffness
    kref = p["gamma"] * f_iso / (s * (1 - d)) + p["k_stop"]
    for b in (lm, base + s * (1 + d)):
        # C¹: the analytic slope from both sides of the zone boundary agrees.  The slope itself
        # has a kink there (of order F/w² with w the transition width), so the two sides are
        # probed within 1e-12·w of the boundary, not 1e-12·s (a narrow transition failed that)
        e = 1e-12 * 2 * d * s
        assert abs(stiff(b - e, **p) - stiff(b + e, **p)) <= 1e-6 * kref
        # and the analytic slope is the derivative of the force (inside the zones)
        w = 2 * d * s
        for x in (b - 0.3 * w, b + 0.3 * w):
            h = 1e-4 * w
            assert -fd(lambda y: gas_spring_force(y, **p), x, h) == pytest.approx(stiff(x, **p), rel=1e-4, abs=1e-6 * kref)


def test_gas_thesis_example_initial_force_and_stop():
    # figure 2.8 parameters: p0 = 1.47e5 Pa, A0 = 0.002 m², L0 = 0.1 m, γ = 1.4, δ = 0.005
    p = dict(p0=1.47e5, A0=0.002, stroke=0.1, gamma=1.4, delta=0.005, k_stop=1e5)
    assert gas_spring_force(0.1 * (1 - 0.005), **p) == pytest.approx(294.0 * (1 / 0.995) ** 1.4)
    assert gas_spring_force(0.05, **p) == pytest.approx(294.0 * 2 ** 1.4)
    # on the extension stop the element pulls back with the stop stiffness
    assert gas_spring_force(0.2, **p) == pytest.approx(-1e5 * (0.1 - 0.5 * 0.005 * 0.1))


def test_gas_zero_volume_is_nan():
    p = dict(p0=1.47e5, A0=0.002, stroke=0.1, gamma=1.4, delta=0.005, k_stop=1e5)
    assert math.isnan(gas_spring_force(0.0, **p))


@pytest.mark.parametrize("bad, name", [
    (dict(p0=0.0), "p0"), (dict(gamma=1.0), "gamma"), (dict(delta=0.9), "delta"),
    (dict(A0=-1.0), "A0"), (dict(stroke=0.0), "stroke"), (dict(k_stop=float("nan")), "k_stop"),
])
def test_gas_validation_names_the_parameter(bad, name):
    p = dict(p0=1.47e5, A0=0.002, stroke=0.1, L_pr=0.0, L_br=0.0, gamma=1.4, delta=0.005, k_stop=1e5,
             delta_stop=0.005, k_series=0.0, L_series=0.0)
    p.update(bad)
    with pytest.raises(ValueError, match=name):
        gas_spring.validate(**p)


@pytest.mark.parametrize("bad, name", [
    (dict(delta_min=0.0), "delta_min"), (dict(delta_max=1.0), "delta_max"),
    (dict(L_min=0.7), "L_min"), (dict(k0=-1.0), "k0"),
])
def test_coil_validation_names_the_parameter(bad, name):
    p = dict(k0=1e3, L0=0.4, L_min=0.1, L_max=0.6, delta_min=0.2, delta_max=0.2, k_min=1e5, k_max=1e5)
    p.update(bad)
    with pytest.raises(ValueError, match=name):
        bottoming_spring.validate(**p)
