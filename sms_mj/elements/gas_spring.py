"""Gas spring: isentropic gas, top-of-stroke cubic, extension stop, optional elastomer bumper and
series coil (thesis eq. 2.64–2.88; the bumper's B.1–B.2 are ours).  Derivations, the cubic's
monotonicity, the bumper's material data and what "bottoming" counts: docs/laws.md, "Gas spring".

Geometry (eq. 2.64–2.67): L_s = L_g − L_pr − L_br (remaining stroke), stroke s, piston on its top
stop at L_s = s; gas column l = L_s + L_d (L_d = ``L_dead`` = V_d/A0), l_top = s + L_d::

    F_iso = A0 [P_c (l_top/l)^γ − p_amb]                                       (eq. 2.70–2.76)
    F_gas = F₋ (2t³ − 3t² + 1) + w F'₋ (t³ − 2t² + t),  t = (L_s − L₋)/w      (eq. 2.78–2.84)
    F_stop = −k_stop b (ζ³ − ζ⁴/2), ζ = (L_g − L_gmax)/b < 1, b = δ_stop L_gmax  (eq. 2.85)
    F_bump = k_bump L_bump (ζ³ − ζ⁴/2), ζ = (L_bump − L_s)/L_bump < 1           (B.1)
    F_bump,d = −α_bump L̇ F_bump                                                (B.2)
    F_g = F_gas + F_stop + F_bump                                               (eq. 2.88)

with L₋ = s(1 − δ), L₊ = s(1 + δ), w = L₊ − L₋, F_gas = 0 for L_s ≥ L₊; past ζ = 1 the stop and
the bumper are linear.  ``gas_model``: "thesis" (p_amb = 0, P_c = p0: eq. 2.76 bit for bit) or
"gauge" (p_amb = ``p_atm``, P_c = p0 + p_atm).  A series coil k_series: F = F_g(L − L_series +
F/k_series), solved by safeguarded Newton.  U = ∫ F_g + F²/(2 k_series), zero at the top.
Assumptions: adiabatic compression from the charge (``L_rest`` > 0: isothermal sag to the rest
first, P_c = (p0 + p_amb)(l_r/l_top)^(γ−1)); the cubic monotonic (checked); the bumper outside the
gas chamber; zone −2 ("bottoming"): L_s < max(0.1 s, L_bump); l ≤ 0 gives NaN.
Departures: eq. 2.85's typo repaired (the stop force is the integral of its stiffness).
Departures: the gauge model, dead volume, isothermal sag, δ = 0 and the bumper are options.
Units: p0, p_amb Pa; A0 m²; lengths m; k N/m; α s/m; F N; U J.
"""
from __future__ import annotations

import functools
import math
import sys
from typing import Literal, NotRequired, TypedDict, Unpack

import numpy as np
from numpy.typing import ArrayLike

from sms_mj import _kernels
from sms_mj._kernels import kernel
from sms_mj.elements._common import (Value, require, require_finite, smoothstep, smoothstep_int1, smoothstep_int2,
                                     vectorise)
from sms_mj.errors import InputError

LAW_ID = 5
PARAMS = ("p0", "A0", "stroke", "L_pr", "L_br", "gamma", "delta", "k_stop", "delta_stop",
          "k_series", "L_series", "p_amb", "L_dead", "L_rest", "L_bump", "k_bump", "alpha_bump")
GasModel = Literal["thesis", "gauge"]
GAS_MODELS: tuple[GasModel, ...] = ("thesis", "gauge")
P_ATM = 101325.0  # Pa, the standard atmosphere (ISO 2533)


