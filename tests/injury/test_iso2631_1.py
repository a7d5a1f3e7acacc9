"""ISO 2631-1 metrics against closed forms for sinusoids (eq. 3.1–3.7) and the EU
Directive 2002/44/EC values; weighting gains from ISO 2631-1 table 3."""
import math

import numpy as np
import pytest

from sms_mj.errors import InputError
from sms_mj.injury import iso2631_1
from sms_mj.injury.records import SeatRecord

WK_5HZ, WD_2HZ = 1.039, 0.890  # ISO 2631-1 table 3 (× 1000 printed)


def sine_record(fs=1000.0, T=60.0, f=5.0, amp=1.0, axis="az"):
    t = np.arange(0, T, 1 / fs)
    return SeatRecord(t, {axis: amp * np.sin(2 * np.pi * f * t)})


def test_sine_rms_vdv_mtvv_crest():
    """Weighted sine A_w sin ωt: a_w = A_w/√2, VDV = A_w (3T/8)^¼ (∫ sin⁴ = 3T/8),
    MTVV = a_w, CF = √2, VDV/(a_w T^¼) = √2 (3/8)^¼ (eq. 3.7)."""
    amp, T = 2.0, 60.0
    rec = sine_record(T=T, amp=amp)
    m = iso2631_1.axis_metrics(rec.channels["az"], rec.fs, "Wk")
    aw_amp = amp * WK_5HZ
    # measured: a_w 6.1e-4, VDV 4.6e-4 (table 3's gain is printed to 4 digits: ±4.8e-4 of
    # 1.039), MTVV 2.4e-3 and MTVV/a_w 3.0e-3 (the abrupt start's transient in the first 1 s
    # window), VDV ratio 1.5e-4.  Demanded: 2e-3, 6e-3 and 1e-3, about 3× and 2× the measured.
    assert m["aw"] == pytest.approx(aw_amp / math.sqrt(2), rel=2e-3)
    assert m["vdv"] == pytest.approx(aw_amp * (3 * T / 8) ** 0.25, rel=2e-3)
    assert m["mtvv"] == pytest.approx(aw_amp / math.sqrt(2), rel=6e-3)
    assert m["vdv_ratio"] == pytest.approx(math.sqrt(2) * 0.375 ** 0.25, rel=1e-3)
    assert m["mtvv_ratio"] == pytest.approx(1.0, rel=6e-3)
    assert not m["additional_methods_needed"]


def test_crest_factor_of_smoothly_started_sine():
    """An abrupt start excites the 0.4 Hz band limit (a real overshoot), so the sine is
    faded in over Tr = 4 s with a raised cosine: max = A_w, mean square =
    (A_w²/2)(T − Tr + 3Tr/8)/T, so CF = √2 / √((T − 5Tr/8)/T)."""
    fs, T, tr, f = 1000.0, 60.0, 4.0, 5.0
    t = np.arange(0, T, 1 / fs)
    env = np.where(t < tr, 0.5 * (1 - np.cos(np.pi * t / tr)), 1.0)
    m = iso2631_1.axis_metrics(env * np.sin(2 * np.pi * f * t), fs, "Wk")
    # measured 3.5e-4; 2e-3 demanded
    assert m["crest_factor"] == pytest.approx(math.sqrt(2) / math.sqrt((T - 5 * tr / 8) / T), rel=2e-3)


def test_shock_flags_additional_methods():
    """One short shock in quiet: crest factor > 9, so the basic method is not sufficient."""
    fs = 1000.0
    t = np.arange(0, 30, 1 / fs)
    a = np.where((t > 10) & (t < 10.05), 30 * np.sin(np.pi * (t - 10) / 0.05), 0.0) + 0.05 * np.sin(2 * np.pi * 5 * t)
    m = iso2631_1.axis_metrics(a, fs, "Wk")
    assert m["crest_factor"] > 9 and m["additional_methods_needed"]


def test_a8_and_eu_values():
    """A(8) = max_k k a_w √(T/8 h); Directive: action 0.5, limit 1.15 m/s²; x uses k = 1.4."""
    fs, T = 1000.0, 60.0
    t = np.arange(0, T, 1 / fs)
    amp_x = 0.6 / (WD_2HZ / math.sqrt(2)) / 1.4  # 1.4·a_wx = 0.6 m/s²
    rec = SeatRecord(t, {"ax": amp_x * np.sin(2 * np.pi * 2 * t), "az": 0.1 * np.sin(2 * np.pi * 5 * t)})
    h = iso2631_1.health_metrics(rec, hours_per_day=8.0)
    # measured 1.7e-4 (table 3's Wd gain 0.890 to 3 digits: ±5.6e-4); 2e-3 demanded
    assert h["a8"] == pytest.approx(0.6, rel=2e-3)
    assert h["eu_action_exceeded"] and not h["eu"]["a8_limit"]
    assert h["av"] == pytest.approx(math.hypot(1.4 * h["x"]["aw"], h["z"]["aw"]), rel=1e-12)
    h2 = iso2631_1.health_metrics(rec, hours_per_day=2.0)
    assert h2["a8"] == pytest.approx(0.6 * 0.5, rel=2e-3)
    # daily VDV scales with (T_exp/T_meas)^¼
    assert h2["vdv_daily"] == pytest.approx(1.4 * h2["x"]["vdv"] * (7200 / T) ** 0.25, rel=1e-9)
    assert h2["eu_action_exceeded"] == (h2["a8"] > 0.5 or h2["vdv_daily"] > 9.1)


