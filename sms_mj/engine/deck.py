"""Deck excitation: surge and heave acceleration and pitch angular acceleration.

Conventions (SI, deck axes): x forward (surge), z up (heave), pitch about the deck's +y axis
(y to port, so positive pitch puts the bow down).  ``ax`` and ``az`` are the kinematic
acceleration of the deck origin expressed in deck axes (what deck-mounted accelerometers read
with gravity removed: 0 at rest, −g in free fall); ``pitch_acc`` is the pitch angular
acceleration in rad/s².  The deck starts at rest with zero pitch; pitch rate and angle are
the exact integrals of ``pitch_acc`` (closed form for a half-sine, exact for the
piecewise-linear interpolant of a record).

Each channel is zero, an analytic half-sine, or sampled on any increasing time grid and
interpolated linearly (zero before the first sample and after the last).  A half-sine of
peak a_p and duration T has Δv = 2 a_p T / π (thesis eq. 4.5).

The same numbers are packed into the model's ``sms_mj`` numeric field and evaluated at
``d.time`` by the native passive callback (:func:`deck_state`), so the deck seen by MuJoCo
is the input itself, not a sampled copy of it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, Union

import numpy as np
from numpy.typing import ArrayLike

from sms_mj import _kernels
from sms_mj._kernels import kernel
from sms_mj import G
from sms_mj.errors import InputError

Channel = Literal["ax", "az", "pitch_acc"]
CHANNELS: tuple[Channel, ...] = ("ax", "az", "pitch_acc")
ZERO, HALF_SINE, SAMPLED = 0, 1, 2

MAGIC = 7263105.0
LAYOUT_VERSION = 1
HEADER = 24  # numeric slots before the sample arrays
BREAK_TOL = 0.01  # a breakpoint of the input (DeckExcitation.breakpoints): share of the peak's velocity change in one step


@dataclass(frozen=True)
class HalfSine:
    """Half-sine pulse a(t) = peak·sin(π (t − start)/duration) on [start, start + duration].

    peak: m/s² (or rad/s² for pitch); duration, start: s.
    """

    peak: float
    duration: float
    start: float = 0.0

    def __post_init__(self) -> None:
        if not np.isfinite(self.peak):
            raise InputError(f"peak={self.peak!r} must be finite")
        if not (np.isfinite(self.duration) and self.duration > 0):
            raise InputError(f"duration={self.duration!r} s is out of range: accepted duration > 0 s")
        if not (np.isfinite(self.start) and self.start >= 0):
            raise InputError(f"start={self.start!r} s is out of range: accepted start >= 0 s")

    @property
    def delta_v(self) -> float:
        """Velocity change 2·peak·duration/π, m/s (eq. 4.5)."""
        return 2.0 * self.peak * self.duration / math.pi

    @property
    def end(self) -> float:
        """The pulse's end, start + duration, s."""
        return self.start + self.duration

    def __call__(self, t: ArrayLike) -> np.ndarray:
        """a(t) at times ``t`` (s, any shape): m/s² (rad/s² for pitch), zero outside the pulse."""
        t = np.asarray(t, dtype=float)
        tau = t - self.start
        inside = (tau >= 0) & (tau <= self.duration)
        return np.where(inside, self.peak * np.sin(np.pi * np.clip(tau, 0, self.duration) / self.duration), 0.0)


@dataclass(frozen=True)
class Sampled:
    """A sampled channel: ``values`` (shape (n,)) on the record's common time grid."""

    values: np.ndarray


ChannelInput = Union[HalfSine, np.ndarray, None]  # a channel of DeckExcitation: a pulse, samples on ``t``, or zero


