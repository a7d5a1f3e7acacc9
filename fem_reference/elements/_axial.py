"""Two-node axial kinematics shared by bars, springs, gas springs and dampers.

Element dofs q = (u1, v1, u2, v2) (m), initial node coordinates X = (x1, y1, x2, y2) (m).
Current chord d = (X2 + u2) − (X1 + u1), length l = |d|, unit vector n = d/l::

    ∂l/∂q = (−n, n)                                  (4,)
    ∂²l/∂q² = (1/l) [[P, −P], [−P, P]],  P = I − n nᵀ  (4, 4)

A law given as a force along the element F(l) (N, positive pushes the ends apart, so that
F = −dU/dl) gives the internal force f = dU/dq = −F ∂l/∂q and the tangent
K = −(dF/dl) ∂l ∂lᵀ − F ∂²l.  Arrays carry a leading element axis (ne,).
"""
from __future__ import annotations

import numpy as np


def chord(X, q):
    """(d (ne, 2), l (ne,)) for X (ne, 4) and q (ne, 4)."""
    d = X[:, 2:4] + q[:, 2:4] - X[:, 0:2] - q[:, 0:2]
    return d, np.sqrt(np.einsum("ij,ij->i", d, d))


def initial_length(X):
    """Initial lengths (ne,), m."""
    return np.hypot(X[:, 2] - X[:, 0], X[:, 3] - X[:, 1])


def length_derivatives(X, q):
    """(l (ne,), ∂l/∂q (ne, 4), ∂²l/∂q² (ne, 4, 4))."""
    d, l = chord(X, q)
    n = d / l[:, None]
    g = np.concatenate([-n, n], axis=1)
    P = (np.eye(2)[None] - n[:, :, None] * n[:, None, :]) / l[:, None, None]
    H = np.concatenate([np.concatenate([P, -P], axis=2), np.concatenate([-P, P], axis=2)], axis=1)
    return l, g, H


def length_rate(X, q, qd):
    """(l̇ (ne,), ∂l̇/∂q (ne, 4)): l̇ = n·(v2 − v1), its derivative with respect to q."""
    l, g, H = length_derivatives(X, q)
    ld = np.einsum("ij,ij->i", g, qd)
    return ld, np.einsum("ijk,ik->ij", H, qd), l, g


def from_force_law(X, q, F, dF):
    """Internal force (ne, 4) and tangent (ne, 4, 4) from F(l) (ne,) and dF/dl (ne,)."""
    _, g, H = length_derivatives(X, q)
    f = -F[:, None] * g
    K = -dF[:, None, None] * g[:, :, None] * g[:, None, :] - F[:, None, None] * H
    return f, K


def law_internal(force_law, X, q, p):
    """(f, K) of an element whose law is ``force_law(l, p) → (F, dF/dl, ...)``."""
    _, l = chord(X, q)
    F, dF = force_law(l, p)[:2]
    return from_force_law(X, q, F, dF)


def lumped_mass(X, total_mass):
    """Lumped mass (E.18/E.24): total_mass (ne,) kg split over the two nodes → (ne, 4, 4)."""
    return (0.5 * total_mass)[:, None, None] * np.eye(4)[None]
