"""Shared beam kinematics: initial frame, Hermite shape functions, Gauss rules, mass.

Element dofs (global) Q = (U1, V1, Θ1, U2, V2, Θ2); local q = T Q with the initial angle α
of the element (eq. B.44, E.11): u = cos α U + sin α V, v = −sin α U + cos α V, θ = Θ.
Shape functions on ξ = x/L ∈ [0, 1] (eq. B.4, B.35): u linear, v cubic Hermite
v = N1 v1 + L N2 θ1 + N3 v2 + L N4 θ2.
"""
from __future__ import annotations

import numpy as np


def frame(X):
    """(L (ne,), T (ne, 6, 6)) for initial coordinates X (ne, 4) = (x1, y1, x2, y2)."""
    dx, dy = X[:, 2] - X[:, 0], X[:, 3] - X[:, 1]
    L = np.hypot(dx, dy)
    c, s = dx / L, dy / L
    T = np.zeros((len(L), 6, 6))
    for k in (0, 3):
        T[:, k, k] = c
        T[:, k, k + 1] = s
        T[:, k + 1, k] = -s
        T[:, k + 1, k + 1] = c
        T[:, k + 2, k + 2] = 1.0
    return L, T


def gauss(n):
    """Gauss–Legendre points and weights on [0, 1] (eq. B.66–B.67)."""
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (1 + x), 0.5 * w


def hermite(xi, L):
    """Rows of dv/dx and d²v/dx² with respect to q (ne, ng, 6) for ξ (ng,) and L (ne,).

    Index order of q: (u1, v1, θ1, u2, v2, θ2).
    """
    xi = np.asarray(xi)[None, :]
    L = np.asarray(L)[:, None]
    z = np.zeros(np.broadcast(xi, L).shape)
    d1 = np.stack([z, (-6 * xi + 6 * xi ** 2) / L, 1 - 4 * xi + 3 * xi ** 2 + z,
                   z, (6 * xi - 6 * xi ** 2) / L, -2 * xi + 3 * xi ** 2 + z], axis=-1)
    d2 = np.stack([z, (-6 + 12 * xi) / L ** 2, (-4 + 6 * xi) / L,
                   z, (6 - 12 * xi) / L ** 2, (-2 + 6 * xi) / L], axis=-1)
    return d1, d2


def to_global(T, f_loc, K_loc):
    """Global force (ne, 6) and tangent (ne, 6, 6) from local ones (eq. B.44)."""
    f = np.einsum("ikj,ik->ij", T, f_loc)
    K = np.einsum("iaj,iab,ibk->ijk", T, K_loc, T)
    return f, K


def local(T, Q):
    """Local dofs (ne, 6) from global Q (ne, 6)."""
    return np.einsum("ijk,ik->ij", T, Q)


def consistent_mass(X, rho, A, I):
    """Consistent mass (ne, 6, 6) from T = ½ρA∫(u̇² + v̇²) + ½ρI∫θ̇² (eq. E.6), integrated
    exactly by 4-point Gauss, then rotated (E.10).  (The matrix printed as eq. E.9 has typos
    in its θθ entries; this one is derived from the same energy.)"""
    L, T = frame(X)
    xi, w = gauss(4)
    ne, ng = len(L), len(xi)
    Nu = np.zeros((ne, ng, 6))
    Nu[:, :, 0], Nu[:, :, 3] = 1 - xi, xi
    Nv = np.zeros((ne, ng, 6))
    Nv[:, :, 1] = 1 - 3 * xi ** 2 + 2 * xi ** 3
    Nv[:, :, 2] = L[:, None] * (xi - 2 * xi ** 2 + xi ** 3)
    Nv[:, :, 4] = 3 * xi ** 2 - 2 * xi ** 3
    Nv[:, :, 5] = L[:, None] * (-xi ** 2 + xi ** 3)
    Nt = hermite(xi, L)[0]
    trans = np.einsum("g,egi,egj->eij", w, Nu, Nu) + np.einsum("g,egi,egj->eij", w, Nv, Nv)
    rot = np.einsum("g,egi,egj->eij", w, Nt, Nt)
    m = (rho * A * L)[:, None, None] * trans + (rho * I * L)[:, None, None] * rot
    return np.einsum("iaj,iab,ibk->ijk", T, m, T)


def lumped_beam_mass(X, rho, A):
    """Lumped: ρAL/2 on each node's translations, ρAL³/24 (half the element as a rod about its
    end) on each rotation."""
    L, _ = frame(X)
    m = rho * A * L
    out = np.zeros((len(L), 6, 6))
    for k in (0, 1, 3, 4):
        out[:, k, k] = m / 2
    out[:, 2, 2] = out[:, 5, 5] = m * L ** 2 / 24
    return out
