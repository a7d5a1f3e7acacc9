"""The sweep's run, value by value: the settled rule, the merge of a simulation into the
run's record, the impacts' spans and bottoming counts, and a run's record and end state
against one continuous simulation of the sea's whole deck record."""
import dataclasses
import math

import numpy as np
import pytest

from sms_mj import sweep
from sms_mj.engine.deck import DeckExcitation
from sms_mj.engine.simulate import simulate
from sms_mj.models import build
from sms_mj.sweep import run as run_mod


@pytest.mark.parametrize("v,L,expect", [
    ((0.0, 0.0, 0.0099), 0.2, True),
    ((0.0, 0.0, 0.0101), 0.2, False),
    ((0.0101, 0.0, 0.0), 0.2, False),     # any component of the relative speed
    ((0.0, 0.0, -0.0101), 0.2, False),    # either sign
    ((0.0, 0.0, 0.0), 0.2 + 0.99e-3, True),
    ((0.0, 0.0, 0.0), 0.2 + 1.01e-3, False),
    ((0.0, 0.0, 0.0), 0.2 - 1.01e-3, False),
])
def test_settled_is_one_cm_per_s_and_one_mm(v, L, expect):
    """The rule the sweep's module docstring states: relative speed < 1 cm/s and spring
    within 1 mm of its static length (here 0.2 m)."""
    assert run_mod.settled(np.array(v), L, 0.2) is expect


def test_settled_bounds_are_strict():
    """"< 1 cm/s" and "within 1 mm" exclude the bounds themselves (exact binary values here)."""
    assert run_mod.settled(np.array([0.0, 0.0, 0.01]), 0.0, 0.0) is False
    assert run_mod.settled(np.zeros(3), 1e-3, 0.0) is False
    assert run_mod.settled(np.zeros(3), -1e-3, 0.0) is False


def test_merge_window_writes_the_window_on_the_record_grid_and_nothing_else():
    fs = 100.0
    record = np.full(500, -7.0)  # untouched samples keep this
    t0 = 1.23
    tt = t0 + np.arange(0, 201) * 0.0137  # a window sampled off the record's grid, to 3.97 s
    seat = 3.0 * tt - 2.0  # linear: interpolation is exact
    run_mod.merge_window(record, fs, t0, tt, seat)
    k = np.arange(500)
    inside = (k >= 123) & (k / fs <= tt[-1])  # round(1.23·100) = 123 … 3.97 s
    assert np.flatnonzero(inside)[[0, -1]].tolist() == [123, 397]
    np.testing.assert_allclose(record[inside], 3.0 * k[inside] / fs - 2.0, rtol=0, atol=1e-12)
    assert np.all(record[~inside] == -7.0)
    short = np.zeros(200)  # a window past the record's end is cut at the end
    run_mod.merge_window(short, fs, t0, tt, seat)
    assert short[123] == pytest.approx(3.0 * 1.23 - 2.0) and short[-1] == pytest.approx(3.0 * 1.99 - 2.0)
    assert np.all(short[:123] == 0.0)


def test_impact_spans_cut_at_the_midpoints():
    times = [0.0, 10.0, 11.0, 14.0]
    spans = run_mod.impact_spans(9.0, 20.0, times, [1, 2, 3])
    assert spans == [(9.0, 10.5), (10.5, 12.5), (12.5, pytest.approx(20.0 + 1e-9))]
    assert run_mod.impact_spans(2.0, 5.0, times, [0]) == [(2.0, pytest.approx(5.0 + 1e-9))]


def test_bottoming_counts_hard_short_entries_within_the_span():
    ev = [dict(element="gas", kind="hard", end="short", t=1.0),      # 11.0 s of the sea
          dict(element="gas", kind="transition", end="short", t=1.1),
          dict(element="gas", kind="hard", end="long", t=1.2),
          dict(element="stops", kind="hard", end="short", t=2.5),    # 12.5: the next span's first instant
          dict(element="gas", kind="hard", end="short", t=2.49)]
    assert run_mod.bottoming_events(ev, 10.0, 10.0, 12.5) == 2
    assert run_mod.bottoming_events(ev, 10.0, 12.5, 20.0) == 1
    assert run_mod.bottoming_events(ev, 10.0, 11.0 + 1e-12, 12.0) == 0