class GasSpringParams(TypedDict):
    """The keyword parameters of the public functions (SI units; :func:`gas_spring_force`)."""

    p0: float
    A0: float
    stroke: float
    gamma: float
    delta: float
    k_stop: float
    L_pr: NotRequired[float]
    L_br: NotRequired[float]
    delta_stop: NotRequired[float]
    k_series: NotRequired[float]
    L_series: NotRequired[float]
    p_amb: NotRequired[float]
    L_dead: NotRequired[float]
    L_rest: NotRequired[float]
    L_bump: NotRequired[float]
    k_bump: NotRequired[float]
    alpha_bump: NotRequired[float]
    gas_model: NotRequired[GasModel]
    p_atm: NotRequired[float]


@kernel
def _charge(p0, s, gamma, p_amb, L_dead, L_rest):
    """(P_c Pa, l_top m): absolute top pressure of the adiabatic law and the top gas column."""
    ltop = s + L_dead
    pc = p0 + p_amb
    if 0.0 < L_rest < s:
        pc = pc * ((L_rest + L_dead) / ltop) ** (gamma - 1.0)
    return pc, ltop


@kernel
def _gas(Ls, p0, A0, s, gamma, delta, p_amb, L_dead, L_rest):
    """(F_gas, dF_gas/dL_s) of the gas alone, N and N/m."""
    pc, ltop = _charge(p0, s, gamma, p_amb, L_dead, L_rest)
    lm = s * (1.0 - delta)
    if Ls <= lm:
        col = Ls + L_dead
        if col <= 0.0:
            return math.nan, math.nan
        fa = pc * A0 * (ltop / col) ** gamma
        return fa - p_amb * A0, -gamma * fa / col
    if delta == 0.0:  # no transition: the piston on its stop, the gas column held at s
        return pc * A0 - p_amb * A0, 0.0
    lp = s * (1.0 + delta)
    if Ls >= lp:
        return 0.0, 0.0
    fa1 = pc * A0 * (ltop / (lm + L_dead)) ** gamma
    f1 = fa1 - p_amb * A0
    m1 = -gamma * fa1 / (lm + L_dead)
    w = lp - lm
    t = (Ls - lm) / w
    h00 = (2.0 * t - 3.0) * t * t + 1.0
    h10 = ((t - 2.0) * t + 1.0) * t
    dh00 = 6.0 * t * t - 6.0 * t
    dh10 = (3.0 * t - 4.0) * t + 1.0
    return f1 * h00 + w * m1 * h10, (f1 * dh00 + w * m1 * dh10) / w


@kernel
def _gas_work(Ls, p0, A0, s, gamma, delta, p_amb, L_dead, L_rest):
    """A(L_s) = ∫_{L₋}^{L_s} F_gas, J."""
    pc, ltop = _charge(p0, s, gamma, p_amb, L_dead, L_rest)
    lm = s * (1.0 - delta)
    lp = s * (1.0 + delta)
    if Ls <= lm:
        col = Ls + L_dead
        if col <= 0.0:
            return math.nan
        c = pc * A0 * ltop ** gamma / (1.0 - gamma)
        return c * (col ** (1.0 - gamma) - (lm + L_dead) ** (1.0 - gamma)) - p_amb * A0 * (Ls - lm)
    if delta == 0.0:
        return (pc * A0 - p_amb * A0) * (Ls - s)
    fa1 = pc * A0 * (ltop / (lm + L_dead)) ** gamma
    f1 = fa1 - p_amb * A0
    m1 = -gamma * fa1 / (lm + L_dead)
    w = lp - lm
    t = min((Ls - lm) / w, 1.0)
    H00 = t ** 4 / 2.0 - t ** 3 + t
    H10 = t ** 4 / 4.0 - 2.0 * t ** 3 / 3.0 + t * t / 2.0
    return w * (f1 * H00 + w * m1 * H10)


@kernel
def _stop(Lg, Lgmax, k_stop, delta_stop):
    """(F_stop, dF_stop/dL_g) of the extension stop."""
    if Lg <= Lgmax:
        return 0.0, 0.0
    b = delta_stop * Lgmax
    z = (Lg - Lgmax) / b
    if z >= 1.0:
        return -k_stop * (Lg - Lgmax - 0.5 * b), -k_stop
    return -k_stop * b * smoothstep_int1(z), -k_stop * smoothstep(z)


