"""Linear bar (appendix B.4, eq. B.55): ε = u_x in the element's initial frame.

f = K0 q with the constant stiffness K0 = (E A / L0) [[c, −c], [−c, c]], c = n0 n0ᵀ, n0 the
initial unit vector (the local axial stiffness rotated to global axes, eq. B.44).  Valid for
small rotations only: a rigid rotation produces spurious force (second order in the angle).
Mass as the non-linear bar.
"""
from __future__ import annotations

import numpy as np

from ._axial import initial_length
from . import bar

DOFS = ("u", "v")
REQUIRED = {"E": "positive", "A": "positive"}
OPTIONAL = {"rho": ("nonnegative", 0.0)}


def stiffness(X, p):
    """Constant stiffness (ne, 4, 4), N/m."""
    L0 = initial_length(X)
    n = np.stack([X[:, 2] - X[:, 0], X[:, 3] - X[:, 1]], axis=1) / L0[:, None]
    c = n[:, :, None] * n[:, None, :] * (p["E"] * p["A"] / L0)[:, None, None]
    return np.concatenate([np.concatenate([c, -c], axis=2), np.concatenate([-c, c], axis=2)], axis=1)


def internal(X, q, p):
    K = stiffness(X, p)
    return np.einsum("ijk,ik->ij", K, q), K


def energy(X, q, p):
    K = stiffness(X, p)
    return 0.5 * np.einsum("ij,ijk,ik->i", q, K, q)


def mass(X, p, *, lumped=False):
    """Same mass matrices as the non-linear bar (eq. E.17–E.18)."""
    return bar.mass(X, p, lumped=lumped)