def test_a_run_is_one_continuous_simulation_of_its_whole_sea():
    """A run's seat record, sample by sample, against one continuous simulation of the sea's
    whole deck record at the same fixed step (reference stepping): every encounter is on the
    deck, so the seat moves between the listed impacts too.  One window from 0; its end
    state is the continuous run's last; each impact's ``settled`` is the rule at the last
    sample of its span, computed here from the continuous run.  Demanded 1e-6 m/s² (a
    one-sample shift moves the record by 0.3 m/s²) and 1e-9 m/s, 1e-9 m."""
    p = {"fn_hz": 2.0, "zeta": 0.5, "spring_length": 50.0}
    spec = sweep.parse({"schema": sweep.SCHEMA, "model": "sdof", "duration_s": 30.0, "seed": 9, "params": p,
                        "sea": {"speed_kn": 35.0, "hs_m": 1.0, "a_mean_g": 1.0}})
    spec = dataclasses.replace(spec, stepping="reference")
    run = spec.runs[0]
    out = sweep.simulate_run(spec, run)
    assert len(out.windows) == 1 and len(out.impacts) >= 3 and out.windows[0].start_s == 0.0
    src = sweep.deck_source(spec, run)
    t = np.arange(0.0, src.duration_s, 1e-3)
    np.testing.assert_array_equal(out.record_t, t)
    az = src.sea.deck_record(1000.0)[1]
    assert np.count_nonzero(az) > 0.5 * t.size  # the deck moves most of the time, not only at the impacts
    res = simulate(build("sdof", **p), DeckExcitation(az=az, t=t), duration=float(t[-1]), record_bodies=False,
                   stepping="reference")
    seat = np.interp(t, res.t, res.seat_acc[:, 2])
    assert np.abs(out.record_az - seat).max() <= 1e-6 and np.abs(seat).max() > 10.0
    w = out.windows[0]
    assert w.end_s == pytest.approx(res.t[-1], abs=1e-9)
    np.testing.assert_allclose(w.seat_rel_vel_end, res.seat_rel_vel[-1], rtol=0, atol=1e-9)
    assert w.spring_length_end_m == pytest.approx(res.lengths[-1, 0], abs=1e-9)
    spans = run_mod.impact_spans(0.0, float(res.t[-1]), src.times, list(range(len(src.times))))
    for r, (lo, hi) in zip(out.impacts, spans):
        k = int(np.flatnonzero((res.t >= lo) & (res.t < hi))[-1])
        assert r.settled is run_mod.settled(res.seat_rel_vel[k], res.lengths[k, 0], res.lengths[0, 0])
    assert out.run["record_s"] == pytest.approx(t.size / 1000.0)


def test_an_impact_whose_span_ends_moving_is_flagged():
    """In a sea thinned to one encounter in ten (p_slam = 0.1, so that the deck rests between
    them), a lightly damped seat (ζ = 0.02) still rings when the next listed impact comes: its
    impacts are flagged, and the run counts them; at ζ = 0.5 more of them end at rest."""
    counts = {}
    for zeta in (0.02, 0.5):
        p = {"fn_hz": 1.0, "zeta": zeta, "spring_length": 50.0}
        spec = sweep.parse({"schema": sweep.SCHEMA, "model": "sdof", "duration_s": 120.0, "seed": 9, "params": p,
                            "sea": {"speed_kn": 35.0, "hs_m": 1.0, "a_mean_g": 1.5, "p_slam": 0.1}})
        out = sweep.simulate_run(spec, spec.runs[0])
        assert out.run["unsettled_windows"] == sum(not r.settled for r in out.impacts)
        counts[zeta] = out.run["unsettled_windows"] / len(out.impacts)
    assert counts[0.02] == 1.0 and counts[0.5] < counts[0.02]