@dataclass
class DeckExcitation:
    """Deck motion: any subset of ``ax``, ``az``, ``pitch_acc`` (missing ones are zero).

    Each is a :class:`HalfSine` or, with ``t`` given (shape (n,), strictly increasing, s), an
    array of shape (n,).  ``initial_velocity`` (m/s, deck axes, (vx, vz)) only affects the
    reported absolute deck velocity: a frame moving at constant velocity is inertial, so the
    relative motion does not depend on it (drop-test mode uses it).
    """

    ax: ChannelInput = None
    az: ChannelInput = None
    pitch_acc: ChannelInput = None
    t: np.ndarray | None = None
    initial_velocity: tuple[float, float] = (0.0, 0.0)
    label: str = ""
    _packed: np.ndarray | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        if self.t is not None:
            t = np.asarray(self.t, dtype=float)
            if t.ndim != 1 or t.size < 2:
                raise InputError("record time column t must hold at least two samples")
            bad = np.flatnonzero(~np.isfinite(t))
            if bad.size:
                raise InputError(f"record time column t is not finite at sample {bad[0]}")
            nonincr = np.flatnonzero(np.diff(t) <= 0)
            if nonincr.size:
                i = nonincr[0] + 1
                raise InputError(f"record time column t is not increasing at sample {i} (t={t[i]!r} after {t[i-1]!r})")
            self.t = t
        for name in CHANNELS:
            v = getattr(self, name)
            if v is None or isinstance(v, HalfSine):
                continue
            if self.t is None:
                raise InputError(f"channel {name} is sampled but no time column t was given")
            arr = np.asarray(v, dtype=float)
            if arr.shape != self.t.shape:
                raise InputError(f"channel {name} has {arr.size} samples, the time column {self.t.size}")
            bad = np.flatnonzero(~np.isfinite(arr))
            if bad.size:
                raise InputError(f"record column {name} is not finite at sample {bad[0]}")
            setattr(self, name, arr)

    def _times(self) -> np.ndarray:
        """The time column ``t``, s (given wherever a channel is sampled: ``__post_init__``)."""
        assert self.t is not None
        return self.t

    # -- evaluation in Python (vectorised, same formulas as the native evaluator) -----------
    def evaluate(self, t: ArrayLike) -> dict[str, np.ndarray]:
        """Deck kinematics at times ``t`` (shape (n,), s).

        Returns a dict of arrays of shape (n,): ``ax``, ``az`` (m/s²), ``pitch_acc`` (rad/s²),
        ``pitch_rate`` (rad/s), ``pitch`` (rad).
        """
        packed = self.pack()
        t = np.atleast_1d(np.asarray(t, dtype=float))
        out = np.empty((t.size, 5))
        _kernels.fast(_deck_many, 20 * t.size)(packed, t, out)
        return dict(ax=out[:, 0], az=out[:, 1], pitch_acc=out[:, 2], pitch_rate=out[:, 3], pitch=out[:, 4])

    def deck_velocity(self, t: ArrayLike) -> np.ndarray:
        """Absolute deck-origin velocity (vx, vz) in deck axes at ``t``, m/s, shape (n, 2).

        Integrated with the exact half-sine integral or the trapezoid rule of the
        piecewise-linear interpolant (exact for it).  Intended for translation-only decks;
        with pitch the components are deck-axis integrals, not inertial velocities.
        """
        t = np.atleast_1d(np.asarray(t, dtype=float))
        res = np.empty((t.size, 2))
        for i, name in enumerate(("ax", "az")):
            res[:, i] = self.initial_velocity[i] + _integral(getattr(self, name), self.t, t)
        return res

    @property
    def peak_heave(self) -> float:
        """max |az| of the input, m/s²."""
        return _channel_peak(self.az, self.t)

    @property
    def duration(self) -> float:
        """Time at which the last channel ends, s."""
        ends = [0.0]
        for name in CHANNELS:
            v = getattr(self, name)
            if isinstance(v, HalfSine):
                ends.append(v.end)
            elif v is not None:
                ends.append(float(self._times()[-1]))
        return max(ends)

    @property
    def is_active(self) -> bool:
        """Whether any channel is given (a zero pulse counts as given)."""
        return any(getattr(self, n) is not None for n in CHANNELS)

    def breakpoints(self, h: float) -> np.ndarray:
        """Times (s, sorted, shape (k,)) at which the input is not smooth on the scale of a
        step h: each half-sine's start and end (its slope jumps there), and each sample of a
        sampled channel where the slope of its piecewise-linear interpolant changes by more
        than BREAK_TOL·peak/h, peak the channel's largest |value| (a jump or a kink that,
        taken inside one step h, would misplace more than BREAK_TOL of the velocity change
        the peak acceleration makes in that step), with the record's first and last sample.
        A smooth record sampled at spacing Δt has slope changes of about a·ω²·Δt, so only
        its content above ω = √(BREAK_TOL/(Δt·h)) makes breakpoints."""
        out = []
        for name in CHANNELS:
            v = getattr(self, name)
            if isinstance(v, HalfSine):
                out += [v.start, v.end]
            elif v is not None:
                t = self._times()
                peak = float(np.max(np.abs(v)))
                out += [t[0], t[-1]]
                if peak > 0 and t.size > 2:
                    slope = np.diff(v) / np.diff(t)
                    kink = np.abs(np.diff(slope))
                    out += list(t[1:-1][kink * h > BREAK_TOL * peak])
        return np.unique(np.asarray(out, dtype=float))

    def _active(self) -> dict[str, tuple[float, float]]:
        """{channel: (a, b)}: the stretch outside which each channel is exactly zero (a
        half-sine's start and end; for a sampled channel the samples before its first and
        after its last nonzero one, its linear interpolant being zero beyond them, or the
        record's ends where those samples are nonzero: zero outside the record); channels
        that are zero throughout are left out."""
        out: dict[str, tuple[float, float]] = {}
        for name in CHANNELS:
            v = getattr(self, name)
            if isinstance(v, HalfSine):
                if v.peak != 0:
                    out[name] = (v.start, v.end)
            elif v is not None:
                nz = np.flatnonzero(v != 0)
                if nz.size:
                    t = self._times()
                    out[name] = (float(t[max(nz[0] - 1, 0)]), float(t[min(nz[-1] + 1, t.size - 1)]))
        return out

    def rest_until(self) -> float:
        """The time (s, ≥ 0; inf for no input) up to which every channel is exactly zero
        (the earliest start of :meth:`_active`'s stretches)."""
        return max(min((a for a, _ in self._active().values()), default=math.inf), 0.0)

    def quiet_from(self) -> float:
        """The time (s; 0 for no input) from which the deck is at rest for good: every channel
        zero from then on (the latest end of :meth:`_active`'s stretches) and no pitch input
        at all (a pitch pulse leaves the deck turning or tilted); inf with a nonzero pitch
        input."""
        active = self._active()
        if "pitch_acc" in active:
            return math.inf
        return max((b for _, b in active.values()), default=0.0)

    def shortest_feature(self) -> float:
        """Shortest time scale of the input (pulse duration or sample spacing), s."""
        scales = []
        for name in CHANNELS:
            v = getattr(self, name)
            if isinstance(v, HalfSine):
                scales.append(v.duration)
        return min(scales) if scales else math.inf

    def pack(self) -> np.ndarray:
        """The ``sms_mj`` numeric block, shape (HEADER + 6n,)."""
        if self._packed is not None:
            return self._packed
        n = 0 if self.t is None else self.t.size
        block = np.zeros(HEADER + 6 * n)
        block[0] = MAGIC
        block[1] = LAYOUT_VERSION
        block[2] = 1.0  # gravity and deck loads on (the callback skips both when 0)
        block[3] = G
        block[4] = n
        for c, name in enumerate(CHANNELS):
            v = getattr(self, name)
            if isinstance(v, HalfSine):
                block[5 + c] = HALF_SINE
                block[8 + 3 * c: 11 + 3 * c] = (v.peak, v.duration, v.start)
            elif v is not None:
                block[5 + c] = SAMPLED
        if n:
            t = self._times()
            block[HEADER:HEADER + n] = t
            for c, name in enumerate(CHANNELS):
                v = getattr(self, name)
                if v is not None and not isinstance(v, HalfSine):
                    block[HEADER + (1 + c) * n: HEADER + (2 + c) * n] = v
            pa = block[HEADER + 3 * n: HEADER + 4 * n]
            h = np.diff(t)
            rate = _cumtrapz(t, pa)
            # exact angle of the piecewise-linear pitch acceleration
            dang = rate[:-1] * h + h * h * (pa[:-1] / 3.0 + pa[1:] / 6.0)
            ang = np.concatenate([[0.0], np.cumsum(dang)])
            # the deck is at rest before the record: pitch rate and angle start at zero
            block[HEADER + 4 * n: HEADER + 5 * n] = rate
            block[HEADER + 5 * n: HEADER + 6 * n] = ang
        self._packed = block
        return block


