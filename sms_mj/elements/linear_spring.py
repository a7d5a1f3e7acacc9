"""Linear coil spring (thesis eq. 2.31–2.36).

Implemented law (F is the force the element exerts along increasing length, i.e. F > 0
pushes the end points apart; F = −dU/dL)::

    U(L) = ½ k (L − L0)²,    F(L) = −k (L − L0)

Units: L, L0 in m; k in N/m; F in N; U in J.
"""
from __future__ import annotations

from numpy.typing import ArrayLike

from sms_mj._kernels import kernel
from sms_mj.elements._common import Value, require, require_finite, vectorise

LAW_ID = 1
PARAMS = ("k", "L0")


@kernel
def force_kernel(L, Ldot, k, L0):
    return -k * (L - L0)


@kernel
def energy_kernel(L, k, L0):
    d = L - L0
    return 0.5 * k * d * d


@kernel
def stiffness_kernel(L, k, L0):
    return k


_force = vectorise(force_kernel, 2, PARAMS)
_energy = vectorise(energy_kernel, 1, PARAMS)


def validate(k: float, L0: float) -> None:
    """InputError unless k > 0 N/m and L0 > 0 m, both finite."""
    require_finite(k=k, L0=L0)
    require(k > 0, "k", k, "k > 0 N/m")
    require(L0 > 0, "L0", L0, "L0 > 0 m")


def linear_spring_force(length: ArrayLike, *, k: float, L0: float) -> Value:
    """Force along the element, N (positive pushes the ends apart). ``length``: m, any shape."""
    return _force(length, 0.0, k, L0)


def linear_spring_energy(length: ArrayLike, *, k: float, L0: float) -> Value:
    """Strain energy, J, same shape as ``length`` (m)."""
    return _energy(length, k, L0)


def max_stiffness(k: float, L0: float) -> float:
    """Largest tangent stiffness the element can reach, N/m (for the time-step rule)."""
    return k
