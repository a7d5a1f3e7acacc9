"""Linear Euler–Bernoulli beam (appendix B.2, eq. B.46–B.49): ε_a = u_x, ε_b = v_xx in the
initial frame; constant stiffness K = Tᵀ k T with the standard axial + Hermite bending
matrix (the exact integral of eq. B.48).  Mass: consistent (E.6) or lumped.
Parameters: E (Pa), A (m²), I (m⁴), optional rho (kg/m³)."""
from __future__ import annotations

import numpy as np

from ._beam import consistent_mass, frame, lumped_beam_mass

DOFS = ("u", "v", "theta")
REQUIRED = {"E": "positive", "A": "positive", "I": "positive"}
OPTIONAL = {"rho": ("nonnegative", 0.0)}


def stiffness(X, p):
    L, T = frame(X)
    ea, ei = p["E"] * p["A"] / L, p["E"] * p["I"] / L ** 3
    k = np.zeros((len(L), 6, 6))
    for (i, j), v in {(0, 0): 1, (0, 3): -1, (3, 3): 1}.items():
        k[:, i, j] = k[:, j, i] = v * ea
    Lc = L
    bend = {(1, 1): 12, (1, 2): 6 * Lc, (1, 4): -12, (1, 5): 6 * Lc, (2, 2): 4 * Lc ** 2, (2, 4): -6 * Lc,
            (2, 5): 2 * Lc ** 2, (4, 4): 12, (4, 5): -6 * Lc, (5, 5): 4 * Lc ** 2}
    for (i, j), v in bend.items():
        k[:, i, j] = k[:, j, i] = v * ei
    return np.einsum("iaj,iab,ibk->ijk", T, k, T)


def internal(X, q, p):
    K = stiffness(X, p)
    return np.einsum("ijk,ik->ij", K, q), K


def energy(X, q, p):
    return 0.5 * np.einsum("ij,ijk,ik->i", q, stiffness(X, p), q)


def mass(X, p, *, lumped=False):
    if lumped:
        return lumped_beam_mass(X, p["rho"], p["A"])
    return consistent_mass(X, p["rho"], p["A"], p["I"])
