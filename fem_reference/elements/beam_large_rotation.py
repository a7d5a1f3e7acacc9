"""Large-rotation beam of the thesis (appendix B.5, eq. B.56–B.67), for statics.

In the initial frame, with s = L + u2 − u1 = L (1 + u_x) and t_i = tan θ_i, the vertical
shape function (eq. B.63, on ξ = x/L) is

    v(ξ) = v1 + s t1 ξ + (3(v2 − v1) − s(2t1 + t2)) ξ² + (2(v1 − v2) + s(t1 + t2)) ξ³,

so dv/dξ and d²v/dξ² both have the form g = A(ξ)(v2 − v1) + s (B1(ξ) t1 + B2(ξ) t2).
Strains (eq. B.20 and B.60):

    ε_a = u_x + ½ u_x² + ½ v_x²,     ε_b = v_xx (1 + u_x) / ((1 + u_x)² + v_x²),

with v_x = g₁/L, v_xx = g₂/L²; U = ½ E A L ∫ ε_a² + ½ E I L ∫ ε_b² (eq. B.40) by Gauss
quadrature (eq. B.66–B.67; ``gauss_points``, default 6).  The force and the analytic tangent
follow by the chain rule through z = (u_x, v_x, v_xx): ∂ε = Σ ε_z ∂z,
∂²ε = ∂zᵀ (∂²ε/∂z²) ∂z + Σ ε_z ∂²z, with the exact first and second derivatives of z
(tan' = 1 + tan², tan'' = 2 tan (1 + tan²)).  A rigid motion (rotation below 90°) gives
ε_a = ε_b = 0 exactly.  No mass matrix: its shape functions make the mass depend on the
state (appendix E.3), so, as in the thesis, the element serves static analyses only.
"""
from __future__ import annotations

import numpy as np

from ._beam import frame, gauss, local, to_global

DOFS = ("u", "v", "theta")
REQUIRED = {"E": "positive", "A": "positive", "I": "positive"}
OPTIONAL = {"gauss_points": ("count", 6)}
STATIC_ONLY = True


def _shape_coefficients(xi):
    """(A, B1, B2) for dv/dξ and for d²v/dξ², each (ng,)."""
    first = (6 * xi - 6 * xi ** 2, 1 - 4 * xi + 3 * xi ** 2, -2 * xi + 3 * xi ** 2)
    second = (6 - 12 * xi, -4 + 6 * xi, -2 + 6 * xi)
    return first, second


def _g_derivatives(q, L, coeffs):
    """g (ne, ng), ∂g (ne, ng, 6), ∂²g (ne, ng, 6, 6) for one of the two coefficient sets."""
    A, B1, B2 = (c[None, :] for c in coeffs)
    u1, v1, th1, u2, v2, th2 = q.T
    s = (L + u2 - u1)[:, None]
    t1, t2 = np.tan(th1)[:, None], np.tan(th2)[:, None]
    d1, d2 = 1 + t1 ** 2, 1 + t2 ** 2
    bt = B1 * t1 + B2 * t2
    g = A * (v2 - v1)[:, None] + s * bt
    ne, ng = g.shape
    dg = np.zeros((ne, ng, 6))
    dg[..., 0], dg[..., 3] = -bt, bt
    dg[..., 1], dg[..., 4] = -A, A
    dg[..., 2], dg[..., 5] = s * B1 * d1, s * B2 * d2
    hg = np.zeros((ne, ng, 6, 6))
    for i, sign in ((0, -1.0), (3, 1.0)):
        hg[..., i, 2] = hg[..., 2, i] = sign * B1 * d1
        hg[..., i, 5] = hg[..., 5, i] = sign * B2 * d2
    hg[..., 2, 2] = s * B1 * 2 * t1 * d1
    hg[..., 5, 5] = s * B2 * 2 * t2 * d2
    return g, dg, hg


