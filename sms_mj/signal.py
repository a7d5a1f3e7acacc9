"""Signals sampled at a uniform rate: the project's one low-pass filter (zero-phase
Butterworth: the run outputs at 10 Hz, the peaks of the injury metrics, the impact
segmentation), causal second-order-section filtering, resampling and index windows.

Neutral: numpy only (scipy is imported by :func:`resample` alone, when it runs; the
recurrences are kernels, compiled by numba where the work asks for it, :mod:`sms_mj._kernels`),
so that the engine, the injury metrics and the waves share it at no start-up cost.
"""
from __future__ import annotations

import functools
from collections.abc import Iterable, Sequence
from fractions import Fraction

import numpy as np
from numpy.typing import ArrayLike

from sms_mj import _kernels
from sms_mj._kernels import kernel
from sms_mj.errors import InputError


LOWPASS_MIN_HZ = 0.1  # Hz: below the slowest motion the project filters for (wave encounters, 0.4 Hz of Wk);
# far below it the Butterworth design by the bilinear transform loses its precision


def lowpass(x: ArrayLike, *, fs: float, cutoff_hz: float, order: int = 4, axis: int = 0) -> np.ndarray:
    """Zero-phase (forward–backward) Butterworth low-pass of ``x`` along ``axis``.

    fs: sampling rate, Hz; cutoff_hz: −3 dB frequency of one pass, Hz (the forward–backward
    pair has −6 dB there); order: of one pass.  Returns an array of the shape of ``x``.
    """
    if not (np.isfinite(cutoff_hz) and LOWPASS_MIN_HZ <= cutoff_hz < 0.5 * fs):
        raise InputError(f"lowpass_hz {cutoff_hz!r} is out of range: accepted {LOWPASS_MIN_HZ:g} ≤ lowpass_hz < "
                         f"{0.5 * fs:g} Hz (Nyquist, half the sampling rate)")
    sos, zi = _butter(int(order), float(cutoff_hz), float(fs))
    return _sosfiltfilt(sos, zi, x, axis=axis)


