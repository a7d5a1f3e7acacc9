"""ISO 2631-1 frequency weightings: the digital chain actually applied, measured with
sinusoids, against the values tabulated in ISO 2631-1:1997 table 3 (Wk, Wd; weighting
factors × 1000 at the nominal one-third-octave frequencies 0.1–400 Hz).

Tolerances: the ISO 8041 bands as we apply them — ±1 dB between 2·f1 and f2/2, ±2 dB
within an octave outside those limits, and beyond that only the +2 dB upper bound
(the lower bound is open, −100 %).  A tighter 0.5 dB check in the pass band catches
errors that the standard's bands would allow.
"""
import math

import numpy as np
import pytest

from sms_mj.errors import InputError
from sms_mj.injury import weighting

F_NOMINAL = np.array([0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5, 0.63, 0.8, 1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5,
                      6.3, 8, 10, 12.5, 16, 20, 25, 31.5, 40, 50, 63, 80, 100, 125, 160, 200, 250, 315, 400])
WK = np.array([31.2, 48.6, 79.0, 121, 182, 263, 352, 418, 459, 477, 482, 484, 494, 531, 631, 804, 967, 1039, 1054,
               1036, 988, 902, 768, 636, 513, 405, 314, 246, 186, 132, 88.7, 54.0, 28.5, 15.2, 7.90, 3.98, 1.95]) / 1000
WD = np.array([62.4, 97.3, 158, 243, 365, 530, 713, 853, 944, 992, 1011, 1008, 968, 890, 776, 642, 512, 409, 323,
               253, 212, 161, 125, 100, 80.0, 63.2, 49.4, 38.8, 29.5, 21.1, 14.1, 8.63, 4.55, 2.43, 1.26, 0.637,
               0.312]) / 1000
TABLES = {"Wk": WK, "Wd": WD}
# Table 3 prints Wd(10 Hz) = 212; its neighbours follow the 1/f law of the a–v
# transition to 0.6 %, which puts 10 Hz at 202 (see test_wd_10hz_misprint).
SKIP = {("Wd", 10.0)}


def measured_gain(name, fs, f):
    """Amplitude gain of weighting.weight() for a sine at f Hz sampled at fs Hz."""
    periods_settle = max(10, math.ceil(3.0 * f))  # ≥ 3 s or 10 periods for the 0.4 Hz high pass
    t_meas = 20 / f
    t = np.arange(0, periods_settle / f + t_meas, 1 / fs)
    y, fs_w = weighting.weight(np.sin(2 * np.pi * f * t), fs, name)
    tw = np.arange(len(y)) / fs_w
    m = tw >= tw[-1] - t_meas
    ph = np.exp(-2j * np.pi * f * tw[m])
    return 2 * abs(np.mean(y[m] * ph))


def iso8041_band(p, f):
    """(lower, upper) dB tolerance at f for weighting parameters p."""
    if 2 * p.f1 <= f <= p.f2 / 2:
        return -1.0, 1.0
    if p.f1 / 2 <= f <= 2 * p.f2:
        return -2.0, 2.0
    return -math.inf, 2.0


@pytest.mark.parametrize("name", ["Wk", "Wd"])
@pytest.mark.parametrize("fs", [250.0, 1000.0, 5120.0])
def test_digital_weighting_within_iso8041_tolerance(name, fs):
    p = weighting.WEIGHTINGS[name]
    for f, ref in zip(F_NOMINAL, TABLES[name]):
        if f > 0.45 * fs or (name, f) in SKIP:
            continue
        g = measured_gain(name, fs, f)
        err = 20 * math.log10(g / ref)
        lo, hi = iso8041_band(p, f)
        assert lo <= err <= hi, f"{name} at {f} Hz, fs {fs}: {err:+.2f} dB outside [{lo}, {hi}]"
        if 2 * p.f1 <= f <= p.f2 / 2:
            assert abs(err) < 0.5, f"{name} at {f} Hz, fs {fs}: {err:+.2f} dB"