@kernel
def _stop_energy(Lg, Lgmax, k_stop, delta_stop):
    if Lg <= Lgmax:
        return 0.0
    b = delta_stop * Lgmax
    z = (Lg - Lgmax) / b
    if z >= 1.0:
        e = Lg - Lgmax - b
        return k_stop * (b * b * 0.15 + 0.5 * b * e + 0.5 * e * e)
    return k_stop * b * b * smoothstep_int2(z)


@kernel
def _bump(Ls, Lb, kb):
    """(F_bump, dF_bump/dL_s) of the compression bumper (B.1), N and N/m; zero without one."""
    if Ls >= Lb or Lb <= 0.0:
        return 0.0, 0.0
    z = (Lb - Ls) / Lb
    if z >= 1.0:
        return kb * (Lb - Ls - 0.5 * Lb), -kb
    return kb * Lb * smoothstep_int1(z), -kb * smoothstep(z)


@kernel
def _bump_energy(Ls, Lb, kb):
    """U_bump = ∫_{L_s}^{L_bump} F_bump, J."""
    if Ls >= Lb or Lb <= 0.0:
        return 0.0
    z = (Lb - Ls) / Lb
    if z >= 1.0:
        e = -Ls
        return kb * (Lb * Lb * 0.15 + 0.5 * Lb * e + 0.5 * e * e)
    return kb * Lb * Lb * smoothstep_int2(z)


@kernel
def cylinder_force(Lg, p0, A0, s, Lpr, Lbr, gamma, delta, k_stop, delta_stop, pa, Ld, Lr, Lb, kb):
    """(F_g, dF_g/dL_g) of the gas cylinder without series coil (gas, extension stop, bumper)."""
    ls = Lg - Lpr - Lbr
    fg, dfg = _gas(ls, p0, A0, s, gamma, delta, pa, Ld, Lr)
    fs, dfs = _stop(Lg, Lpr + Lbr + s, k_stop, delta_stop)
    if Lb > 0.0:
        fb, dfb = _bump(ls, Lb, kb)
        return fg + fs + fb, dfg + dfs + dfb
    return fg + fs, dfg + dfs


@kernel
def _series_split(L, p0, A0, s, Lpr, Lbr, gamma, delta, k_stop, delta_stop, k_ser, L_ser, pa, Ld, Lr, Lb, kb):
    """Solve the series coil: returns (F, L_g)."""
    base = L - L_ser
    lg_min = Lpr + Lbr - Ld  # zero gas volume
    fr, _ = cylinder_force(base, p0, A0, s, Lpr, Lbr, gamma, delta, k_stop, delta_stop, pa, Ld, Lr, Lb, kb)
    if base > lg_min and fr == 0.0:
        return 0.0, base
    if base > lg_min and fr > 0.0:
        lo, hi = 0.0, fr
    elif base > lg_min:
        lo, hi = fr, 0.0
    else:
        lo = k_ser * (lg_min - base)
        hi = max(2.0 * lo, 1.0)
        for _ in range(200):
            fh, _d = cylinder_force(base + hi / k_ser, p0, A0, s, Lpr, Lbr, gamma, delta,
                                    k_stop, delta_stop, pa, Ld, Lr, Lb, kb)
            if hi - fh >= 0.0:
                break
            lo = hi
            hi *= 2.0
    f = 0.5 * (lo + hi)
    for _ in range(100):
        fg, dfg = cylinder_force(base + f / k_ser, p0, A0, s, Lpr, Lbr, gamma, delta,
                                 k_stop, delta_stop, pa, Ld, Lr, Lb, kb)
        g = f - fg
        if g > 0.0:
            hi = f
        else:
            lo = f
        dg = 1.0 - dfg / k_ser
        fn = f - g / dg
        if not (lo < fn < hi) or fn != fn:
            fn = 0.5 * (lo + hi)
        if abs(fn - f) <= 1e-13 * max(abs(fn), 1.0) or hi - lo <= 1e-13 * max(abs(hi), 1.0):
            f = fn
            break
        f = fn
    return f, base + f / k_ser


