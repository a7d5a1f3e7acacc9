"""Pulses (eq. 4.5, table 4.5), composite pulse, and impact segmentation (section 4.3.1)
against closed forms on synthetic records."""
import math

import numpy as np
import pytest

from sms_mj import G
from sms_mj.errors import InputError
from sms_mj.waves import impacts as wi
from sms_mj.waves.filters import lowpass
from sms_mj.waves.pulses import DESIGN_PULSES, composite_pulse, halfsine_dv

TABLE_4_5_DV = (1.249, 3.747, 3.747, 7.494, 7.807, 7.494, 6.558, 4.996)
TABLE_4_1 = ((2.257, 226.667, 3.195), (1.831, 91.667, 1.048), (2.291, 93.333, 1.335))  # peak g, ms, Δv half-sine


def test_design_pulses_table_4_5():
    for (pk, ms), dv in zip(DESIGN_PULSES, TABLE_4_5_DV):
        assert halfsine_dv(pk * 9.81, ms / 1000) == pytest.approx(dv, abs=6e-4)  # the thesis uses g = 9.81


def test_table_4_1_halfsine_column_is_eq_4_5():
    for pk, ms, dv in TABLE_4_1:
        assert halfsine_dv(pk * 9.81, ms / 1000) == pytest.approx(dv, abs=1.5e-3)


def test_composite_pulse_balances_velocity():
    t = np.arange(-2.0, 2.0, 1e-5)
    a, t_ff = composite_pulse(t, peak=4 * G, duration=0.2, a_lift=0.5 * G, t_lift=0.3)
    assert float(np.sum(a) * 1e-5) == pytest.approx(0.0, abs=2e-4)
    assert t_ff == pytest.approx((halfsine_dv(4 * G, 0.2) + 0.5 * 0.5 * G * 0.3) / G)
    assert a[np.searchsorted(t, -0.01)] == pytest.approx(-G)


def synthetic(peak_g=3.0, T=0.2, t0=1.0, fs=5000.0, lift=0.5):
    t = np.arange(0, 3.0, 1 / fs)
    az, _ = composite_pulse(t, peak=peak_g * G, duration=T, a_lift=lift * G, t_lift=0.3, start=t0)
    return t, az


def test_segment_one_g_rule_closed_form():
    """Start at the velocity minimum (a crosses 0 upward: t0); end where the half-sine falls
    to 1 g: s_e = T − (T/π) asin(g/A); Δv = (A T/π)(1 − cos(π s_e/T))."""
    A, T, t0 = 3.0 * G, 0.2, 1.0
    t, az = synthetic()
    (im,) = wi.segment(t, az)
    s_e = T - T / math.pi * math.asin(G / A)
    assert im["t_start"] == pytest.approx(t0, abs=1e-9)
    assert im["t_end"] == pytest.approx(t0 + s_e, abs=2e-6)
    dv = A * T / math.pi * (1 - math.cos(math.pi * s_e / T))
    assert im["dv_m_s"] == pytest.approx(dv, rel=1e-6)
    assert im["halfsine_dv_error_pct"] == pytest.approx(100 * (2 * A * s_e / math.pi - dv) / dv, rel=1e-5)
    assert im["peak_g"] == pytest.approx(3.0, rel=1e-6)


def test_segment_dv_match_recovers_the_pulse():
    """The root of 2 a_p T/π − ∫a is the pulse's own end, to within the sample interval that
    holds the step to the lift phase (0.2 ms at 5 kHz)."""
    t, az = synthetic(peak_g=2.257, T=0.226667)
    (im,) = wi.segment(t, az, end="dv-match")
    assert im["duration_ms"] == pytest.approx(226.667, abs=0.2 * 0.2)
    assert abs(im["halfsine_dv_error_pct"]) < 0.01


def test_fore_aft_cue_ends_the_impact_earlier():
    t, az = synthetic()
    ax = np.where((t >= 1.0) & (t <= 1.1), -2 * G * np.sin(np.pi * (t - 1.0) / 0.1), 0.0)
    (im,) = wi.segment(t, az, ax=ax)
    assert im["end_cue"] == "fore-aft"
    # |a_x| decays to 10 % of its extreme at sin(π s/0.1) = 0.1 on the falling side
    assert im["t_end"] == pytest.approx(1.0 + 0.1 - 0.1 / math.pi * math.asin(0.1), abs=2e-4)


def test_conditioning():
    fs = 1000.0
    t = np.arange(0, 2, 1 / fs)
    x = np.sin(2 * np.pi * 2 * t) + 0.5 * np.sin(2 * np.pi * 150 * t)
    y = lowpass(x, fs=fs, cutoff_hz=20.0)
    assert np.max(np.abs(y[200:-200] - np.sin(2 * np.pi * 2 * t[200:-200]))) < 1e-3
    assert wi.moving_average(np.array([0.0, 3.0, 0.0, 3.0, 0.0]), 3)[1:4] == pytest.approx([1, 2, 1])
    f, A = wi.spectrum(x, fs)
    assert f[np.argmax(A)] == pytest.approx(2.0, abs=0.5)
    with pytest.raises(InputError, match="lowpass_hz 600"):
        lowpass(x, fs=fs, cutoff_hz=600)
    with pytest.raises(InputError, match="moving_average 4"):
        wi.moving_average(x, 4)
