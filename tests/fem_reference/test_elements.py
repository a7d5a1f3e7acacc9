"""Element properties (hypothesis): the tangent is the finite-difference Jacobian of the
internal force, the force is the gradient of the energy, rigid motions produce no force
(for the elements that are exact under rigid motion), and the small-angle beams' known
limit is of the order the derivation predicts."""
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fem_reference.elements import (bar, bar_linear, beam, beam_corotational, beam_large_rotation, beam_linear,
                                    bottoming_spring, damper, damper_linear, gas_spring, legacy_spring, spring)

finite = st.floats(-1.0, 1.0)


def geometry(seed):
    rng = np.random.default_rng(seed)
    X1 = rng.uniform(-1, 1, (3, 2))
    ang = rng.uniform(0, 2 * np.pi, 3)
    L = rng.uniform(0.5, 1.5, 3)
    X2 = X1 + np.stack([L * np.cos(ang), L * np.sin(ang)], 1)
    return np.concatenate([X1, X2], 1), L, rng


def full(v, n=3):
    return np.full(n, float(v))


def params(kind, L, rng):
    if kind is bar:
        return {"E": full(1e3), "A": full(1.0), "rho": full(0.0),
                "strain": np.array(["green-lagrange", "engineering", "green-lagrange"])}
    if kind in (bar_linear,):
        return {"E": full(1e3), "A": full(1.0), "rho": full(0.0)}
    if kind in (beam, beam_linear, beam_corotational):
        return {"E": full(1e3), "A": full(1.0), "I": full(0.05), "rho": full(0.0)}
    if kind is beam_large_rotation:
        return {"E": full(1e3), "A": full(1.0), "I": full(0.05), "gauss_points": full(6)}
    if kind is spring:
        return {"k": full(300.0), "L0": L * rng.uniform(0.8, 1.2, 3), "mass": full(0.0)}
    if kind is bottoming_spring:
        return {"k0": full(100.0), "L0": L, "L_min": L - 0.05, "L_max": L + 0.04, "delta_min": full(0.4),
                "delta_max": full(0.6), "k_min": full(2000.0), "k_max": full(1500.0), "mass": full(0.0)}
    if kind is legacy_spring:
        return {"k0": full(100.0), "L0": L, "L_min": L - 0.5, "L_max": L + 0.5, "factor": full(2.0),
                "mass": full(0.0)}
    if kind is gas_spring:
        return {"p0": full(1e5), "A0": full(1e-3), "stroke": 0.5 * L, "gamma": full(1.4), "delta": full(0.2),
                "k_stop": full(1e5), "L_pr": 0.3 * L, "L_br": 0.2 * L, "delta_stop": full(0.05),
                "k_series": np.array([0.0, 2e4, 5e3]), "L_series": np.array([0.0, 0.1, 0.05]), "mass": full(0.0)}
    raise AssertionError(kind)


STIFF = [bar, bar_linear, beam, beam_linear, beam_large_rotation, beam_corotational, spring, bottoming_spring,
         legacy_spring, gas_spring]
NDOF = {m: (4 if len(m.DOFS) == 2 else 6) for m in STIFF + [damper, damper_linear]}


def fd_jacobian(fun, q, h=1e-6):
    cols = []
    for j in range(q.shape[1]):
        dq = np.zeros_like(q)
        dq[:, j] = h
        cols.append((fun(q + dq) - fun(q - dq)) / (2 * h))
    return np.stack(cols, axis=-1)


@pytest.mark.parametrize("kind", STIFF, ids=lambda m: m.__name__.split(".")[-1])
@given(seed=st.integers(0, 10 ** 6), scale=st.floats(0.001, 0.08))
def test_tangent_and_force_are_derivatives(kind, seed, scale):
    X, L, rng = geometry(seed)
    p = params(kind, L, rng)
    q = rng.normal(0, scale, (3, NDOF[kind]))
    if kind is gas_spring:
        q *= 0.3  # stay clear of zero gas volume
    f, K = kind.internal(X, q, p)
    Kfd = fd_jacobian(lambda x: kind.internal(X, x, p)[0], q)
    # a law with a jump (legacy) is only differentiable away from it
    if kind is legacy_spring:
        from fem_reference.elements._axial import chord
        l = chord(X, q)[1]
        assert np.all((np.abs(l - p["L_max"]) > 1e-4) & (np.abs(l - p["L_min"]) > 1e-4))
    np.testing.assert_allclose(K, Kfd, rtol=1e-5, atol=1e-6 * max(1.0, np.abs(K).max()))
    g = fd_jacobian(lambda x: kind.energy(X, x, p)[:, None], q)[:, 0, :]
    np.testing.assert_allclose(f, g, rtol=1e-5, atol=1e-7 * max(1.0, np.abs(f).max()))