@kernel
def force_kernel(L, Ldot, p0, A0, s, Lpr, Lbr, gamma, delta, k_stop, delta_stop, k_ser, L_ser, pa, Ld, Lr,
                 Lb, kb, ab):
    """Element force, N: the elastic law plus the bumper's Hunt–Crossley damping (B.2)."""
    if k_ser > 0.0:
        f, _lg = _series_split(L, p0, A0, s, Lpr, Lbr, gamma, delta, k_stop, delta_stop,
                               k_ser, L_ser, pa, Ld, Lr, Lb, kb)
        return f
    f, _d = cylinder_force(L, p0, A0, s, Lpr, Lbr, gamma, delta, k_stop, delta_stop, pa, Ld, Lr, Lb, kb)
    if ab != 0.0:
        fb, _db = _bump(L - Lpr - Lbr, Lb, kb)
        f -= ab * Ldot * fb
    return f


@kernel
def energy_kernel(L, p0, A0, s, Lpr, Lbr, gamma, delta, k_stop, delta_stop, k_ser, L_ser, pa, Ld, Lr,
                  Lb, kb, ab=0.0):
    if k_ser > 0.0:
        f, lg = _series_split(L, p0, A0, s, Lpr, Lbr, gamma, delta, k_stop, delta_stop,
                              k_ser, L_ser, pa, Ld, Lr, Lb, kb)
        extra = 0.5 * f * f / k_ser
    else:
        lg = L
        extra = 0.0
    ls = lg - Lpr - Lbr
    ug = (_gas_work(s, p0, A0, s, gamma, delta, pa, Ld, Lr)
          - _gas_work(ls, p0, A0, s, gamma, delta, pa, Ld, Lr))
    u = ug + _stop_energy(lg, Lpr + Lbr + s, k_stop, delta_stop) + extra
    if Lb > 0.0:
        u += _bump_energy(ls, Lb, kb)
    return u


@kernel
def stiffness_kernel(L, p0, A0, s, Lpr, Lbr, gamma, delta, k_stop, delta_stop, k_ser, L_ser, pa, Ld, Lr,
                     Lb, kb, ab=0.0):
    """Tangent stiffness −dF/dL of the elastic law, N/m."""
    if k_ser > 0.0:
        f, lg = _series_split(L, p0, A0, s, Lpr, Lbr, gamma, delta, k_stop, delta_stop,
                              k_ser, L_ser, pa, Ld, Lr, Lb, kb)
    else:
        lg = L
    _f, d = cylinder_force(lg, p0, A0, s, Lpr, Lbr, gamma, delta, k_stop, delta_stop, pa, Ld, Lr, Lb, kb)
    kg = -d
    if k_ser > 0.0:
        return kg * k_ser / (kg + k_ser) if kg + k_ser > 0 else 0.0
    return kg


@kernel
def zone_kernel(L, p0, A0, s, Lpr, Lbr, gamma, delta, k_stop, delta_stop, k_ser, L_ser, pa, Ld, Lr,
                Lb, kb, ab=0.0):
    """0 gas, 1 top transition, 2 on the extension stop; −2 below max(10 % of the stroke, L_bump)."""
    if k_ser > 0.0:
        _f, lg = _series_split(L, p0, A0, s, Lpr, Lbr, gamma, delta, k_stop, delta_stop,
                               k_ser, L_ser, pa, Ld, Lr, Lb, kb)
    else:
        lg = L
    ls = lg - Lpr - Lbr
    if ls > s:
        return 2.0
    if ls > s * (1.0 - delta):
        return 1.0
    if ls < max(0.1 * s, Lb):
        return -2.0
    return 0.0


