"""Non-linear Euler–Bernoulli beam of the thesis (appendix B.1, eq. B.36–B.45).

In the element's initial frame, with the shape functions B.4 / B.35:

    ε_a(ξ) = u_x + ½ u_x² + ½ v_x(ξ)²        (eq. B.20)
    ε_b(ξ) = v_xx(ξ)                          (eq. B.31, small-angle curvature)
    U = ½ E A L ∫₀¹ ε_a² dξ + ½ E I L ∫₀¹ ε_b² dξ     (eq. B.40)

ε_a² is a polynomial of degree 8 in ξ, so 5-point Gauss integrates it exactly (the thesis
integrates the same polynomials in closed form, eq. B.42).  Force and analytic tangent:

    f = E A L Σ w ε_a ∂ε_a + E I L Σ w ε_b ∂ε_b
    K = E A L Σ w (∂ε_a ∂ε_aᵀ + ε_a (a aᵀ + b bᵀ)) + E I L Σ w c cᵀ

with ∂ε_a = (1 + u_x) a + v_x b, a = ∂u_x/∂q, b = ∂v_x/∂q, c = ∂v_xx/∂q (constant rows of
the shape functions), then rotated to global axes (eq. B.44).  The small-angle curvature
makes the element exact only for small rotations (a rigid rotation φ costs energy of order
φ⁶): that is the limit the thesis found in C.2.2–C.2.3.  Mass as the linear beam.
"""
from __future__ import annotations

import numpy as np

from ._beam import frame, gauss, hermite, local, to_global
from . import beam_linear

DOFS = ("u", "v", "theta")
REQUIRED = {"E": "positive", "A": "positive", "I": "positive"}
OPTIONAL = {"rho": ("nonnegative", 0.0)}
N_GAUSS = 5


def _strains(X, Q):
    L, T = frame(X)
    q = local(T, Q)
    xi, w = gauss(N_GAUSS)
    b, c = hermite(xi, L)  # (ne, ng, 6)
    a = np.zeros((len(L), 6))
    a[:, 0], a[:, 3] = -1 / L, 1 / L
    ux = np.einsum("ij,ij->i", a, q)
    vx = np.einsum("igj,ij->ig", b, q)
    vxx = np.einsum("igj,ij->ig", c, q)
    ea = ux[:, None] + 0.5 * ux[:, None] ** 2 + 0.5 * vx ** 2
    return L, T, w, a, b, c, ux, vx, vxx, ea


def internal(X, Q, p):
    L, T, w, a, b, c, ux, vx, vxx, ea = _strains(X, Q)
    dea = (1 + ux)[:, None, None] * a[:, None, :] + vx[:, :, None] * b
    EAL, EIL = p["E"] * p["A"] * L, p["E"] * p["I"] * L
    f = EAL[:, None] * np.einsum("g,ig,igj->ij", w, ea, dea) + EIL[:, None] * np.einsum("g,ig,igj->ij", w, vxx, c)
    aa = a[:, :, None] * a[:, None, :]
    K = EAL[:, None, None] * (np.einsum("g,igj,igk->ijk", w, dea, dea)
                              + np.einsum("g,ig,ijk->ijk", w, ea, aa)
                              + np.einsum("g,ig,igj,igk->ijk", w, ea, b, b))
    K += EIL[:, None, None] * np.einsum("g,igj,igk->ijk", w, c, c)
    return to_global(T, f, K)


def energy(X, Q, p):
    L, T, w, a, b, c, ux, vx, vxx, ea = _strains(X, Q)
    return 0.5 * p["E"] * p["A"] * L * (ea ** 2 @ w) + 0.5 * p["E"] * p["I"] * L * (vxx ** 2 @ w)


def mass(X, p, *, lumped=False):
    """Same consistent / lumped mass as the linear beam (eq. E.6–E.11)."""
    return beam_linear.mass(X, p, lumped=lumped)