def test_short_record_refused():
    rec = sine_record(T=0.5)
    with pytest.raises(InputError, match="MTVV need at least"):
        iso2631_1.health_metrics(rec, hours_per_day=1.0)
    with pytest.raises(InputError, match="hours_per_day"):
        iso2631_1.health_metrics(sine_record(T=2), hours_per_day=25)


def test_mtvv_uses_the_1_s_running_window():
    """A 0.5 s burst of constant weighted acceleration A: with ISO 2631-1's τ = 1 s window
    (eq. 3.4) the MTVV is A·√(0.5/1); a 2 s window would give A/2."""
    from sms_mj.injury.iso2631_1 import TAU_S, running_rms

    fs, A = 1000.0, 3.0
    aw = np.zeros(int(6 * fs))
    aw[int(2 * fs):int(2.5 * fs)] = A
    assert TAU_S == 1.0
    assert running_rms(aw, fs).max() == pytest.approx(A * math.sqrt(0.5), rel=1e-9)


def test_axis_mtvv_against_a_running_rms_written_here():
    """axis_metrics' MTVV on a weighted signal: the 1 s rectangular running r.m.s. computed here
    from the same weighted signal (a 6 Hz burst of 0.7 s in 8 s)."""
    from sms_mj.injury.iso2631_1 import axis_metrics
    from sms_mj.injury.weighting import weight

    fs = 1000.0
    t = np.arange(0, 8, 1 / fs)
    a = np.where((t > 3) & (t < 3.7), 4.0 * np.sin(2 * np.pi * 6 * t), 0.0)
    m = axis_metrics(a, fs, "Wk")
    aw, fs_w = weight(a, fs, "Wk")  # the weighting may run at its own working rate
    n = int(round(fs_w))
    ref = max(math.sqrt(float(np.mean(aw[i - n:i] ** 2))) for i in range(n, aw.size + 1))
    assert m["mtvv"] == pytest.approx(ref, rel=2e-3)


@pytest.mark.parametrize("shape", ["noise", "shocks"])
def test_axis_metrics_one_pass_against_numpy(shape):
    """axis_metrics' one-pass sums (a_w, MTVV, VDV, crest factor) against each formula written
    here in numpy on the same weighted signal, to rounding: Gaussian noise, and sparse shocks
    between stretches of zeros (a sweep's seat record)."""
    from sms_mj.injury.iso2631_1 import axis_metrics
    from sms_mj.injury.weighting import weight

    fs, rng = 1000.0, np.random.default_rng(5)
    if shape == "noise":
        a = rng.normal(0.0, 2.0, 30000)
    else:
        a = np.zeros(40000)
        for k in rng.integers(1000, 39000, 12):
            a[k:k + 80] += rng.uniform(5, 40) * np.sin(np.pi * np.arange(80) / 80)
    m = axis_metrics(a, fs, "Wk")
    aw, fs_w = weight(a, fs, "Wk")
    n = int(round(fs_w))
    rms = math.sqrt(float(np.mean(aw ** 2)))
    window = np.convolve(aw ** 2, np.ones(n), mode="valid") / n  # every 1 s mean square
    assert m["aw"] == pytest.approx(rms, rel=1e-12)
    assert m["mtvv"] == pytest.approx(math.sqrt(float(window.max())), rel=1e-9)
    assert m["vdv"] == pytest.approx(float(np.sum(aw ** 4) / fs_w) ** 0.25, rel=1e-12)
    assert m["crest_factor"] == pytest.approx(float(np.abs(aw).max()) / rms, rel=1e-12)


def test_axis_metrics_of_a_record_with_a_nan_are_nan():
    """A NaN sample gives NaN metrics, as each formula in numpy does, not the largest of the
    finite windows."""
    from sms_mj.injury.iso2631_1 import axis_metrics

    a = np.random.default_rng(2).normal(0.0, 2.0, 12000)
    a[7000] = np.nan
    m = axis_metrics(a, 1000.0, "Wk")
    assert all(math.isnan(m[k]) for k in ("aw", "mtvv", "vdv", "crest_factor"))
