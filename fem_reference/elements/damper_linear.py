"""Linear damper (appendix D.1.2, eq. D.7–D.12): f = C q̇ with the constant
C = c [[m, −m], [−m, m]], m = n0 n0ᵀ (initial direction, eq. D.10–D.11).  Parameters: c, mass."""
from __future__ import annotations

import numpy as np

from ._axial import initial_length, lumped_mass
from .bar_linear import stiffness

DOFS = ("u", "v")
REQUIRED = {"c": "nonnegative"}
OPTIONAL = {"mass": ("nonnegative", 0.0)}


def damping(X, q, qd, p):
    # the linear bar's matrix with E·A replaced by c·L0 is exactly c n0 n0ᵀ blocks
    C = stiffness(X, {"E": p["c"] * initial_length(X), "A": np.ones_like(p["c"])})
    return np.einsum("ijk,ik->ij", C, qd), np.zeros_like(C), C


def mass(X, p, *, lumped=True):
    return lumped_mass(X, p["mass"])
