"""Non-linear bar (appendix B.3, eq. B.50–B.54).

Potential energy U = ½ E A L0 ε² with, by default, the Green–Lagrange axial strain of eq. B.50,
which in terms of the current length l is exactly

    ε = u_x + ½ u_x² + ½ v_x² = (l² − L0²) / (2 L0²)

(eq. B.50 needs no small-strain assumption: with the linear shape functions B.4/B.51 it *is*
the Green–Lagrange strain, invariant under rigid motion).  Option ``strain = "engineering"``
uses ε = l/L0 − 1, the strain of the analytic von Mises truss solution (eq. C.2); the two
give different equilibrium paths at large strain, which is the whole difference between
tables C.1–C.2's analytic and FEM columns.

Force along the element (positive pushes apart): GL: F = −E A ε l / L0, dF/dl = −E A (ε + l²/L0²)/L0;
engineering: F = −E A ε, dF/dl = −E A / L0.  Mass ρ A L0: consistent (E.17) or lumped (E.18).
Parameters: E (Pa), A (m²), optional rho (kg/m³), strain.
"""
from __future__ import annotations

import numpy as np

from ._axial import chord, from_force_law, initial_length, lumped_mass

DOFS = ("u", "v")
REQUIRED = {"E": "positive", "A": "positive"}
OPTIONAL = {"rho": ("nonnegative", 0.0), "strain": (("green-lagrange", "engineering"), "green-lagrange")}


def _law(X, q, p):
    L0 = initial_length(X)
    _, l = chord(X, q)
    EA = p["E"] * p["A"]
    eng = p["strain"] == "engineering"
    eps = np.where(eng, l / L0 - 1.0, (l * l - L0 * L0) / (2 * L0 * L0))
    F = np.where(eng, -EA * eps, -EA * eps * l / L0)
    dF = np.where(eng, -EA / L0, -EA * (eps + l * l / (L0 * L0)) / L0)
    return F, dF, 0.5 * EA * L0 * eps * eps


def internal(X, q, p):
    """(f (ne, 4), K (ne, 4, 4)) for X (ne, 4) m and q (ne, 4) m."""
    F, dF, _ = _law(X, q, p)
    return from_force_law(X, q, F, dF)


def energy(X, q, p):
    """Strain energy (ne,), J."""
    return _law(X, q, p)[2]


def mass(X, p, *, lumped=False):
    """Mass matrix (ne, 4, 4), kg: consistent (eq. E.17) or lumped (E.18)."""
    m = p["rho"] * p["A"] * initial_length(X)
    if lumped:
        return lumped_mass(X, m)
    base = np.array([[2, 0, 1, 0], [0, 2, 0, 1], [1, 0, 2, 0], [0, 1, 0, 2]], dtype=float) / 6.0
    return m[:, None, None] * base[None]
