"""Coil spring with cubic bottoming transitions at both ends (thesis eq. 2.37–2.43).

Tangent stiffness (eq. 2.37–2.42), S(x) = 3x² − 2x³::

    L_Rmin = L_min + δ_min (L0 − L_min)        L_Rmax = L_max − δ_max (L_max − L0)
    k(L) = k_min                                   L ≤ L_min
         = k_min + (k0 − k_min) S(ξ)               L_min < L < L_Rmin,  ξ = (L − L_min)/(L_Rmin − L_min)
         = k0                                      L_Rmin ≤ L ≤ L_Rmax
         = k0 + (k_max − k0) S(η)                  L_Rmax < L < L_max,  η = (L − L_Rmax)/(L_max − L_Rmax)
         = k_max                                   L ≥ L_max
    F(L) = −∫_{L0}^{L} k(s) ds,   U(L) = −∫_{L0}^{L} F(s) ds,   F_d = −α L̇ |F(L) + k0 (L − L0)|

F > 0 pushes the ends apart; F = −dU/dL + F_d.  ``k_min`` is the *bottomed* stiffness at the
short end (the thesis' name; larger than k0).  F_d is the Hunt–Crossley damping (Hunt & Crossley
1975, ASME J. Appl. Mech. 42:440–445) of the stops' share, e ≈ 1 − (2/3) α v.
Assumptions: S is eq. 2.37 with eq. 2.39's boundary conditions; a small loss per impact (F_d).
Departure: k is the tangent stiffness and F its integral (eq. 2.36's secant law has no potential).
Departure: α > 0 (stop restitution) is ours; α = 0, the default, is the thesis' elastic law.
Units: lengths m, stiffnesses N/m, α s/m, F N, U J.  Derivations: docs/laws.md, "Bottoming spring".
"""
from __future__ import annotations

from typing import TypedDict, Unpack

from numpy.typing import ArrayLike

from sms_mj._kernels import kernel
from sms_mj.elements._common import (Value, require, require_finite, smoothstep, smoothstep_int1, smoothstep_int2,
                                     vectorise)

LAW_ID = 2
PARAMS = ("k0", "L0", "L_min", "L_max", "delta_min", "delta_max", "k_min", "k_max", "alpha")
OPTIONAL_DEFAULTS = {"alpha": 0.0}  # elastic stops (the thesis)


class _Required(TypedDict):
    k0: float
    L0: float
    L_min: float
    L_max: float
    delta_min: float
    delta_max: float
    k_min: float
    k_max: float


class BottomingParams(_Required, total=False):
    """The keyword parameters of the public functions (SI; alpha in s/m, default 0)."""

    alpha: float


@kernel
def _tension(L, k0, L0, Lmin, Lmax, dmin, dmax, kmin, kmax):
    """K(L) = ∫_{L0}^{L} k(s) ds, N (positive in tension)."""
    lrmin = Lmin + dmin * (L0 - Lmin)
    lrmax = Lmax - dmax * (Lmax - L0)
    wl = lrmin - Lmin
    wu = Lmax - lrmax
    if L >= lrmax:
        if L >= Lmax:
            return k0 * (Lmax - L0) + (kmax - k0) * wu * 0.5 + kmax * (L - Lmax)
        eta = (L - lrmax) / wu
        return k0 * (L - L0) + (kmax - k0) * wu * smoothstep_int1(eta)
    if L <= lrmin:
        if L <= Lmin:
            return k0 * (Lmin - L0) - (kmin - k0) * wl * 0.5 + kmin * (L - Lmin)
        xi = (L - Lmin) / wl
        return k0 * (L - L0) - (kmin - k0) * wl * (0.5 - xi + smoothstep_int1(xi))
    return k0 * (L - L0)


@kernel
def force_kernel(L, Ldot, k0, L0, Lmin, Lmax, dmin, dmax, kmin, kmax, alpha):
    """Elastic force plus the Hunt–Crossley damping of the stops' share, N."""
    ten = _tension(L, k0, L0, Lmin, Lmax, dmin, dmax, kmin, kmax)
    if alpha == 0.0:
        return -ten
    return -ten - alpha * Ldot * abs(ten - k0 * (L - L0))


@kernel
def stiffness_kernel(L, k0, L0, Lmin, Lmax, dmin, dmax, kmin, kmax, alpha=0.0):
    lrmin = Lmin + dmin * (L0 - Lmin)
    lrmax = Lmax - dmax * (Lmax - L0)
    if L <= Lmin:
        return kmin
    if L < lrmin:
        return kmin + (k0 - kmin) * smoothstep((L - Lmin) / (lrmin - Lmin))
    if L >= Lmax:
        return kmax
    if L > lrmax:
        return k0 + (kmax - k0) * smoothstep((L - lrmax) / (Lmax - lrmax))
    return k0