def _channel_peak(v: ChannelInput, t: np.ndarray | None) -> float:
    if v is None:
        return 0.0
    if isinstance(v, HalfSine):
        return abs(v.peak)
    return float(np.max(np.abs(v)))


def _cumtrapz(t: np.ndarray, v: np.ndarray) -> np.ndarray:
    """∫ v dt from t[0] at every sample, exact for the piecewise-linear interpolant; shape (n,)."""
    return np.concatenate([[0.0], np.cumsum(0.5 * np.diff(t) * (v[:-1] + v[1:]))])


def _integral(v: ChannelInput, tgrid: np.ndarray | None, t: np.ndarray) -> np.ndarray:
    if v is None:
        return np.zeros_like(t)
    if isinstance(v, HalfSine):
        tau = np.clip(t - v.start, 0.0, v.duration)
        return v.peak * v.duration / math.pi * (1.0 - np.cos(math.pi * tau / v.duration))
    assert tgrid is not None  # a sampled channel has its time column
    cum = _cumtrapz(tgrid, v)
    vi = np.interp(t, tgrid, v, left=0.0, right=0.0)
    k = np.clip(np.searchsorted(tgrid, t, side="right") - 1, 0, tgrid.size - 1)
    part = cum[k] + 0.5 * (t - tgrid[k]) * (v[k] + vi)
    part = np.where(t < tgrid[0], 0.0, part)
    return np.where(t >= tgrid[-1], cum[-1], part)


