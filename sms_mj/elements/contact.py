"""One-sided contact: a compression-only (or tension-only) spring–damper.

The buttock–seat interface of a seated-human model (``side`` = +1, δ = L0 − L: the occupant can
lift off and land) and a lap belt (``side`` = −1, δ = L − L0: a belt with slack).  Hunt–Crossley
form (Hunt & Crossley 1975, ASME J. Appl. Mech. 42:440) with the damping coefficient growing with
the penetration, the linear Kelvin–Voigt pair (k, c) at the reference penetration δ_ref::

    P(δ, δ̇) = max(0, k R(δ; w₀) + k_s R(δ − δ_s; δ_ref) + c [R(δ; w₀)/R(δ_ref; w₀)] δ̇)
    F = side · P                              (positive pushes the ends apart)

for δ > 0 (0 otherwise), δ̇ = −side·L̇, the ramp R(x; w) = x²/(2w) on 0 < x < w, x − w/2 beyond
(R(x; 0) = x); w₀ = ``delta_on`` (the onset), δ_s = ``delta_stop``, k_s = ``k_stop`` (0: none).
Assumptions: linear (dP = k dδ + c dδ̇) about δ_ref ≥ w₀, the static penetration k R(δ_ref; w₀) = W;
the force C¹ at touch-down, never sticky (P ≥ 0).  No zones (lift-off is not a stop event); the
rate stiffens it, so the adaptive stepping probes it at every sample (``RATE_STIFFENED``).
Units: L, L0, δ_ref, δ_s in m; k, k_s in N/m; c in N·s/m; F in N.  Properties: docs/laws.md,
"One-sided contact".
"""
from __future__ import annotations

from numpy.typing import ArrayLike

from sms_mj._kernels import kernel
from sms_mj.elements._common import Value, require, require_finite, vectorise

LAW_ID = 6
PARAMS = ("k", "c", "L0", "delta_ref", "side", "delta_stop", "k_stop", "delta_on")
OPTIONAL_DEFAULTS = {"delta_stop": 0.0, "k_stop": 0.0, "delta_on": 0.0}
RATE_STIFFENED = True  # the tangent stiffness grows with the closing rate: probe it at every sample


@kernel(inline=True)
def _ramp(x, w):
    if x <= 0.0:
        return 0.0
    if x < w:
        return 0.5 * x * x / w
    return x - 0.5 * w


@kernel(inline=True)
def _ramp_int(x, w):
    """∫₀ˣ R(s; w) ds."""
    if x <= 0.0:
        return 0.0
    if x < w:
        return x * x * x / (6.0 * w)
    return 0.5 * x * x - 0.5 * w * x + w * w / 6.0


@kernel
def force_kernel(L, Ldot, k, c, L0, dref, side, dstop, kstop, don):
    d = side * (L0 - L)
    if d <= 0.0:
        return 0.0
    r = _ramp(d, don)
    p = k * r + kstop * _ramp(d - dstop, dref) - c * (r / _ramp(dref, don)) * side * Ldot
    if p <= 0.0:
        return 0.0
    return side * p


@kernel
def energy_kernel(L, k, c, L0, dref, side, dstop, kstop, don):
    d = side * (L0 - L)
    if d <= 0.0:
        return 0.0
    return k * _ramp_int(d, don) + kstop * _ramp_int(d - dstop, dref)


_force = vectorise(force_kernel, 2, PARAMS)
_energy = vectorise(energy_kernel, 1, PARAMS)


def validate(k: float, c: float, L0: float, delta_ref: float, side: float, delta_stop: float = 0.0,
             k_stop: float = 0.0, delta_on: float = 0.0) -> None:
    """InputError naming the first parameter out of its range (all finite; side = ±1)."""
    require_finite(k=k, c=c, L0=L0, delta_ref=delta_ref, side=side, delta_stop=delta_stop, k_stop=k_stop,
                   delta_on=delta_on)
    require(0 <= delta_on <= delta_ref, "delta_on", delta_on, f"0 ≤ delta_on ≤ delta_ref = {delta_ref} m")
    require(delta_stop >= 0, "delta_stop", delta_stop, "delta_stop ≥ 0 m")
    require(k_stop >= 0, "k_stop", k_stop, "k_stop ≥ 0 N/m")
    require(k > 0, "k", k, "k > 0 N/m")
    require(c >= 0, "c", c, "c ≥ 0 N·s/m")
    require(L0 > 0, "L0", L0, "L0 > 0 m")
    require(delta_ref > 0, "delta_ref", delta_ref, "delta_ref > 0 m")
    require(side in (-1.0, 1.0), "side", side, "side = 1 (compression only) or −1 (tension only)")


def contact_force(length: ArrayLike, rate: ArrayLike = 0.0, *, k: float, c: float, L0: float, delta_ref: float,
                  side: float = 1.0, delta_stop: float = 0.0, k_stop: float = 0.0, delta_on: float = 0.0) -> Value:
    """Force along the element, N (positive pushes the ends apart); ``length`` m and
    ``rate`` m/s of any (broadcast) shape."""
    return _force(length, rate, k, c, L0, delta_ref, side, delta_stop, k_stop, delta_on)


def contact_energy(length: ArrayLike, *, k: float, c: float, L0: float, delta_ref: float, side: float = 1.0,
                   delta_stop: float = 0.0, k_stop: float = 0.0, delta_on: float = 0.0) -> Value:
    """Stored energy k ∫R(·; w₀) + k_s ∫R(· − δ_s; δ_ref), J (δ the penetration, 0 apart)."""
    return _energy(length, k, c, L0, delta_ref, side, delta_stop, k_stop, delta_on)


def max_stiffness(k: float, c: float, L0: float, delta_ref: float, side: float, delta_stop: float = 0.0,
                  k_stop: float = 0.0, delta_on: float = 0.0) -> float:
    """The elastic stiffness with the stop, k + k_s, N/m (the rate term adds c·δ̇/δ_ref,
    bounded by the rate: the adaptive stepping probes the law itself)."""
    return k + k_stop