_force = vectorise(force_kernel, 2, PARAMS)


def _bump_scalar(ls, Lb, kb):
    return _bump(ls, Lb, kb)[0]


@functools.cache
def _bump_loop():
    """The bumper's elastic force as a float64 ufunc of (ls, Lb, kb), compiled (or loaded from
    numba's cache) on first use."""
    from numba import vectorize

    _kernels.compile_module(sys.modules[__name__])  # _bump compiled, for the ufunc to call
    return vectorize(["float64(float64, float64, float64)"], cache=True)(_bump_scalar)


_energy = vectorise(energy_kernel, 1, PARAMS)
_stiff = vectorise(stiffness_kernel, 1, PARAMS)
_zone = vectorise(zone_kernel, 1, PARAMS)

DEFAULTS = {"L_pr": 0.0, "L_br": 0.0, "k_series": 0.0, "L_series": 0.0, "L_dead": 0.0, "L_rest": 0.0,
            "L_bump": 0.0, "k_bump": 0.0, "alpha_bump": 0.0}
OPTIONS = ("gas_model", "p_atm")


def _full(params):
    """Kernel parameters from the keyword parameters: ``gas_model`` ("thesis", the default, or
    "gauge") and ``p_atm`` (Pa, default :data:`P_ATM`) become the kernel's p_amb (0 for the
    thesis' model)."""
    p = dict(DEFAULTS)
    p.update(params)
    if "delta_stop" not in p:
        p["delta_stop"] = p.get("delta")
    model = p.pop("gas_model", "thesis")
    p_atm = p.pop("p_atm", P_ATM)
    if model not in GAS_MODELS:
        raise InputError(f"gas_model={model!r}: accepted {', '.join(map(repr, GAS_MODELS))}")
    if "p_amb" not in p:
        p["p_amb"] = float(p_atm) if model == "gauge" else 0.0
    unknown = set(p) - set(PARAMS)
    if unknown:
        raise InputError(f"unknown gas-spring parameter(s) {sorted(unknown)}: accepted {PARAMS + OPTIONS}")
    return p


def params_tuple(**params: Unpack[GasSpringParams]) -> tuple[float, ...]:
    """The kernel's parameters, in the order of :data:`PARAMS`, from the keyword parameters."""
    p = _full(params)
    return tuple(float(p[n]) for n in PARAMS)


def transition_slope_ratio(p0: float, A0: float, stroke: float, gamma: float, delta: float, p_amb: float,
                           L_dead: float, L_rest: float) -> tuple[float, float]:
    """(F₋ N, w|F'₋|/F₋): the gas force where the top-of-stroke cubic starts and the ratio that
    must not exceed 3 for the cubic to be monotonic (Fritsch–Carlson with a zero end slope)."""
    f, d = _gas(stroke * (1.0 - delta), p0, A0, stroke, gamma, delta, p_amb, L_dead, L_rest)
    if delta == 0.0:
        return f, 0.0
    return f, (2.0 * stroke * delta * -d / f) if f > 0 else math.inf


