"""Point mass (appendix E.4, eq. E.22–E.23), with an optional rotary inertia J (kg·m²) on
the node's rotation: M = diag(m, m, J)."""
from __future__ import annotations

import numpy as np

DOFS = ("u", "v", "theta")
REQUIRED = {"m": "nonnegative"}
OPTIONAL = {"J": ("nonnegative", 0.0)}


def mass(p):
    """(n, 3, 3) mass blocks for n point masses."""
    out = np.zeros((len(p["m"]), 3, 3))
    out[:, 0, 0] = out[:, 1, 1] = p["m"]
    out[:, 2, 2] = p["J"]
    return out
