"""Legacy bottoming of prior research (section 2.4.1, appendix F.4, eq. F.31).

k_eff = f·k0 beyond L_max or below L_min, else k0; F = −k_eff (l − L0) (the secant law of
eq. F.31).  The force jumps where l crosses L_min or L_max, so the law is not conservative;
it is kept to reproduce the F.4 validation run.  Parameters: k0, L0, L_min, L_max, factor.
"""
from __future__ import annotations

import numpy as np

from ._axial import chord, law_internal, lumped_mass

DOFS = ("u", "v")
REQUIRED = {"k0": "positive", "L0": "positive", "L_min": "positive", "L_max": "positive", "factor": "positive"}
OPTIONAL = {"mass": ("nonnegative", 0.0)}


def check(p, where):
    if not (p["L_min"] < p["L0"] < p["L_max"]):
        return f"{where}: needs L_min < L0 < L_max (got {p['L_min']}, {p['L0']}, {p['L_max']})"
    return None


def force_law(l, p):
    keff = np.where((l > p["L_max"]) | (l < p["L_min"]), p["factor"] * p["k0"], p["k0"])
    e = l - p["L0"]
    return -keff * e, -keff, 0.5 * keff * e * e


def internal(X, q, p):
    return law_internal(force_law, X, q, p)


def energy(X, q, p):
    return force_law(chord(X, q)[1], p)[2]


def mass(X, p, *, lumped=True):
    return lumped_mass(X, p["mass"])
