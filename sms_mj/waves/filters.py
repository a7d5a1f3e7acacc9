"""The one low-pass filter of the project: zero-phase Butterworth (the thesis filters its
outputs at 10 Hz and 5 Hz; the impact segmentation conditions deck records with it)."""
from __future__ import annotations

import functools

import numpy as np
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
    return signal.sosfiltfilt(_butter(int(order), float(cutoff_hz), float(fs)).copy(), x, axis=axis)


@functools.lru_cache(maxsize=64)
def _butter(order, cutoff_hz, fs):
    """The low-pass's second-order sections (a sweep filters every window at one rate)."""
    return signal.butter(order, cutoff_hz, btype="low", fs=fs, output="sos")