def test_wd_10hz_misprint():
    """f·Wd is constant above the a–v transition: the printed neighbours agree, 212 does not."""
    i8, i10, i125 = (int(np.flatnonzero(F_NOMINAL == f)[0]) for f in (8, 10, 12.5))
    fw8, fw125 = 8 * WD[i8], 12.5 * WD[i125]
    assert fw8 == pytest.approx(fw125, rel=0.01)
    assert abs(10 * WD[i10] / fw8 - 1) > 0.04
    assert measured_gain("Wd", 1000.0, 10.0) * 10 == pytest.approx(fw8, rel=0.01)


def test_analogue_formula_reproduces_table():
    """The ISO 8041 analogue definition itself reproduces table 3 to its printed digits."""
    for name, tab in TABLES.items():
        got = weighting.analogue_response(name, F_NOMINAL)
        for f, g, r in zip(F_NOMINAL, got, tab):
            if (name, f) not in SKIP:
                assert g == pytest.approx(r, rel=0.004, abs=6e-4), (name, f)


def test_low_sampling_rate_refused():
    with pytest.raises(InputError, match="below the 250 Hz that weighting Wk needs"):
        weighting.weight(np.zeros(1000), 200.0, "Wk")
    with pytest.raises(InputError, match="weighting 'Wz'"):
        weighting.weight(np.zeros(1000), 1000.0, "Wz")


# ISO 2631-1:1997 table 4 (motion sickness, Wf), factors × 1000
F_WF = np.array([0.02, 0.025, 0.0315, 0.04, 0.05, 0.063, 0.08, 0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5, 0.63,
                 0.8, 1, 1.25, 1.6, 2, 2.5, 3.15, 4])
WF = np.array([24.2, 37.7, 59.7, 97.1, 157, 267, 461, 695, 895, 1006, 992, 854, 619, 384, 224, 116, 53.0, 23.5, 9.98,
               3.77, 1.55, 0.64, 0.25, 0.097]) / 1000


def test_wf_table():
    """Wf: analogue definition against table 4 to print precision, digital chain within 0.5 dB."""
    got = weighting.analogue_response("Wf", F_WF)
    np.testing.assert_allclose(got, WF, rtol=0.01, atol=3e-4)
    for f, ref in zip(F_WF, WF):
        if 0.16 <= f <= 0.4:
            assert abs(20 * math.log10(measured_gain("Wf", 20.0, f) / ref)) < 0.5


def test_wb_pass_band():
    """Wb (ISO 8041 parameters; no table at hand to check against): K = 1.024 and the
    a–v transition at 16 Hz put its maximum, ≈ 1.03, between 8 and 16 Hz."""
    f = np.logspace(0, 2, 400)
    g = weighting.analogue_response("Wb", f)
    assert 6 < f[np.argmax(g)] < 16 and g.max() == pytest.approx(1.03, abs=0.03)


@pytest.mark.parametrize("up", [2, 3])
def test_upsample_is_resample_poly_on_sparse_records(up):
    """upsample, which filters only the stretches that are not long runs of zeros, against
    scipy's resample_poly(x, up, 1) of the whole record (an independent implementation), bit
    for bit: shocks at the very ends, shocks closer and farther apart than the filter
    reaches, a record of noise, and one of zeros."""
    from scipy import signal

    from sms_mj.injury.weighting import upsample

    rng = np.random.default_rng(up)
    records = [rng.normal(size=500), np.zeros(300)]
    for _ in range(30):
        x = np.zeros(int(rng.integers(100, 5000)))
        for k in [0, x.size - 5, *rng.integers(0, x.size, 6)]:
            x[k:k + int(rng.integers(1, 40))] = rng.normal()
        records.append(x)
    for x in records:
        assert np.array_equal(upsample(x, up), signal.resample_poly(x, up, 1))
