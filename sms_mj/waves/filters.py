"""The one low-pass filter of the project: zero-phase Butterworth (the thesis filters its
outputs at 10 Hz and 5 Hz; the impact segmentation conditions deck records with it)."""
from __future__ import annotations

import functools

import numpy as np
from numba import njit
from scipy import signal

from sms_mj.errors import InputError


LOWPASS_MIN_HZ = 0.1  # Hz: below the slowest motion the project filters for (wave encounters, 0.4 Hz of Wk);
# far below it the Butterworth design by the bilinear transform loses its precision


def lowpass(x, *, fs, cutoff_hz, order=4, axis=0):
    """Zero-phase (forward–backward) Butterworth low-pass of ``x`` along ``axis``.

    fs: sampling rate, Hz; cutoff_hz: −3 dB frequency of one pass, Hz (the forward–backward
    pair has −6 dB there); order: of one pass.  Returns an array of the shape of ``x``.
    """
    if not (np.isfinite(cutoff_hz) and LOWPASS_MIN_HZ <= cutoff_hz < 0.5 * fs):
        raise InputError(f"lowpass_hz {cutoff_hz!r} is out of range: accepted {LOWPASS_MIN_HZ:g} ≤ lowpass_hz < "
                         f"{0.5 * fs:g} Hz (Nyquist, half the sampling rate)")
    sos, zi = _butter(int(order), float(cutoff_hz), float(fs))
    return _sosfiltfilt(sos, zi, x, axis=axis)


def _sosfiltfilt(sos, zi, x, *, axis=0):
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
    _sosfilt_zi(sos, y, zi, False)
    _sosfilt_zi(sos, y, zi, True)
    return np.moveaxis(y.T.reshape(ext.shape)[edge:-edge], 0, axis)


def sosfilt(sos, x):
    """scipy's ``sosfilt(sos, x)`` of a 1-D signal ``x`` from rest (zero initial conditions):
    the same direct form II transposed recurrence, compiled.  Returns a new (n,) array."""
    y = np.array(x, dtype=float, ndmin=1).reshape(1, -1)
    sos = np.ascontiguousarray(sos, dtype=float)
    _sosfilt_zi(sos, y, np.zeros((sos.shape[0], 2)), False)
    return y[0]


@njit(cache=True)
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


@functools.lru_cache(maxsize=64)
def _butter(order, cutoff_hz, fs):
    """The low-pass's second-order sections and their step steady state ``sosfilt_zi``, read
    only (a sweep filters every window at one rate)."""
    sos = signal.butter(order, cutoff_hz, btype="low", fs=fs, output="sos")
    zi = signal.sosfilt_zi(sos)
    sos.flags.writeable = False
    zi.flags.writeable = False
    return sos, zi