def validate(p0: float, A0: float, stroke: float, L_pr: float, L_br: float, gamma: float, delta: float,
             k_stop: float, delta_stop: float, k_series: float, L_series: float, p_amb: float = 0.0,
             L_dead: float = 0.0, L_rest: float = 0.0, L_bump: float = 0.0, k_bump: float = 0.0,
             alpha_bump: float = 0.0) -> None:
    """InputError naming the first parameter out of its range, the top-of-stroke cubic's
    monotonicity included (all finite)."""
    require_finite(p0=p0, A0=A0, stroke=stroke, L_pr=L_pr, L_br=L_br, gamma=gamma, delta=delta,
                   k_stop=k_stop, delta_stop=delta_stop, k_series=k_series, L_series=L_series,
                   p_atm=p_amb, L_dead=L_dead, L_rest=L_rest, L_bump=L_bump, k_bump=k_bump,
                   alpha_bump=alpha_bump)
    require(p0 > 0, "p0", p0, "p0 > 0 Pa")
    require(A0 > 0, "A0", A0, "A0 > 0 m²")
    require(stroke > 0, "stroke", stroke, "stroke > 0 m")
    require(L_pr >= 0, "L_pr", L_pr, "L_pr >= 0 m")
    require(L_br >= 0, "L_br", L_br, "L_br >= 0 m")
    require(gamma > 1, "gamma", gamma, "gamma > 1 (ratio of specific heats)")
    require(0 <= delta < 1, "delta", delta, "0 <= delta < 1 (0: no transition, the extension stop takes the gas load)")
    require(p_amb >= 0, "p_atm", p_amb, "p_atm >= 0 Pa")
    require(L_dead >= 0, "L_dead", L_dead, "L_dead >= 0 m (dead volume / A0)")
    require(0 <= L_rest <= stroke, "L_rest", L_rest, f"0 <= L_rest <= stroke = {stroke:g} m (0: no isothermal sag)")
    f1, ratio = transition_slope_ratio(p0, A0, stroke, gamma, delta, p_amb, L_dead, L_rest)
    require(f1 > 0, "p0", p0, "a gas force > 0 where the top-of-stroke transition starts")
    if p_amb == 0.0 and L_dead == 0.0 and L_rest == 0.0:
        dmax = 3.0 / (2.0 * gamma + 3.0)
        require(delta <= dmax, "delta", delta,
                f"delta <= 3/(2·gamma + 3) = {dmax:.4g} (otherwise the top-of-stroke cubic is not monotonic)")
    else:
        require(ratio <= 3.0, "delta", delta,
                f"2·stroke·delta·|F'(L₋)|/F(L₋) <= 3 (it is {ratio:.4g}; otherwise the top-of-stroke cubic "
                "is not monotonic): lower delta")
    require(k_stop > 0, "k_stop", k_stop, "k_stop > 0 N/m")
    require(0 < delta_stop < 1, "delta_stop", delta_stop, "0 < delta_stop < 1")
    require(k_series >= 0, "k_series", k_series, "k_series >= 0 N/m (0 = no series coil)")
    require(k_series == 0 or L_series > 0, "L_series", L_series, "L_series > 0 m with a series coil")
    validate_bumper(stroke, k_series, L_bump, k_bump, alpha_bump)


def validate_bumper(stroke: float, k_series: float, L_bump: float, k_bump: float, alpha_bump: float) -> None:
    """The bumper's parameters (B.1, B.2): 0 <= L_bump < stroke, k_bump > 0 with a bumper and
    0 without, alpha_bump >= 0 and only with a bumper and no series coil."""
    require(0 <= L_bump < stroke, "L_bump", L_bump,
            f"0 <= L_bump < stroke = {stroke:g} m (the remaining stroke at which the piston meets its bumper; "
            "0 = no bumper)")
    require(k_bump >= 0, "k_bump", k_bump, "k_bump >= 0 N/m (> 0 with a bumper, L_bump > 0)")
    require(L_bump == 0 or k_bump > 0, "k_bump", k_bump, "k_bump > 0 N/m with a bumper (L_bump > 0)")
    require(L_bump > 0 or k_bump == 0, "k_bump", k_bump, "k_bump = 0 without a bumper (L_bump = 0); give L_bump")
    require(alpha_bump >= 0, "alpha_bump", alpha_bump, "alpha_bump >= 0 s/m (0 = an elastic bumper)")
    require(alpha_bump == 0 or L_bump > 0, "alpha_bump", alpha_bump, "alpha_bump = 0 without a bumper (L_bump = 0)")
    require(alpha_bump == 0 or k_series == 0, "alpha_bump", alpha_bump,
            "alpha_bump = 0 with a series coil (k_series > 0): the piston's rate is not the element's")