@pytest.mark.parametrize("kind", [damper, damper_linear], ids=["damper", "damper_linear"])
@given(seed=st.integers(0, 10 ** 6))
def test_damper_jacobians(kind, seed):
    X, L, rng = geometry(seed)
    p = {"c": full(50.0), "mass": full(0.0)}
    q, qd = rng.normal(0, 0.05, (3, 4)), rng.normal(0, 1.0, (3, 4))
    f, Dq, Dv = kind.damping(X, q, qd, p)
    np.testing.assert_allclose(Dq, fd_jacobian(lambda x: kind.damping(X, x, qd, p)[0], q), rtol=1e-5, atol=1e-6)
    np.testing.assert_allclose(Dv, fd_jacobian(lambda x: kind.damping(X, q, x, p)[0], qd), rtol=1e-5, atol=1e-6)
    # dissipation: f·q̇ = c l̇² ≥ 0 for the non-linear damper (eq. D.1–D.4)
    assert np.all(np.einsum("ij,ij->i", f, qd) >= -1e-12)


def rigid(X, phi, shift, ndof):
    c, s = math.cos(phi), math.sin(phi)
    R = np.array([[c, -s], [s, c]])
    out = []
    for k in (0, 2):
        x = X[:, k:k + 2]
        u = x @ R.T + shift - x
        out.append(u)
        if ndof == 6:
            out.append(np.full((len(X), 1), phi))
    return np.concatenate(out, axis=1)


EXACT = [bar, spring, bottoming_spring, legacy_spring, gas_spring, beam_corotational, beam_large_rotation]


@pytest.mark.parametrize("kind", EXACT, ids=lambda m: m.__name__.split(".")[-1])
@given(seed=st.integers(0, 10 ** 6), phi=st.floats(-3.1, 3.1), dx=finite, dy=finite)
def test_rigid_motion_gives_no_force(kind, seed, phi, dx, dy):
    if kind is beam_large_rotation:
        phi = max(-1.4, min(1.4, phi))  # tan θ parametrisation: below 90°
    X, L, rng = geometry(seed)
    p = params(kind, L, rng)
    q0 = np.zeros((3, NDOF[kind]))
    q = rigid(X, phi, np.array([dx, dy]), NDOF[kind])
    f0 = kind.internal(X, q0, p)[0]
    f = kind.internal(X, q, p)[0]
    scale = max(1.0, np.abs(f0).max(), np.abs(kind.internal(X, q0 + 0.01, p)[0]).max())
    # preloaded elements (spring L0 ≠ initial length) keep their force, rotated with the element
    c, s = math.cos(phi), math.sin(phi)
    R = np.array([[c, -s], [s, c]])
    rot = np.concatenate([f0[:, k:k + 2] @ R.T if (NDOF[kind] == 4 or k % 3 != 2) else f0[:, k:k + 1]
                          for k in ((0, 2) if NDOF[kind] == 4 else (0, 2, 3, 5))], axis=1) \
        if NDOF[kind] == 4 else None
    if rot is not None:
        np.testing.assert_allclose(f, rot, atol=1e-9 * scale)
    else:
        assert np.abs(f).max() <= 1e-9 * scale


@pytest.mark.parametrize("kind", [beam, beam_linear, bar_linear], ids=["beam", "beam_linear", "bar_linear"])
def test_small_angle_elements_limit(kind):
    """Translations give no force; a rigid rotation φ gives force O(φ³) for the thesis'
    non-linear beam (the curvature error φ − sin φ) and O(φ²) for the linear elements."""
    X, L, rng = geometry(7)
    p = params(kind, L, rng)
    n = NDOF[kind]
    t = rigid(X, 0.0, np.array([0.3, -0.2]), n)
    assert np.abs(kind.internal(X, t, p)[0]).max() < 1e-9
    f1 = np.abs(kind.internal(X, rigid(X, 0.01, np.zeros(2), n), p)[0]).max()
    f2 = np.abs(kind.internal(X, rigid(X, 0.02, np.zeros(2), n), p)[0]).max()
    order = math.log2(f2 / f1)
    assert order == pytest.approx(3.0 if kind is beam else 2.0, abs=0.1)