def test_run_aggregates_on_a_sweep_that_bottoms_on_some_impacts():
    """Seat A (gas) at 60 %, 90 kg in 1.5 m seas at 35 kn bottoms on some impacts, not all: the
    run's bottoming rate is the share of impacts with a bottoming event, an impact has one
    exactly when its shortest gas length lies in the law's short-end hard zone (the law's own
    zone function, |zone| = 2), the run's peak is its impacts' largest, and the simulated time
    is the windows' sum."""
    spec = sweep.parse({"schema": sweep.SCHEMA, "model": "seatA-gas", "duration_s": 40.0, "seed": 3,
                        "params": {"setting_pct": 60.0, "occupant_kg": 90.0}, "sea": {"speed_kn": 35.0, "hs_m": 1.5}})
    run = spec.runs[0]
    out = sweep.simulate_run(spec, run)
    rows = out.impacts
    hit = [r.bottoming_events > 0 for r in rows]
    assert 0 < sum(hit) < len(rows)
    assert out.run["bottoming_rate"] == pytest.approx(sum(hit) / len(rows), abs=1e-15)
    model, spring = sweep.build_model("seatA-gas", run.params)
    gas = next(e for e in model.elements if e.name == spring)
    for r in rows:
        assert (float(np.asarray(gas.zone(np.array([r.min_spring_length_m])))[0]) <= -2) == (r.bottoming_events > 0)
    assert out.run["max_seat_peak_g"] == max(r.seat_peak_g for r in rows)
    src = sweep.deck_source(spec, run)  # each row names its impact of the sea: time and duration
    assert [r.impact for r in rows] == list(range(len(src.times)))
    for r in rows:
        assert r.t_s == src.times[r.impact] and r.duration_ms == pytest.approx(1000 * src.durations[r.impact], rel=1e-12)
    assert out.run["simulated_s"] == pytest.approx(sum(w.end_s - w.start_s for w in out.windows), abs=1e-9)


def test_a_run_without_listed_impacts_still_has_its_sea_s_exposure():
    """A threshold above every peak lists no impact, but every encounter is still on the deck:
    the run is simulated whole and its exposure metrics are those of the seat's record."""
    spec = sweep.parse({"schema": sweep.SCHEMA, "model": "sdof", "duration_s": 20.0, "seed": 9,
                        "params": {"fn_hz": 2.0}, "sea": {"speed_kn": 35.0, "hs_m": 1.0, "threshold_g": 20.0, "a_mean_g": 0.3}})
    out = sweep.simulate_run(spec, spec.runs[0])
    assert out.impacts == [] and len(out.windows) == 1
    r = out.run.to_dict()
    assert (r["impacts"], r["bottoming_rate"], r["max_seat_peak_g"]) == (0, 0.0, 0.0)
    assert r["simulated_s"] == pytest.approx(20.0, abs=2e-3) and r["aw_z"] > 0.1 and r["R"] > 0
    assert np.abs(out.record_az).max() > 1.0



def test_a_deck_record_is_one_window_from_its_start(tmp_path):
    """A record's deck moves between impacts, so a record is simulated whole: one window from
    t = 0 to its end, holding every impact."""
    from sms_mj.waves import seastate

    times, peaks, durs, _ = seastate.impact_sequence(seastate.CRAFTS["frisc"], speed_kn=35.0, hs_m=1.0,
                                                     duration_s=12.0, seed=4, a_mean_g=1.0)
    t, az = seastate.deck_record(times, peaks, durs, 12.0)
    rec = tmp_path / "deck.csv"
    rec.write_text("t,az\n" + "\n".join(f"{float(a):.6f},{float(b):.10g}" for a, b in zip(t, az)))
    spec = sweep.parse({"schema": sweep.SCHEMA, "model": "sdof", "duration_s": 12.0, "seed": 4,
                        "params": {"fn_hz": 2.0}, "sea": {"record": str(rec)}})
    out = sweep.simulate_run(spec, spec.runs[0])
    assert len(out.impacts) >= 1 and len(out.windows) == 1
    assert out.windows[0].start_s == 0.0
    assert t[-1] - 5e-3 <= out.windows[0].end_s <= t[-1]  # to its last samples (the grid, the solver's step)


def _same_run(a, b):
    """Two RunOutputs equal to the last bit (all but the wall clock)."""
    assert [r.to_dict() for r in a.impacts] == [r.to_dict() for r in b.impacts]
    ra, rb = a.run.to_dict(), b.run.to_dict()
    ra.pop("wall_s"), rb.pop("wall_s")
    assert ra == rb
    np.testing.assert_array_equal(a.record_t, b.record_t)
    np.testing.assert_array_equal(a.record_az, b.record_az)
    assert a.windows == b.windows


