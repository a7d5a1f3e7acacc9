"""Linear coil spring (section 2.5.1, eq. 2.31–2.36): U = ½ k (l − L0)², F = −k (l − L0).

Parameters: k (N/m), L0 (free length, m; default the initial node distance), optional
mass (kg, lumped on the two nodes, eq. E.24).
"""
from __future__ import annotations

import numpy as np

from ._axial import chord, law_internal, lumped_mass

DOFS = ("u", "v")
REQUIRED = {"k": "nonnegative"}
OPTIONAL = {"L0": ("positive-or-initial", None), "mass": ("nonnegative", 0.0)}


def force_law(l, p):
    """(F, dF/dl, U) for lengths l (ne,) m."""
    e = l - p["L0"]
    return -p["k"] * e, -p["k"] * np.ones_like(l), 0.5 * p["k"] * e * e


def internal(X, q, p):
    return law_internal(force_law, X, q, p)


def energy(X, q, p):
    return force_law(chord(X, q)[1], p)[2]


def mass(X, p, *, lumped=True):
    return lumped_mass(X, p["mass"])