@kernel
def energy_kernel(L, k0, L0, Lmin, Lmax, dmin, dmax, kmin, kmax, alpha=0.0):
    lrmin = Lmin + dmin * (L0 - Lmin)
    lrmax = Lmax - dmax * (Lmax - L0)
    wl = lrmin - Lmin
    wu = Lmax - lrmax
    if L >= lrmax:
        if L >= Lmax:
            d = Lmax - L0
            umax = 0.5 * k0 * d * d + (kmax - k0) * wu * wu * 0.15
            kt = _tension(Lmax, k0, L0, Lmin, Lmax, dmin, dmax, kmin, kmax)
            e = L - Lmax
            return umax + kt * e + 0.5 * kmax * e * e
        eta = (L - lrmax) / wu
        d = L - L0
        return 0.5 * k0 * d * d + (kmax - k0) * wu * wu * smoothstep_int2(eta)
    if L <= lrmin:
        if L <= Lmin:
            d = Lmin - L0
            umin = 0.5 * k0 * d * d + (kmin - k0) * wl * wl * 0.15
            kt = _tension(Lmin, k0, L0, Lmin, Lmax, dmin, dmax, kmin, kmax)
            e = L - Lmin
            return umin + kt * e + 0.5 * kmin * e * e
        xi = (L - Lmin) / wl
        d = L - L0
        tail = 0.15 - 0.5 * xi + 0.5 * xi * xi - smoothstep_int2(xi)
        return 0.5 * k0 * d * d + (kmin - k0) * wl * wl * tail
    d = L - L0
    return 0.5 * k0 * d * d


@kernel
def zone_kernel(L, k0, L0, Lmin, Lmax, dmin, dmax, kmin, kmax, alpha=0.0):
    """0 linear, 1 transition zone, 2 hard zone (bottomed); sign: − short end, + long end."""
    lrmin = Lmin + dmin * (L0 - Lmin)
    lrmax = Lmax - dmax * (Lmax - L0)
    if L <= Lmin:
        return -2.0
    if L < lrmin:
        return -1.0
    if L >= Lmax:
        return 2.0
    if L > lrmax:
        return 1.0
    return 0.0


_force = vectorise(force_kernel, 2, PARAMS)
_energy = vectorise(energy_kernel, 1, PARAMS)
_stiff = vectorise(stiffness_kernel, 1, PARAMS)
_zone = vectorise(zone_kernel, 1, PARAMS)


def validate(k0: float, L0: float, L_min: float, L_max: float, delta_min: float, delta_max: float, k_min: float,
             k_max: float, alpha: float = 0.0) -> None:
    """InputError naming the first parameter out of its range (all finite)."""
    require_finite(k0=k0, L0=L0, L_min=L_min, L_max=L_max, delta_min=delta_min,
                   delta_max=delta_max, k_min=k_min, k_max=k_max, alpha=alpha)
    require(alpha >= 0, "alpha", alpha, "alpha >= 0 s/m (0 = elastic stops)")
    require(k0 > 0, "k0", k0, "k0 > 0 N/m")
    require(k_min > 0, "k_min", k_min, "k_min > 0 N/m")
    require(k_max > 0, "k_max", k_max, "k_max > 0 N/m")
    require(L_min > 0, "L_min", L_min, "L_min > 0 m")
    require(L_min < L_max, "L_min", L_min, f"L_min < L_max = {L_max}")
    require(L_min < L0 < L_max, "L0", L0, f"L_min < L0 < L_max, i.e. ({L_min}, {L_max}) m")
    require(0 < delta_min < 1, "delta_min", delta_min, "0 < delta_min < 1")
    require(0 < delta_max < 1, "delta_max", delta_max, "0 < delta_max < 1")


def _kw(p):
    return tuple(p.get(n, 0.0) if n == "alpha" else p[n] for n in PARAMS)


def bottoming_spring_force(length: ArrayLike, rate: ArrayLike = 0.0, **params: Unpack[BottomingParams]) -> Value:
    """Force, N (positive pushes the ends apart), for ``length`` in m and length rate ``rate``
    in m/s (broadcast; the rate matters only with alpha > 0).

    Keyword parameters: k0, L0, L_min, L_max, delta_min, delta_max, k_min, k_max (SI), alpha
    (s/m, default 0).
    """
    return _force(length, rate, *_kw(params))


def bottoming_spring_energy(length: ArrayLike, **params: Unpack[BottomingParams]) -> Value:
    """Strain energy, J, for ``length`` in m of any shape."""
    return _energy(length, *_kw(params))


def bottoming_spring_stiffness(length: ArrayLike, **params: Unpack[BottomingParams]) -> Value:
    """Tangent stiffness k(L) = −dF/dL, N/m."""
    return _stiff(length, *_kw(params))


def bottoming_zone(length: ArrayLike, **params: Unpack[BottomingParams]) -> Value:
    """Zone code: 0 linear, ±1 transition, ±2 hard (− short end, + long end)."""
    return _zone(length, *_kw(params))


def max_stiffness(k0: float, L0: float, L_min: float, L_max: float, delta_min: float, delta_max: float,
                  k_min: float, k_max: float, alpha: float = 0.0) -> float:
    """Largest tangent stiffness, max(k0, k_min, k_max), N/m (for the time-step rule)."""
    return max(k0, k_min, k_max)


def restitution_alpha(e: float, v_ref: float) -> float:
    """α (s/m) that gives the coefficient of restitution ``e`` at impact speed ``v_ref`` (m/s) in
    Hunt & Crossley's first-order relation e = 1 − (2/3) α v."""
    return 1.5 * (1.0 - e) / v_ref
