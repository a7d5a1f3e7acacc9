"""Viscous damper along the element (thesis eq. D.1–D.4).

Rayleigh dissipation R = ½ c L̇²; the generalised force is −∂R/∂q̇ = −c L̇ ∂L/∂q, so the force
along the element is::

    F(L̇) = −c L̇        (positive pushes the ends apart)

The thesis' "linear damper" (eq. D.7–D.12) is the small-rotation limit of the same law; in
MuJoCo the tendon Jacobian carries the exact geometry, so only the non-linear form is needed.
Units: L̇ in m/s; c in N·s/m; F in N.
"""
from __future__ import annotations

from numpy.typing import ArrayLike

from sms_mj._kernels import kernel
from sms_mj.elements._common import Value, require, require_finite, vectorise

LAW_ID = 4
PARAMS = ("c",)


@kernel
def force_kernel(L, Ldot, c):
    return -c * Ldot


_force = vectorise(force_kernel, 2, PARAMS)


def validate(c: float) -> None:
    """InputError unless c > 0 N·s/m and finite."""
    require_finite(c=c)
    require(c > 0, "c", c, "c > 0 N·s/m")


def damper_force(length_rate: ArrayLike, *, c: float) -> Value:
    """Damper force, N (positive pushes the ends apart). ``length_rate``: m/s, any shape."""
    return _force(0.0, length_rate, c)
