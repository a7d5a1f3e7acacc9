"""Legacy bottoming of prior research (thesis section 2.4.1 and appendix F.4).

The stiffness is multiplied by a factor beyond the extreme lengths and the force is the
secant law used in eq. F.31 (F = −k ΔL with the current k)::

    k_eff(L) = f·k0  if L > L_max or L < L_min,  else k0
    F(L)     = −k_eff(L) (L − L0)           (positive pushes the ends apart)

With f = 2 and L_max = 281 this is the F.4 validation spring.  The force jumps by
(f − 1)·k0·(L_max − L0) when L crosses L_max: that is the "large jump in the accelerations"
the thesis reports, and it is why this law is kept only for reproducing prior work.  Within
each zone F = −dU/dL with U = ½ k_eff (L − L0)²; across a threshold the energy jumps, so the
law is not conservative.  Units: m, N/m, N.
"""
from __future__ import annotations

from numpy.typing import ArrayLike

from sms_mj._kernels import kernel
from sms_mj.elements._common import Value, require, require_finite, vectorise

LAW_ID = 3
PARAMS = ("k0", "L0", "L_min", "L_max", "factor")


@kernel
def stiffness_kernel(L, k0, L0, Lmin, Lmax, factor):
    if L > Lmax or L < Lmin:
        return factor * k0
    return k0


@kernel
def force_kernel(L, Ldot, k0, L0, Lmin, Lmax, factor):
    return -stiffness_kernel(L, k0, L0, Lmin, Lmax, factor) * (L - L0)


@kernel
def energy_kernel(L, k0, L0, Lmin, Lmax, factor):
    d = L - L0
    return 0.5 * stiffness_kernel(L, k0, L0, Lmin, Lmax, factor) * d * d


@kernel
def zone_kernel(L, k0, L0, Lmin, Lmax, factor):
    if L < Lmin:
        return -2.0
    if L > Lmax:
        return 2.0
    return 0.0


_force = vectorise(force_kernel, 2, PARAMS)
_energy = vectorise(energy_kernel, 1, PARAMS)
_zone = vectorise(zone_kernel, 1, PARAMS)


def validate(k0: float, L0: float, L_min: float, L_max: float, factor: float) -> None:
    """InputError unless k0 > 0, 0 < L_min < L0 < L_max and factor ≥ 1, all finite."""
    require_finite(k0=k0, L0=L0, L_min=L_min, L_max=L_max, factor=factor)
    require(k0 > 0, "k0", k0, "k0 > 0 N/m")
    require(L_min > 0, "L_min", L_min, "L_min > 0 m")
    require(L_min < L_max, "L_min", L_min, f"L_min < L_max = {L_max}")
    require(L_min < L0 < L_max, "L0", L0, f"L_min < L0 < L_max, i.e. ({L_min}, {L_max}) m")
    require(factor >= 1, "factor", factor, "factor >= 1")


def legacy_bottoming_force(length: ArrayLike, *, k0: float, L0: float, L_min: float, L_max: float,
                           factor: float) -> Value:
    """Force, N (positive pushes the ends apart), ``length`` in m of any shape."""
    return _force(length, 0.0, k0, L0, L_min, L_max, factor)


def legacy_bottoming_energy(length: ArrayLike, *, k0: float, L0: float, L_min: float, L_max: float,
                            factor: float) -> Value:
    """Zone-wise energy ½ k_eff (L − L0)², J (discontinuous at the thresholds)."""
    return _energy(length, k0, L0, L_min, L_max, factor)


def legacy_zone(length: ArrayLike, *, k0: float, L0: float, L_min: float, L_max: float, factor: float) -> Value:
    """Zone code: 0 between the thresholds, −2 below L_min, 2 above L_max."""
    return _zone(length, k0, L0, L_min, L_max, factor)


def force_jump(k0: float, L0: float, L_min: float, L_max: float, factor: float) -> tuple[float, float]:
    """(largest force jump N, its distance from L0 m): the discontinuity the step must resolve."""
    up = (factor - 1) * k0 * (L_max - L0)
    down = (factor - 1) * k0 * (L0 - L_min)
    return (up, L_max - L0) if up >= down else (down, L0 - L_min)


def max_stiffness(k0: float, L0: float, L_min: float, L_max: float, factor: float) -> float:
    """Largest stiffness, factor·k0, N/m (for the time-step rule)."""
    return factor * k0