def _strain_derivatives(X, Q, p):
    L, T = frame(X)
    q = local(T, Q)
    ng = int(np.max(p["gauss_points"]))
    xi, w = gauss(ng)
    first, second = _shape_coefficients(xi)
    g1, dg1, hg1 = _g_derivatives(q, L, first)
    g2, dg2, hg2 = _g_derivatives(q, L, second)
    ne = len(L)
    ux = ((q[:, 3] - q[:, 0]) / L)[:, None] * np.ones((1, ng))
    dux = np.zeros((ne, ng, 6))
    dux[..., 0], dux[..., 3] = (-1 / L)[:, None], (1 / L)[:, None]
    vx, dvx, hvx = g1 / L[:, None], dg1 / L[:, None, None], hg1 / L[:, None, None, None]
    vxx, dvxx, hvxx = g2 / L[:, None] ** 2, dg2 / L[:, None, None] ** 2, hg2 / L[:, None, None, None] ** 2
    dz = np.stack([dux, dvx, dvxx], axis=2)  # (ne, ng, 3, 6)
    a, b, c = 1 + ux, vx, vxx
    D = a * a + b * b
    ea = ux + 0.5 * ux ** 2 + 0.5 * vx ** 2
    eb = c * a / D
    # first and second derivatives of the strains in z = (u_x, v_x, v_xx)
    dea_z = np.stack([a, b, np.zeros_like(a)], axis=-1)
    deb_z = np.stack([c * (b * b - a * a) / D ** 2, -2 * a * b * c / D ** 2, a / D], axis=-1)
    hea_z = np.zeros(a.shape + (3, 3))
    hea_z[..., 0, 0] = hea_z[..., 1, 1] = 1.0
    heb_z = np.zeros(a.shape + (3, 3))
    heb_z[..., 0, 0] = c * (2 * a ** 3 - 6 * a * b * b) / D ** 3
    heb_z[..., 0, 1] = heb_z[..., 1, 0] = c * (6 * a * a * b - 2 * b ** 3) / D ** 3
    heb_z[..., 0, 2] = heb_z[..., 2, 0] = (b * b - a * a) / D ** 2
    heb_z[..., 1, 1] = -2 * a * c * (a * a - 3 * b * b) / D ** 3
    heb_z[..., 1, 2] = heb_z[..., 2, 1] = -2 * a * b / D ** 2
    hz_v = (hvx, hvxx)  # ∂²u_x = 0
    dea = np.einsum("egk,egkj->egj", dea_z, dz)
    deb = np.einsum("egk,egkj->egj", deb_z, dz)
    hea = np.einsum("egki,egkl,eglj->egij", dz, hea_z, dz) + dea_z[..., 1, None, None] * hz_v[0] \
        + dea_z[..., 2, None, None] * hz_v[1]
    heb = np.einsum("egki,egkl,eglj->egij", dz, heb_z, dz) + deb_z[..., 1, None, None] * hz_v[0] \
        + deb_z[..., 2, None, None] * hz_v[1]
    return L, T, w, ea, eb, dea, deb, hea, heb


def internal(X, Q, p):
    L, T, w, ea, eb, dea, deb, hea, heb = _strain_derivatives(X, Q, p)
    EAL, EIL = (p["E"] * p["A"] * L)[:, None], (p["E"] * p["I"] * L)[:, None]
    f = EAL * np.einsum("g,eg,egj->ej", w, ea, dea) + EIL * np.einsum("g,eg,egj->ej", w, eb, deb)
    K = EAL[:, :, None] * (np.einsum("g,egi,egj->eij", w, dea, dea) + np.einsum("g,eg,egij->eij", w, ea, hea)) \
        + EIL[:, :, None] * (np.einsum("g,egi,egj->eij", w, deb, deb) + np.einsum("g,eg,egij->eij", w, eb, heb))
    return to_global(T, f, K)


def energy(X, Q, p):
    L, T, w, ea, eb, *_ = _strain_derivatives(X, Q, p)
    return 0.5 * p["E"] * p["A"] * L * (ea ** 2 @ w) + 0.5 * p["E"] * p["I"] * L * (eb ** 2 @ w)
