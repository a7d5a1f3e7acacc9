"""The sampled pulse train (:func:`sms_mj.waves.seastate.pulse_train_mean`) on a grid that
does not start at zero: a window of a longer record.  Shifting the grid and the cycles by
the same time must give the same samples (the law is time-invariant), and the grid's own
spacing must be read from it (``dt`` omitted).  Units: s, m/s²."""
import numpy as np
import pytest

from sms_mj import G
from sms_mj.waves.seastate import pulse_train_mean, sea_state

CYCLES = dict(times=[0.30, 1.10], peaks=[3.0 * G, 5.0 * G], durations=[0.08, 0.12], free_fall_s=[0.2, 0.25],
              lift_len_s=[0.3, 0.3])



@pytest.fixture(scope="module")
def sea():
    """Five minutes of FRISC at 35 kn in 1 m seas (seed 3)."""
    return sea_state("frisc", speed_kn=35.0, hs_m=1.0, duration_s=300.0, seed=3)

def test_a_shifted_grid_gives_the_same_samples():
    dt, shift = 1e-3, 7.25
    t = np.arange(2000) * dt
    base = pulse_train_mean(t, **CYCLES)
    moved = dict(CYCLES, times=[x + shift for x in CYCLES["times"]])
    shifted = pulse_train_mean(t + shift, **moved)
    assert np.max(np.abs(base)) > 2.0 * G
    np.testing.assert_allclose(shifted, base, rtol=0, atol=1e-9 * np.max(np.abs(base)))
    np.testing.assert_allclose(pulse_train_mean(t + shift, **moved, dt=dt), shifted, rtol=0,
                               atol=1e-9 * np.max(np.abs(base)))


def test_the_impact_table_is_in_g_and_ms(sea):
    """``impact_table`` lists each impact's peak in g (the SI peak over 9.80665 m/s²) and
    its duration in ms (seconds × 1000), row for row with the sea state's arrays."""
    head, cols = sea.impact_table()
    col = dict(zip(head, cols))
    assert len(sea.peaks) > 3
    np.testing.assert_allclose(col["peak_g"], np.asarray(sea.peaks) / 9.80665, rtol=1e-15)
    np.testing.assert_allclose(col["duration_ms"], np.asarray(sea.durations) * 1000.0, rtol=1e-15)
    np.testing.assert_array_equal(col["t_impact_s"], sea.times)


def test_a_window_that_starts_in_a_cycles_last_sample_keeps_it():
    """The point-sampled train on a window whose first sample falls 0.5 ms before the end
    of a cycle's lift (0.30 + 0.08 + 0.30 = 0.68 s) equals the whole record at that time:
    a cycle that touches only the window's first sample is not dropped."""
    from sms_mj.waves.seastate import pulse_train

    kw = {k: CYCLES[k][:1] for k in ("times", "peaks", "durations", "free_fall_s", "lift_len_s")}
    whole_t = np.arange(0, 1000) * 1e-3 + 0.5e-4
    whole = pulse_train(whole_t, **kw)
    i = int(np.searchsorted(whole_t, 0.68)) - 1  # the last sample inside the cycle
    assert whole_t[i] < 0.68 < whole_t[i + 1] and whole[i] != 0.0
    window = pulse_train(whole_t[i:i + 50], **kw)
    assert window[0] == whole[i]


def test_deck_record_is_the_train_on_its_sampling_grid():
    """``deck_record(..., duration_s=2, fs=500)``: 1000 samples 2 ms apart from 0, the pulse
    train on them."""
    from sms_mj.waves.seastate import deck_record, pulse_train

    t, az = deck_record(CYCLES["times"], CYCLES["peaks"], CYCLES["durations"], 2.0, fs=500.0)
    assert t.size == 1000 and t[0] == 0.0
    np.testing.assert_allclose(np.diff(t), 2e-3, rtol=1e-9)
    np.testing.assert_array_equal(az, pulse_train(t, CYCLES["times"], CYCLES["peaks"], CYCLES["durations"]))


def test_the_statistics_give_the_durations_in_ms(sea):
    """``to_dict()['duration_ms']``: the median, least and largest pulse duration, in ms
    (the seconds of ``durations`` × 1000), computed here with numpy."""
    d = sea.to_dict()["duration_ms"]
    ms = np.asarray(sea.durations) * 1000.0
    assert d == {"median": pytest.approx(float(np.median(ms))), "min": pytest.approx(float(ms.min())),
                 "max": pytest.approx(float(ms.max()))}
    assert 10.0 < d["min"] <= d["median"] <= d["max"] < 1000.0
