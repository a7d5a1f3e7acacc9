"""One filtering convention (the same number for the same impact in
the sweep, the case study, simulate and metrics), validity counted, daily exposure pooled."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

from sms_mj import G, sweep
from sms_mj import composite_pulse, load_model, simulate


def rigid_body(x, fs):
    """The convention written out: 4th-order Butterworth at 10 Hz, forward and backward."""
    return signal.sosfiltfilt(signal.butter(4, 10.0, btype="low", fs=fs, output="sos"), x, axis=0)


def test_simulate_summary_reads_peaks_at_10_hz_and_keeps_the_raw_one():
    seat = load_model("seatA-coil")
    res = simulate(seat, composite_pulse(peak_g=3.0, duration_ms=200.0))
    s = res.summary
    f = rigid_body(res.seat_acc[:, 2], 1.0 / res.dt)
    assert s.filter_hz == 10.0
    assert s.peak_seat_accel_g == pytest.approx(f.max() / G, rel=1e-9)
    assert s.peak_seat_accel_unfiltered_g == pytest.approx(res.seat_acc[:, 2].max() / G, rel=1e-12)
    assert s.transmissibility == pytest.approx(f.max() / res.deck["az"].max(), rel=1e-9)
    # the coil seat bottoms here: the stop's ringing is what the filter removes
    assert s.bottoming_events > 0 and s.peak_seat_accel_unfiltered_g > 1.3 * s.peak_seat_accel_g


def _one_impact_record(tmp_path):
    """A deck record: rest, the composite pulse (free fall, 4 g / 150 ms, lift), rest."""
    p = composite_pulse(peak_g=4.0, duration_ms=150.0)
    fs = 1000.0
    t = np.arange(0.0, 6.0, 1 / fs)
    az = np.interp(t - 1.0, p.t, p.az, left=0.0, right=0.0)
    path = tmp_path / "deck.csv"
    path.write_text("t,az\n" + "\n".join(f"{a:.6f},{b:.9g}" for a, b in zip(t, az)) + "\n")
    return path, t, az


def test_sweep_and_case_study_give_the_same_number_for_the_same_impact(tmp_path):
    from sms_mj.studies import case_study

    path, t, az = _one_impact_record(tmp_path)
    # the case study rides the thesis' rigid occupant; the sweep names it
    spec = sweep.parse({"schema": sweep.SCHEMA, "model": "seatA-gas", "duration_s": 5.0, "occupant": "rigid",
                        "params": {"setting_pct": 100.0, "occupant_kg": 70.0}, "sea": {"record": str(path)}},
                       str(tmp_path / "sweep.toml"))
    rows, run_row = sweep.run_one(spec, spec.runs[0])
    (imp,) = rows
    row = case_study.run_config("gas", 100.0, t, az)
    (cs,) = row["impacts"]
    assert imp.filter_hz == row["filter_hz"] == 10.0
    assert imp.seat_peak_g == pytest.approx(cs["peak_vertical_g"], rel=2e-3)
    assert imp.transmissibility == pytest.approx(cs["transmissibility"], rel=2e-3)
    assert imp.dri == pytest.approx(cs["dri"], rel=2e-3)
    assert run_row.R == pytest.approx(row["R"], rel=5e-3)  # the whole record, in both


def test_daily_exposure_pools_energy_and_fourth_powers():
    from sms_mj.injury.iso2631_5 import Exposure

    runs = [{"aw_z": 0.8, "vdv_z": 6.0, "record_s": 600.0}, {"aw_z": 1.2, "vdv_z": 9.0, "record_s": 300.0}]
    out = sweep.results.daily_exposure(runs, Exposure(hours_per_day=2.0))
    aw = math.sqrt((0.8 ** 2 * 600 + 1.2 ** 2 * 300) / 900)
    assert out["a8_m_s2"] == pytest.approx(aw * math.sqrt(2.0 / 8.0), rel=1e-12)
    assert out["vdv_daily_m_s1_75"] == pytest.approx((6.0 ** 4 + 9.0 ** 4) ** 0.25 * (7200 / 900) ** 0.25, rel=1e-12)


def test_runs_count_and_warn_impacts_outside_iso2631_5():
    spec = sweep.parse({"schema": sweep.SCHEMA, "model": "sdof", "duration_s": 30.0, "seed": 3,
                        "params": {"fn_hz": 4.0, "zeta": 0.2}, "sea": {"a_mean_g": 2.0}})
    rows, run_row = sweep.run_one(spec, spec.runs[0])
    above = sum(r.seat_peak_g > 4.0 for r in rows)
    assert above > 0 and run_row.impacts_above_iso2631_5_validity == above
    assert any(w.startswith("ISO 2631-5 outside its validity: impacts with seat peaks above 4 g")
               for w in run_row.warnings)
    tbl = sweep.table([run_row.to_dict()])
    assert tbl[0]["impacts_above_iso2631_5_validity"] == above and tbl[0]["runs_with_warnings"] == 1


def test_segment_start_is_searched_after_the_previous_impact():
    from sms_mj.waves.impacts import segment

    fs = 1000.0
    t = np.arange(0.0, 4.0, 1 / fs)

    def pulse(t0, pk, d):
        return np.where((t >= t0) & (t < t0 + d), pk * G * np.sin(np.pi * (t - t0) / d), 0.0)

    fall = np.where((t >= 0.5) & (t < 0.8), -G, 0.0)
    # two impacts with the deck at rest (az = 0 ≥ 0) between them: no free fall before the
    # second, so its start is unknown; it must not start before the first impact
    az = fall + pulse(0.8, 3.0, 0.1) + pulse(2.0, 3.0, 0.1)
    (only,) = segment(t, az)
    assert only["t_start"] == pytest.approx(0.8, abs=2e-3)
    # with a free fall before the second, both are found, the second after the first's end
    az2 = az + np.where((t >= 1.7) & (t < 2.0), -G, 0.0)
    a, b = segment(t, az2)
    assert b["t_start"] == pytest.approx(2.0, abs=2e-3) and b["t_start"] > a["t_end"]
