"""The one low-pass filter of the project: zero-phase Butterworth (the thesis filters its
outputs at 10 Hz and 5 Hz; the impact segmentation conditions deck records with it)."""
from __future__ import annotations

import numpy as np
from scipy import signal

from sms_mj.errors import InputError


def lowpass(x, *, fs, cutoff_hz, order=4, axis=0):
    """Zero-phase (forward–backward) Butterworth low-pass of ``x`` along ``axis``.

    fs: sampling rate, Hz; cutoff_hz: −3 dB frequency of one pass, Hz (the forward–backward
    pair has −6 dB there); order: of one pass.  Returns an array of the shape of ``x``.
    """
    if not (np.isfinite(cutoff_hz) and 0 < cutoff_hz < 0.5 * fs):
        raise InputError(f"lowpass_hz {cutoff_hz!r} is out of range: accepted 0 < lowpass_hz < {0.5 * fs:g} Hz "
                         "(Nyquist, half the sampling rate)")
    sos = signal.butter(order, cutoff_hz, btype="low", fs=fs, output="sos")
    return signal.sosfiltfilt(sos, x, axis=axis)