def test_a_run_is_one_part_finished_to_the_last_bit():
    """A run is one part (the sea never rests, so no stretch of it can start from the seat at
    rest): that part finished alone gives the run, every value to the last bit; the part
    checks name what they expected.  Seat A (gas) at 60 %, 90 kg, so that some impacts bottom."""
    spec = sweep.parse({"schema": sweep.SCHEMA, "model": "seatA-gas", "duration_s": 60.0, "seed": 3,
                        "params": {"setting_pct": 60.0, "occupant_kg": 90.0}, "sea": {"speed_kn": 35.0, "hs_m": 1.5}})
    run = spec.runs[0]
    assert sweep.run_parts(spec, run) == 1
    whole = sweep.simulate_run(spec, run)
    assert any(r.bottoming_events for r in whole.impacts) and len(whole.windows) == 1
    _same_run(sweep.finish_run(spec, run, [sweep.simulate_part(spec, run, 0, 1)]), whole)
    with pytest.raises(ValueError, match=r"run 0: parts \[\] of 0, expected each of 0 … -1 once"):
        sweep.finish_run(spec, run, [])
    with pytest.raises(ValueError, match=r"part 5 of 5: accepted 0 <= part < parts"):
        sweep.simulate_part(spec, run, 5, 5)
    assert sweep.run_parts(dataclasses.replace(spec, duration_s=1e12),
                           dataclasses.replace(run, sea={"record": "deck.csv"})) == 1



@pytest.mark.parametrize("duration", [600.0, 25.0, 12.0, 0.999, 1e-3, 0.0015, 123.4567, 1e-4, 0.0])
def test_record_length_is_the_record_grids(duration):
    """The parts size their record samples by :func:`record_length`, the finish builds the
    record by :func:`record_grid`: the same length, on the grid's own edge cases (whole
    multiples of 1 ms, below one sample, zero)."""
    assert run_mod.record_length(duration) == len(run_mod.record_grid(duration))


def test_a_gas_peak_above_the_strut_rating_warns_with_its_count_and_value():
    """finish_run warns where an impact's gas peak passes the strut's rating, naming the
    rating, its basis, the count of impacts above it (2 of 120, 300, 410 bar against 250)
    and the highest (410); at or below the rating, or without a gas spring, no warning."""
    spec = sweep.parse({"schema": sweep.SCHEMA, "model": "seatA-gas", "duration_s": 5.0, "occupant": "rigid",
                        "params": {"setting_pct": 100.0}, "sea": {"speed_kn": 30.0, "hs_m": 1.0}}, "t")

    def finish(gas, rated):
        rows = [sweep.ImpactRow(run=0, impact=i, t_s=float(i), deck_peak_g=3.0, duration_ms=100.0, seat_peak_g=2.0,
                                transmissibility=0.7, dri=5.0, min_spring_length_m=0.3, max_spring_length_m=0.4,
                                bottoming_events=0, settled=True, gas_peak_bar=g) for i, g in enumerate(gas)]
        part = sweep.PartOutput(part=0, parts=1, impacts=rows, windows=[], segments=[], simulated_s=[0.0], dt_s=1e-3,
                                stats={"impact_rate_per_min": 1.0, "a1_10_g": 1.0}, duration_s=0.0, wall_s=0.0,
                                rated_bar=rated)
        return [w for w in sweep.finish_run(spec, spec.runs[0], [part]).run.warnings if "gas pressure" in w]

    (w,) = finish([120.0, 300.0, 410.0], (250.0, "a stated default"))
    assert w.startswith("peak gas pressure above the strut's rated 250 bar (a stated default) in some impacts "
                        "(gas_peak_bar; gas_peak_max_bar in the summary)")
    assert finish([120.0, math.inf], (250.0, "a stated default")) == [w]  # a closed column: no finite pressure
    assert finish([120.0, 250.0], (250.0, "a stated default")) == []
    assert finish([None, None], None) == []
    assert run_mod._gas_peak_bar(np.array([1.0e7, np.nan, 2.0e7])) == math.inf
    assert run_mod._gas_peak_bar(np.array([1.0e7, 2.5e7])) == 250.0
