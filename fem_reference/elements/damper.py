"""Non-linear viscous damper (appendix D.1.1, eq. D.1–D.6).

Rayleigh dissipation R = ½ c l̇² with the exact length l (eq. D.2–D.3); the damping force on
the element dofs is f = ∂R/∂q̇ = c l̇ ∂l/∂q (it enters like the internal force:
M q̈ + f_int + f_d = P + G).  Jacobians ∂f/∂q̇ = c ∂l ∂lᵀ and ∂f/∂q = c (∂l ⊗ ∂l̇/∂q + l̇ ∂²l).
Parameters: c (N·s/m), optional mass.
"""
from __future__ import annotations

from ._axial import length_rate, length_derivatives, lumped_mass

DOFS = ("u", "v")
REQUIRED = {"c": "nonnegative"}
OPTIONAL = {"mass": ("nonnegative", 0.0)}


def damping(X, q, qd, p):
    """(f (ne, 4), ∂f/∂q (ne, 4, 4), ∂f/∂q̇ (ne, 4, 4)) for q, q̇ (ne, 4)."""
    ld, dld, _, g = length_rate(X, q, qd)
    _, _, H = length_derivatives(X, q)
    c = p["c"][:, None, None]
    f = (p["c"] * ld)[:, None] * g
    dq = c * (g[:, :, None] * dld[:, None, :] + ld[:, None, None] * H)
    dqd = c * g[:, :, None] * g[:, None, :]
    return f, dq, dqd


def mass(X, p, *, lumped=True):
    return lumped_mass(X, p["mass"])