def butter_sos(order: int, cutoff_hz: float, fs: float) -> np.ndarray:
    """Digital Butterworth low-pass of ``order`` with −3 dB at ``cutoff_hz`` (Hz, below fs/2)
    for sampling rate ``fs`` (Hz), as second-order sections (sections, 6): b0 b1 b2 1 a1 a2.

    The analog prototype's poles −exp(iπm/2N), m = −N+1, −N+3, …, N−1, scaled to the cut-off
    pre-warped by the bilinear transform (ω = 4·tan(π·fc/fs) on the half-sample scale), mapped
    by z = (4 + s)/(4 − s); the N zeros lie at z = −1 and the gain k = ω^N/∏(4 − s) gives unit
    gain at DC.  Poles and zeros are paired into sections as scipy's ``zpk2sos`` pairs them
    ("nearest": the pole closest to the unit circle, with its conjugate, takes the nearest
    zeros and the last section; an odd order gets one pole and one zero at the origin), and
    ``k`` multiplies the first section's numerator, so that the result is scipy's
    ``butter(order, cutoff_hz, fs=fs, output="sos")``.
    """
    n = int(order)
    if n < 1 or not 0.0 < cutoff_hz < 0.5 * fs:
        raise ValueError(f"a Butterworth low-pass needs order ≥ 1 and 0 < cutoff_hz < fs/2 "
                         f"(got order {order}, cutoff_hz {cutoff_hz}, fs {fs})")
    wn = float(cutoff_hz) / (float(fs) / 2)
    warped = 2 * 2.0 * np.tan(np.pi * wn / 2.0)
    s = warped * -np.exp(1j * np.pi * np.arange(-n + 1, n, 2, dtype=float) / (2 * n))
    k = warped ** n * np.real(np.prod(4.0 - np.array([])) / np.prod(4.0 - s))
    p = (4.0 + s) / (4.0 - s)
    z = -np.ones(n)
    if n % 2:  # one pole and one zero at the origin fill the odd section
        p = np.concatenate((p, [0.0]))
        z = np.concatenate((z, [0.0]))
    p = np.concatenate((p[p.imag > 0], p[p.imag == 0].real))  # one of each conjugate pair, then the real poles
    sos = np.zeros(((n + 1) // 2, 6))
    for si in range(sos.shape[0] - 1, -1, -1):  # the poles closest to the unit circle last
        i = int(np.argmin(np.abs(1 - np.abs(p))))
        p1, p = p[i], np.delete(p, i)
        real = p.imag == 0
        if p1.imag == 0 and not real.any():  # the last real pole: with its nearest zero and the origin
            j = int(np.argsort(np.abs(z - p1))[0])
            b, a = [z[j], 0.0], [p1.real, 0.0]
            z = np.delete(z, j)
        else:
            if p1.imag == 0:  # two real poles: the other is the remaining one closest to the unit circle
                cand = np.flatnonzero(real)
                j = int(cand[np.argmin(np.abs(1 - np.abs(p[cand])))])
                a, p = [p1.real, p[j].real], np.delete(p, j)
            else:
                a = [p1, np.conj(p1)]
            b = []
            for _ in range(2):
                if z.size:
                    j = int(np.argsort(np.abs(z - p1))[0])
                    b.append(z[j])
                    z = np.delete(z, j)
        sos[si, 3 - len(b) - 1:3] = _poly(b)
        sos[si, 3:] = _poly(a)
    sos[0, :3] *= k
    return sos


def _poly(roots: Sequence[complex]) -> np.ndarray:
    """Coefficients (leading 1) of the monic polynomial with ``roots`` (real, or one conjugate
    pair, whose coefficients are real), by repeated convolution as ``numpy.poly``."""
    c = np.ones(1, dtype=complex if any(np.iscomplexobj(r) for r in roots) else float)
    for r in roots:
        c = np.convolve(c, np.array([1.0, -r], dtype=c.dtype))
    return c.real


def sosfilt_zi(sos: ArrayLike) -> np.ndarray:
    """Initial conditions (sections, 2) of the direct form II transposed states for the steady
    state of a unit step (scipy's ``sosfilt_zi``): each section's states solve z = A·z + B for
    its companion matrix A, scaled by the DC gain of the sections before it."""
    sos = np.asarray(sos, dtype=float)
    zi = np.empty((sos.shape[0], 2))
    scale = 1.0
    for q in range(sos.shape[0]):
        b, a = sos[q, :3] / sos[q, 3], sos[q, 3:] / sos[q, 3]
        i_minus_a = np.array([[1.0 + a[1], -1.0], [a[2], 1.0]])
        zi[q] = scale * np.linalg.solve(i_minus_a, b[1:] - a[1:] * b[0])
        scale *= np.sum(sos[q, :3]) / np.sum(sos[q, 3:])
    return zi


@functools.lru_cache(maxsize=64)
def _butter(order: int, cutoff_hz: float, fs: float) -> tuple[np.ndarray, np.ndarray]:
    """The low-pass's second-order sections and their step steady state ``sosfilt_zi``, read
    only (a sweep filters every window at one rate)."""
    sos = butter_sos(order, cutoff_hz, fs)
    zi = sosfilt_zi(sos)
    sos.flags.writeable = False
    zi.flags.writeable = False
    return sos, zi


def _sosfiltfilt(sos: np.ndarray, zi: np.ndarray, x: ArrayLike, *, axis: int = 0) -> np.ndarray:
    """scipy's ``sosfiltfilt(sos, x, axis=axis)`` (its default odd padding of 3·ntaps samples
    and its initial conditions, the steady state ``zi`` = ``sosfilt_zi(sos)`` of a step,
    scaled by the end values) with ``zi`` given, so that it is computed once per filter."""
    x = np.moveaxis(np.asarray(x, dtype=float), axis, 0)
    ntaps = 2 * sos.shape[0] + 1 - min(int((sos[:, 2] == 0).sum()), int((sos[:, 5] == 0).sum()))
    edge = 3 * ntaps
    if x.shape[0] <= edge:
        raise ValueError(f"the input along axis {axis} needs more than {edge} samples for the zero-phase filter")
    ext = np.concatenate([2 * x[:1] - x[edge:0:-1], x, 2 * x[-1:] - x[-2:-edge - 2:-1]])
    y = np.ascontiguousarray(ext.reshape(ext.shape[0], -1).T)  # (signals, samples)
    run = _kernels.fast(_sosfilt_zi, 2 * y.size * sos.shape[0])
    run(sos, y, zi, False)
    run(sos, y, zi, True)
    return np.moveaxis(y.T.reshape(ext.shape)[edge:-edge], 0, axis)


def sosfilt(sos: ArrayLike, x: ArrayLike) -> np.ndarray:
    """scipy's ``sosfilt(sos, x)`` of a 1-D signal ``x`` from rest (zero initial conditions):
    the same direct form II transposed recurrence, compiled.  Returns a new (n,) array."""
    y = np.array(x, dtype=float, ndmin=1).reshape(1, -1)
    sos = np.ascontiguousarray(sos, dtype=float)
    _kernels.fast(_sosfilt_zi, y.size * sos.shape[0])(sos, y, np.zeros((sos.shape[0], 2)), False)
    return y[0]


@kernel
def _sosfilt_zi(sos, y, zi, backward):
    """scipy's ``sosfilt`` in place along each row of ``y`` (signals, samples), forward or
    backward, from the initial conditions ``zi`` (sections, 2) scaled by the row's first
    sample in that direction (direct form II transposed, a0 = 1, as scipy computes it)."""
    ns, n = y.shape
    if n == 0:  # nothing to filter (and no first sample to scale the initial conditions by)
        return
    z = np.empty((sos.shape[0], 2))
    for r in range(ns):
        k0 = n - 1 if backward else 0
        step = -1 if backward else 1
        for q in range(sos.shape[0]):
            z[q, 0] = zi[q, 0] * y[r, k0]
            z[q, 1] = zi[q, 1] * y[r, k0]
        k = k0
        for _ in range(n):
            xc = y[r, k]
            for q in range(sos.shape[0]):
                xn = sos[q, 0] * xc + z[q, 0]
                z[q, 0] = sos[q, 1] * xc - sos[q, 4] * xn + z[q, 1]
                z[q, 1] = sos[q, 2] * xc - sos[q, 5] * xn
                xc = xn
            y[r, k] = xc
            k += step


def resample(x: np.ndarray | Sequence[float], fs_in: float, fs_out: float, *, cutoff_hz: float | None = None,
             order: int = 4) -> np.ndarray:
    """Anti-alias low-pass and resample a uniform series.

    x: (n,) signal sampled at fs_in (Hz).  Returns (m,) at fs_out.  A rational ratio
    p/q (denominator ≤ 1000) uses polyphase FIR resampling (scipy's ``resample_poly``, its
    filter the anti-alias filter); otherwise a zero-phase Butterworth of ``order`` at
    ``cutoff_hz`` (default 0.4·fs_out; none where that is at or above fs_in/2) is followed
    by cubic-spline interpolation.
    """
    if fs_in <= 0 or fs_out <= 0:
        raise InputError(f"sampling rates must be positive (got {fs_in}, {fs_out})")
    ratio = Fraction(fs_out / fs_in).limit_denominator(1000)
    if abs(float(ratio) - fs_out / fs_in) < 1e-9 * fs_out / fs_in:
        if ratio == 1:
            return np.asarray(x, dtype=float).copy()
        from scipy.signal import resample_poly

        return resample_poly(x, ratio.numerator, ratio.denominator, padtype="line")
    fc = cutoff_hz or 0.4 * fs_out
    if fc < 0.5 * fs_in:
        sos, zi = _butter(int(order), float(fc), float(fs_in))
        x = _sosfiltfilt(sos, zi, x)
    from scipy.interpolate import CubicSpline

    t_in = np.arange(len(x)) / fs_in
    t_out = np.arange(int(np.floor(t_in[-1] * fs_out)) + 1) / fs_out
    return CubicSpline(t_in, x)(t_out)


def windows_from_times(t: np.ndarray, spans: Iterable[tuple[float, float]],
                       label: str = "impacts") -> list[tuple[int, int]]:
    """Index windows for (t0, t1) spans in s.  t: (n,) s.  Refuses empty or outside spans."""
    out = []
    for t0, t1 in spans:
        if not t1 > t0:
            raise InputError(f"{label}: window {t0:g}:{t1:g} s is empty; give start:end with end > start")
        if t1 < t[0] or t0 > t[-1]:
            raise InputError(f"{label}: window {t0:g}:{t1:g} s lies outside the record ({t[0]:g}–{t[-1]:g} s)")
        i0, i1 = np.searchsorted(t, [t0, t1])
        out.append((int(i0), int(max(i1, i0 + 1))))
    return out


PEAK_FILTER_HZ = 10.0  # Hz, the thesis' rigid-body filter of seat peaks and transmissibility (sms_mj.injury.conventions)
PEAK_FILTER_ORDER = 4  # of one pass (the forward–backward pair doubles it)


def peak_filter_hz(fs: float) -> float | None:
    """The cut-off used for peaks of a signal sampled at ``fs`` Hz: :data:`PEAK_FILTER_HZ`,
    or None where the sampling is too slow to filter at it (fs ≤ 2·10 Hz)."""
    return PEAK_FILTER_HZ if fs > 2.0 * PEAK_FILTER_HZ else None


def peak_signal(x: ArrayLike, fs: float, *, axis: int = 0,
                filtered_hz: float | None = None) -> tuple[np.ndarray, float | None]:
    """``x`` (m/s², sampled at ``fs`` Hz) as seat peaks are read (the table of
    :mod:`sms_mj.injury.conventions`): through the 10 Hz zero-phase low-pass, or unchanged
    where :func:`peak_filter_hz` is None.  ``filtered_hz``: the run's own low-pass, where ``x``
    is already filtered (returned unchanged, that filter named).  Returns (array of the shape
    of ``x``, the cut-off in Hz or None)."""
    x = np.asarray(x, float)
    if filtered_hz:
        return x, filtered_hz
    cut = peak_filter_hz(fs)
    if cut is None or x.shape[axis] < 16:  # too short for the forward–backward pass: unchanged
        return x, None
    return lowpass(x, fs=fs, cutoff_hz=cut, order=PEAK_FILTER_ORDER, axis=axis), cut
