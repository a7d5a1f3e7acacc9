"""Seeded synthetic sea states: from (craft, speed, H1/3, modal period, heading) to an impact
sequence and a deck record.

Model (every step documented; SI inside, the Savitsky–Brown formula in its own units):

1. Encounters (head seas): wave frequencies ω are drawn from the wave spectrum (Pierson–
   Moskowitz, or JONSWAP with γ = 3.3) as a probability density; each gives an encounter
   frequency ω_e = ω + ω² U cos(μ)/g (μ = 180° − heading; head seas μ = 0 here) and an
   encounter period 2π/ω_e; encounters follow one another.
2. At most one slam per encounter, with probability ``p_slam`` (to match measured rates).
3. Peak accelerations: threshold a0 (default 1.5 g, the detection threshold) plus an
   exponential excess.  Savitsky & Brown (1976) give the mean of the 1/10 highest impacts at
   the centre of gravity,
       n_cg = 0.0104 (H1/3/b + 0.084)(τ/4)(5/3 − β/30)(V_k/√L)² (L/b)/C_Δ   [g]
   (L, b, H1/3 in ft, V_k in knots, τ, β in degrees, C_Δ = Δ/(w b³), w = 64 lb/ft³); for
   a0 + Exp(μ) the mean of the highest tenth is a0 + μ(1 + ln 10), so μ = (n_cg − a0)/3.303
   (for a0 = 0 this is the issue's ā = 0.303·A1/10).  Outside 3 ≤ L/b ≤ 5, 3–7° trim, 10–30°
   deadrise, 0.2 ≤ H1/3/b ≤ 0.7, 2 ≤ V_k/√L ≤ 6 a warning is returned.
4. Durations (the full-scale data of Coe et al., figure 4.6: the largest peaks come with the
   shortest impacts, 100–450 ms): T = 450 ms − 350 ms·(p − a0)/(p₉₉ − a0) times a log-normal
   scatter (σ = 0.2), clipped to [100, 450] ms, p₉₉ the 99 % quantile of the peak law.
5. Deck record: each slam is a composite pulse (free fall that balances the impact and lift
   velocity changes, the half-sine, a lift phase of 0.5 g decaying over 0.3 s); zero between.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sms_mj import G
from sms_mj.errors import InputError
from sms_mj.waves.pulses import LIFT_S, composite_pulse

FT, KN, LB = 0.3048, 0.514444, 0.45359237
W_SEA = 64.0  # lb/ft³


@dataclass(frozen=True)
class Craft:
    """Planing craft for Savitsky–Brown: waterline length L and chine beam b (m), weight
    (kg), deadrise β and running trim τ (degrees); ``source`` says where the numbers are from."""

    name: str
    L: float
    b: float
    mass: float
    deadrise_deg: float
    trim_deg: float
    source: str


CRAFTS = {
    "frisc": Craft("frisc", 9.0, 2.6, 7500.0, 22.0, 5.0,
                   "FRISC (RNLN): 9.5 m overall, up to 8000 kg (thesis 1, 4.2); waterline length, chine beam, "
                   "deadrise and trim assumed for a deep-V RIB of that size"),
    "knrm": Craft("knrm", 10.0, 3.2, 10000.0, 20.0, 5.0,
                  "KNRM Valentijn 2000 lifeboat: 11.0 m overall, 3.52 m beam, 10 000 kg (thesis 4.2.1); "
                  "waterline, chine beam, deadrise and trim assumed"),
}


def savitsky_brown(craft, speed_kn, hs_m):
    """(n_cg g, warnings): mean of the 1/10 highest CG impacts and validity warnings."""
    L, b, hs = craft.L / FT, craft.b / FT, hs_m / FT
    c_delta = craft.mass / LB / (W_SEA * b ** 3)
    vk = speed_kn / math.sqrt(L)
    n = 0.0104 * (hs / b + 0.084) * (craft.trim_deg / 4) * (5 / 3 - craft.deadrise_deg / 30) * vk ** 2 * (L / b) / c_delta
    warn = []
    for what, val, lo, hi in (("L/b", L / b, 3, 5), ("trim", craft.trim_deg, 3, 7),
                              ("deadrise", craft.deadrise_deg, 10, 30), ("H1/3/b", hs / b, 0.2, 0.7),
                              ("V_k/√L", vk, 2, 6)):
        if not lo <= val <= hi:
            warn.append(f"Savitsky–Brown outside its validity: {what} = {val:.3g} (range {lo}–{hi})")
    return n, warn


def spectrum_pdf(w, hs, tp, kind="pm", gamma=3.3):
    """Wave spectrum S(ω) (m²·s) for ω (n,) rad/s: Pierson–Moskowitz / JONSWAP (modal period tp)."""
    wp = 2 * math.pi / tp
    s = 5 / 16 * hs ** 2 * wp ** 4 / w ** 5 * np.exp(-1.25 * (wp / w) ** 4)
    if kind == "jonswap":
        sig = np.where(w <= wp, 0.07, 0.09)
        s = s * gamma ** np.exp(-((w - wp) ** 2) / (2 * sig ** 2 * wp ** 2)) * (1 - 0.287 * math.log(gamma))
    return s


def impact_sequence(craft, *, speed_kn, hs_m, tp_s=None, duration_s, seed, heading_deg=180.0, p_slam=0.5,
                    spectrum="pm", threshold_g=1.5):
    """Impacts (times s, peaks m/s², durations s) and the statistics of one synthetic run."""
    if speed_kn <= 0 or hs_m <= 0 or duration_s <= 0:
        raise InputError(f"--speed-kn {speed_kn}, --hs-m {hs_m}, --duration-s {duration_s}: all must be > 0")
    if not 0 < p_slam <= 1:
        raise InputError(f"p_slam {p_slam}: accepted 0 < p ≤ 1")
    if not 90 <= heading_deg <= 180:
        raise InputError(f"heading {heading_deg}°: the encounter model covers head to beam seas, 90–180°")
    tp = tp_s if tp_s is not None else 4.0 * math.sqrt(hs_m) + 2.0  # a fully developed sea's modal period
    rng = np.random.default_rng(seed)
    n_cg, warn = savitsky_brown(craft, speed_kn, hs_m)
    a0 = threshold_g * G
    mu = max(n_cg * G - a0, 0.05 * G) / (1 + math.log(10))
    if n_cg * G <= a0:
        warn.append(f"Savitsky–Brown gives n_cg = {n_cg:.3g} g, below the {threshold_g:g} g threshold: "
                    "the excess mean is floored at 0.05 g")
    w = np.linspace(0.2, 6.0, 4000)
    pdf = spectrum_pdf(w, hs_m, tp, spectrum)
    cdf = np.cumsum(pdf)
    cdf /= cdf[-1]
    U = speed_kn * KN
    cos_mu = -math.cos(math.radians(heading_deg))
    t, times = 0.0, []
    while True:
        wv = np.interp(rng.random(), cdf, w)
        we = wv + wv * wv * U * cos_mu / G
        t += 2 * math.pi / we
        if t >= duration_s:
            break
        if rng.random() < p_slam:
            times.append(t)
    times = np.array(times)
    peaks = a0 + rng.exponential(mu, len(times))
    p99 = a0 + mu * math.log(100)
    frac = np.clip((peaks - a0) / (p99 - a0), 0, 1)
    durations = np.clip((0.45 - 0.35 * frac) * rng.lognormal(0.0, 0.2, len(times)), 0.10, 0.45)
    top = np.sort(peaks)[::-1][: max(1, len(peaks) // 10)] if len(peaks) else np.zeros(1)
    stats = {"impact_rate_per_min": 60 * len(times) / duration_s, "mean_peak_g": float(peaks.mean() / G) if len(peaks) else 0.0,
             "a1_10_g": float(top.mean() / G), "savitsky_brown_a1_10_g": n_cg, "impacts": int(len(times)),
             "modal_period_s": tp, "warnings": warn, "craft": craft.name, "craft_source": craft.source}
    return times, peaks, durations, stats


def pulse_train(t, times, peaks, durations, *, t_lift=LIFT_S):
    """Composite pulses (default shape) starting at ``times`` on the time axis t (n,) s →
    az (n,) m/s², zero between.  Where two overlap, the later pulse's non-zero phases win
    (its free fall overwrites the previous lift tail).  Each pulse is evaluated only over its
    own span, free fall to end of lift."""
    az = np.zeros_like(t)
    for t0, p, d in zip(times, peaks, durations):
        t_ff = composite_pulse(np.zeros(1), peak=p, duration=d, t_lift=t_lift)[1]
        lo = np.searchsorted(t, t0 - t_ff)
        hi = np.searchsorted(t, t0 + d + t_lift, side="right")
        a, _ = composite_pulse(t[lo:hi], peak=p, duration=d, start=t0, t_lift=t_lift)
        nz = a != 0
        az[lo:hi][nz] = a[nz]
    return az


def deck_record(times, peaks, durations, duration_s, fs=1000.0):
    """Deck record (t (n,) s, az (n,) m/s²): composite pulses, zero between."""
    t = np.arange(0.0, duration_s, 1.0 / fs)
    return t, pulse_train(t, times, peaks, durations)