def gas_spring_force(length: ArrayLike, rate: ArrayLike = 0.0, **params: Unpack[GasSpringParams]) -> Value:
    """Gas-spring element force, N (positive pushes the ends apart); ``length`` in m and its
    rate ``rate`` in m/s (broadcast, any shape; the rate matters only with alpha_bump > 0).

    Parameters (SI): p0, A0, stroke, gamma, delta, k_stop; optional L_pr, L_br (default 0),
    delta_stop (default delta), k_series, L_series (default 0 = no series coil), gas_model
    ("thesis", default, or "gauge"), p_atm (Pa, default 101325; gauge model only), L_dead
    (dead volume / A0, m, default 0), L_rest (remaining stroke at rest after isothermal sag,
    m, default 0 = none), L_bump (m, remaining stroke at bumper contact, default 0 = no
    bumper), k_bump (N/m), alpha_bump (s/m, default 0).
    """
    return _force(length, rate, *params_tuple(**params))


def bumper_force(length: ArrayLike, **params: Unpack[GasSpringParams]) -> Value:
    """The bumper's elastic share F_bump (B.1) of the force at element ``length`` (m), N
    (zero without a bumper); the cylinder length is the element length (no series coil)."""
    p = _full(params)
    ls = np.asarray(length, dtype=float) - p["L_pr"] - p["L_br"]
    return _bump_loop()(ls, float(p["L_bump"]), float(p["k_bump"]))


def gas_spring_energy(length: ArrayLike, **params: Unpack[GasSpringParams]) -> Value:
    """Stored energy, J, zero at the top of the stroke."""
    return _energy(length, *params_tuple(**params))


def gas_spring_stiffness(length: ArrayLike, **params: Unpack[GasSpringParams]) -> Value:
    """Tangent stiffness −dF/dL of the elastic law, N/m."""
    return _stiff(length, *params_tuple(**params))


def gas_zone(length: ArrayLike, **params: Unpack[GasSpringParams]) -> Value:
    """Zone code: 0 gas, 1 top transition, 2 extension stop, −2 bottomed (below max(0.1 s, L_bump))."""
    return _zone(length, *params_tuple(**params))


def top_force(**params: Unpack[GasSpringParams]) -> float:
    """Force of the charge at the top of the stroke p0·A0, N (both gas models)."""
    p = _full(params)
    return p["p0"] * p["A0"]


def max_stiffness(p0: float, A0: float, stroke: float, L_pr: float, L_br: float, gamma: float, delta: float,
                  k_stop: float, delta_stop: float, k_series: float, L_series: float, p_amb: float = 0.0,
                  L_dead: float = 0.0, L_rest: float = 0.0, L_bump: float = 0.0, k_bump: float = 0.0,
                  alpha_bump: float = 0.0, *, min_stroke_fraction: float = 0.1) -> float:
    """Largest tangent stiffness over the working range, N/m: the extension stop, or the gas at
    ``min_stroke_fraction`` of the stroke remaining (without dead volume the gas stiffens
    without bound), γ A0 P_c (l_top/l)^γ / l with l = 0.1 s + L_dead, plus the bumper's
    stiffness there (zero where L_bump is within the last 10 % of the stroke: the bumper, like
    the gas below 10 %, is past the working range)."""
    pc, ltop = _charge(p0, stroke, gamma, p_amb, L_dead, L_rest)
    col = min_stroke_fraction * stroke + L_dead
    kg = gamma * pc * A0 * (ltop / col) ** gamma / col
    if L_bump > 0.0:
        kg -= _bump(min_stroke_fraction * stroke, L_bump, k_bump)[1]
    k = max(k_stop, kg)
    return min(k, k_series) if k_series > 0 else k
