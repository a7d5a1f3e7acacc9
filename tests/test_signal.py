"""The neutral signal module against scipy.signal: the numpy Butterworth design and its step
initial conditions, the compiled zero-phase and causal filters, the index windows; and what it
imports."""
import subprocess
import sys

import numpy as np
import pytest
from scipy import signal

from sms_mj.errors import InputError
from sms_mj.signal import _butter, butter_sos, lowpass, sosfilt, sosfilt_zi, windows_from_times

ENGINE_RATES = (1000.0, 2000.0, 4000.0, 4800.0, 1e4, 2e4)  # Hz: the run outputs (steps of 1 ms to 50 µs)
RATES = (160.0, 500.0) + ENGINE_RATES


@pytest.mark.parametrize("order", range(1, 9))
def test_butter_design_is_scipys(order):
    """Sections and their ``sosfilt_zi`` equal scipy's ``butter(..., output="sos")`` and
    ``sosfilt_zi`` (odd orders included, with their first-order section padded by the origin)
    over cut-offs from 0.1 Hz to near Nyquist."""
    for fs in RATES:
        for fc in (0.1, 2.0, 10.0, 40.0, 0.25 * fs, 0.45 * fs):
            want = signal.butter(order, fc, fs=fs, output="sos")
            got = butter_sos(order, fc, fs)
            assert got.shape == want.shape
            assert np.max(np.abs(got - want)) <= 1e-12 * np.max(np.abs(want)), (order, fc, fs)
            zi = signal.sosfilt_zi(want)
            assert np.max(np.abs(sosfilt_zi(got) - zi)) <= 1e-12 * max(1.0, np.max(np.abs(zi))), (order, fc, fs)


def test_butter_design_refuses_what_it_cannot_design():
    for order, fc, fs in ((0, 10.0, 1000.0), (4, 0.0, 1000.0), (4, 500.0, 1000.0)):
        with pytest.raises(ValueError, match="Butterworth low-pass needs"):
            butter_sos(order, fc, fs)


@pytest.mark.parametrize("fs", ENGINE_RATES)
@pytest.mark.parametrize("order,fc", [(4, 10.0), (2, 5.0), (3, 20.0), (6, 100.0), (1, 0.5)])
def test_lowpass_is_scipys_sosfiltfilt_at_the_engine_rates(fs, order, fc):
    """The whole zero-phase filter (numpy design, compiled forward–backward pass) is
    ``sosfiltfilt(butter(order, fc, fs=fs, output="sos"), x)`` to 1e-9 of the signal's scale,
    the default 10 Hz 4th order included."""
    rng = np.random.default_rng(int(fs) + order)
    x = rng.normal(size=int(0.5 * fs)).cumsum() + 50.0 * np.sin(2 * np.pi * 3.0 * np.arange(int(0.5 * fs)) / fs)
    want = signal.sosfiltfilt(signal.butter(order, fc, fs=fs, output="sos"), x)
    got = lowpass(x, fs=fs, cutoff_hz=fc, order=order)
    assert np.max(np.abs(got - want)) <= 1e-9 * np.max(np.abs(x))


def test_lowpass_is_scipys_sosfiltfilt():
    """The low-pass with its initial conditions computed once is scipy's ``sosfiltfilt``
    (default odd padding), along either axis of a 2-D signal and for orders 2 and 4; the
    cached design is read only."""
    rng = np.random.default_rng(5)
    x = rng.normal(size=(3000, 3)).cumsum(axis=0)
    for order in (2, 4):
        sos = signal.butter(order, 10.0, fs=4800.0, output="sos")
        for axis, arr in ((0, x), (1, x.T)):
            want = signal.sosfiltfilt(sos, arr, axis=axis)
            got = lowpass(arr, fs=4800.0, cutoff_hz=10.0, order=order, axis=axis)
            assert got.shape == arr.shape
            assert np.max(np.abs(got - want)) < 1e-12 * np.max(np.abs(want))
    with pytest.raises(ValueError):
        _butter(4, 10.0, 4800.0)[0][0, 0] = 1.0
    with pytest.raises(InputError, match="lowpass_hz 0.05 is out of range"):
        lowpass(x, fs=4800.0, cutoff_hz=0.05)


def test_sosfilt_is_scipys_sosfilt():
    """The compiled causal filter from rest is scipy's ``sosfilt`` on the ISO 2631-1
    weightings' sections (band-pass, several sections) and a Butterworth low-pass."""
    from sms_mj.injury.weighting import weighting_sos

    x = np.random.default_rng(6).normal(size=5000)
    for sos in (weighting_sos("Wk", 2000.0), weighting_sos("Wd", 2000.0), signal.butter(6, 40.0, fs=2000.0, output="sos")):
        want = signal.sosfilt(sos, x)
        assert np.max(np.abs(sosfilt(sos, x) - want)) <= 1e-12 * np.max(np.abs(want))
    assert sosfilt(sos, np.zeros(0)).shape == (0,)  # an empty signal: nothing read past its end


def test_windows_from_times():
    t = np.arange(0.0, 2.0, 0.01)
    assert windows_from_times(t, [(0.5, 1.0), (1.5, 1.5001)]) == [(50, 100), (150, 151)]
    with pytest.raises(InputError, match="impacts: window 1:0.5 s is empty"):
        windows_from_times(t, [(1.0, 0.5)])
    with pytest.raises(InputError, match="lies outside the record"):
        windows_from_times(t, [(3.0, 4.0)], label="impacts")


def test_imports_only_numpy():
    """The module loads nothing of the project but its errors and the kernel marker, and
    neither scipy, numba nor MuJoCo; a short low-pass runs in Python without loading numba."""
    code = ("import sys, numpy as np, sms_mj.signal as s; s.lowpass(np.sin(np.arange(500.0)), fs=1000.0, cutoff_hz=10.0); "
            "print(' '.join(sorted(m for m in sys.modules "
            "if m.startswith(('sms_mj', 'scipy', 'numba', 'mujoco')))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["sms_mj", "sms_mj._kernels", "sms_mj.errors", "sms_mj.signal"]


def test_python_and_compiled_filters_agree():
    """The recurrence run uncompiled (a short signal in a process without numba) and compiled
    give the same samples (the same operations in the same order)."""
    from sms_mj import _kernels
    from sms_mj.signal import _butter, _sosfilt_zi

    sos, zi = _butter(4, 10.0, 1000.0)
    y = np.random.default_rng(3).normal(size=(3, 400))
    py_func = getattr(_sosfilt_zi, "py_func", _sosfilt_zi)
    a, b = y.copy(), y.copy()
    py_func(sos, a, zi, True)
    _kernels.dispatcher(py_func)(sos, b, zi, True)
    assert np.max(np.abs(a - b)) <= 1e-12 * np.max(np.abs(b))
    assert not np.array_equal(a, y)