def half_sine_deck(*, peak: float, duration: float, channel: Channel = "az", start: float = 0.0) -> DeckExcitation:
    """A deck excitation with one half-sine channel (peak in m/s², duration in s)."""
    if channel not in CHANNELS:
        raise InputError(f"channel={channel!r}: accepted {CHANNELS}")
    kw: dict[str, Any] = {channel: HalfSine(peak, duration, start)}
    return DeckExcitation(**kw)


def drop_test_deck(pulse: HalfSine) -> DeckExcitation:
    """Drop-test mode (appendix F.1): the seat falls at −Δv with its deck, the deck is stopped
    by the heave pulse and stays at rest afterwards."""
    return DeckExcitation(az=pulse, initial_velocity=(0.0, -pulse.delta_v), label="drop")


# ---- native evaluator (shared by the passive callback and DeckExcitation.evaluate) -----------

@kernel(inline=True)
def _half_sine(peak, dur, start, t):
    tau = t - start
    if tau < 0.0 or tau > dur:
        return 0.0
    return peak * math.sin(math.pi * tau / dur)


@kernel
def _find(tg, n, t):
    lo, hi = 0, n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if tg[mid] <= t:
            lo = mid
        else:
            hi = mid
    return lo


@kernel
def deck_state(num, t):
    """(ax, az, pitch_acc, pitch_rate, pitch) at time t from a packed block ``num``."""
    res = np.zeros(5)
    _state_into(num, t, res, -1)
    return res


@kernel(inline=True)
def _state_into(num, t, res, guess):
    """Write the deck state at time t into ``res`` (5,), zero beforehand; returns the sample
    interval k used.  guess: the interval of an earlier, smaller t (walked forward from), or
    −1 (a bisection)."""
    n = int(num[4])
    k = 0
    inside = False
    if n > 0:
        t0 = num[HEADER]
        tn = num[HEADER + n - 1]
        inside = t0 <= t <= tn
        if inside:
            if guess >= 0 and num[HEADER + guess] <= t:
                k = guess
                while k < n - 2 and num[HEADER + k + 1] <= t:
                    k += 1
            else:
                k = _find(num[HEADER:HEADER + n], n, t)
            if k >= n - 1:
                k = n - 2
    for c in range(3):
        typ = num[5 + c]
        if typ == HALF_SINE:
            res[c] = _half_sine(num[8 + 3 * c], num[9 + 3 * c], num[10 + 3 * c], t)
        elif typ == SAMPLED and inside:
            base = HEADER + (1 + c) * n
            tk = num[HEADER + k]
            h = num[HEADER + k + 1] - tk
            s = (t - tk) / h
            res[c] = num[base + k] * (1.0 - s) + num[base + k + 1] * s
    typ = num[7]
    if typ == HALF_SINE:
        peak, dur, start = num[14], num[15], num[16]
        tau = t - start
        if tau <= 0.0:
            pass
        elif tau < dur:
            res[3] = peak * dur / math.pi * (1.0 - math.cos(math.pi * tau / dur))
            res[4] = peak * dur / math.pi * (tau - dur / math.pi * math.sin(math.pi * tau / dur))
        else:
            we = 2.0 * peak * dur / math.pi
            res[3] = we
            res[4] = peak * dur * dur / math.pi + we * (tau - dur)
    elif typ == SAMPLED and n > 0:
        pa = HEADER + 3 * n
        pr = HEADER + 4 * n
        pg = HEADER + 5 * n
        if t >= num[HEADER + n - 1]:
            tau = t - num[HEADER + n - 1]
            res[3] = num[pr + n - 1]
            res[4] = num[pg + n - 1] + num[pr + n - 1] * tau
        elif inside:
            tk = num[HEADER + k]
            h = num[HEADER + k + 1] - tk
            tau = t - tk
            a0 = num[pa + k]
            slope = (num[pa + k + 1] - a0) / h
            res[3] = num[pr + k] + a0 * tau + 0.5 * slope * tau * tau
            res[4] = num[pg + k] + num[pr + k] * tau + 0.5 * a0 * tau * tau + slope * tau ** 3 / 6.0
    return k


@kernel
def _deck_many(num, t, out):
    """out[i] = the deck state at t[i] (a walk through the samples where t increases)."""
    k = -1
    for i in range(t.size):
        out[i, :] = 0.0
        k = _state_into(num, t[i], out[i], k if i > 0 and t[i] >= t[i - 1] else -1)


def read_record(path: str | Path, *, units: Literal["si", "g"] = "si") -> DeckExcitation:
    """Read a deck record CSV: header line, column ``t`` (s) and any of ``ax``, ``az``
    (m/s², or g with ``units="g"``), ``pitch_acc`` (rad/s², never scaled).

    Returns a :class:`DeckExcitation`.  Raises :class:`InputError` naming the file, line and
    column for unknown columns, non-numbers, NaN/inf and non-increasing time.
    """
    from sms_mj.records import read_time_table

    path = Path(path)
    _, cols = read_time_table(path, units=units, accepted_text=", ".join(CHANNELS),
                              accept=lambda h: True if h in CHANNELS else None)
    scale = G if units == "g" else 1.0
    kw = {c: cols[c] * (scale if c != "pitch_acc" else 1.0) for c in CHANNELS if c in cols}
    return DeckExcitation(t=cols["t"], label=path.stem, **kw)
