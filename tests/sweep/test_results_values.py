"""Values of ``sms_mj.sweep.results`` on small hand-made inputs: ``gather`` over run files
written by hand, ``recommend``'s refusal, the Wilson interval's clip at 0, the segmented
occupant's columns of the summary table and the text tables (``summary_columns``,
``recommendation_lines``).  Every expected value is computed by hand in the test."""
from __future__ import annotations

import json
import math

import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from sms_mj import sweep
from sms_mj.errors import InputError
from sms_mj.sweep import results


def _spec():
    """A two-run sweep (fn_hz 1.5 and 2.5, one sea): parsed only, never run."""
    return sweep.parse({"schema": sweep.SCHEMA, "model": "sdof", "duration_s": 20.0, "seed": 5,
                        "params": {"fn_hz": [1.5, 2.5]}, "sea": {"speed_kn": 35.0, "hs_m": 1.0}}, "t")


def _run_row(run, fn, impacts, simulated_s, warnings, max_peak):
    return {"run": run, "seed": 1, "repeat": 0, "param_fn_hz": fn, "sea_speed_kn": 35.0, "sea_hs_m": 1.0,
            "impacts": impacts, "simulated_s": simulated_s, "warnings": warnings, "max_seat_peak_g": max_peak,
            "bottoming_rate": 0.0}


def _write_runs(out):
    """Run 0 (fn 1.5): two impacts, peaks 2 g and 3 g, the first bottomed once; run 1 (fn
    2.5): one impact of 1.5 g, not bottomed; warnings ["b"] and ["a", "b"]."""
    d = out / "runs"
    d.mkdir(parents=True)
    rows = [_run_row(0, 1.5, 2, 20.0, ["b"], 3.0), _run_row(1, 2.5, 1, 19.5, ["a", "b"], 1.5)]
    imps = [{"run": [0, 0], "seat_peak_g": [2.0, 3.0], "bottoming_events": [1, 0], "topping_events": [0, 0],
             "dri": [5.0, 6.0]},
            {"run": [1], "seat_peak_g": [1.5], "bottoming_events": [0], "topping_events": [0], "dri": [4.0]}]
    for r, imp in zip(rows, imps):
        (d / f"run-{r['run']:05d}.json").write_text(json.dumps(r))
        pq.write_table(pa.table(imp), d / f"run-{r['run']:05d}.parquet")


def _no_plots(monkeypatch):
    """The plots (drawn by matplotlib, tested in test_sweep.py) stubbed out to keep these tests
    fast: gather returns whatever names plots() gives, here ["p.png"]."""
    monkeypatch.setattr("sms_mj.sweep.plots.plots", lambda runs, impacts, out, rows: ["p.png"])


def test_gather_reads_the_run_files_and_writes_the_tables_and_summary(tmp_path, monkeypatch):
    """gather over two run files written by hand (``runs/run-00000.json`` / ``.parquet``…):
    totals by hand (2 runs, 2 + 1 = 3 impacts, 20 + 19.5 = 39.5 s simulated), this call's
    rate 3 impacts / 1.5 s = 2.0 per s, the distinct warnings sorted ("a", "b"), the design
    point of fn 1.5 with its max peak 3 g and bottoming share 1/2; impacts.parquet holds the
    3 impact rows, runs.parquet the 2 run rows and summary.json the same totals (plots stubbed)."""
    _no_plots(monkeypatch)
    out = tmp_path / "o"
    _write_runs(out)
    s = results.gather(_spec(), out, 1.5, 2, 3)
    assert (s.sweep, s.model, s.runs, s.impacts) == ("t", "sdof", 2, 3)
    assert s.simulated_s == 39.5 and (s.runs_this_call, s.impacts_this_call, s.wall_s) == (2, 3, 1.5)
    assert s.impacts_per_s == 2.0
    assert s.warnings == ("a", "b")
    row = next(r for r in s.table if r["param_fn_hz"] == 1.5)
    assert (row["runs"], row["impacts"], row["max_seat_peak_g"], row["bottoming_rate"]) == (1, 2, 3.0, 0.5)
    imp = pq.read_table(out / "impacts.parquet")
    assert imp.column("run").to_pylist() == [0, 0, 1] and imp.column("seat_peak_g").to_pylist() == [2.0, 3.0, 1.5]
    assert pq.read_table(out / "runs.parquet").column("param_fn_hz").to_pylist() == [1.5, 2.5]
    js = json.loads((out / "summary.json").read_text())
    assert (js["runs"], js["impacts"], js["impacts_per_s"], js["warnings"]) == (2, 3, 2.0, ["a", "b"])
    assert s.plots == ("p.png",) and js["plots"] == ["p.png"]


@pytest.mark.parametrize("wall, n_imp", [(0.0, 3), (1.5, 0)])
def test_gather_rate_is_zero_without_wall_time_or_impacts(tmp_path, monkeypatch, wall, n_imp):
    """impacts_per_s is 0.0 (not a division by zero, not 0/1.5 computed otherwise) where this
    call took no wall time or simulated no impact: the documented fallback."""
    _no_plots(monkeypatch)
    out = tmp_path / "o"
    _write_runs(out)
    s = results.gather(_spec(), out, wall, 2, n_imp)
    assert s.impacts_per_s == 0.0 and s.wall_s == wall


def _rows():
    """Two design points: fn 2.5 of lower risk (R_modified 0.3) but R 0.9 above the default
    limit 0.8; fn 1.5 meets every default criterion (R 0.5, DRI 10 < 15.2, shares 0 < 0.05)."""
    base = {"dri_p95": 10.0, "bottoming_share": 0.0, "topping_share": 0.0, "probability_modified": 0.1}
    return [{"param_fn_hz": 1.5, **base, "R": 0.5, "R_modified": 0.4},
            {"param_fn_hz": 2.5, **base, "R": 0.9, "R_modified": 0.3}]


def test_recommend_accepts_a_swept_param():
    """recommend of the swept fn_hz: one group; by hand, 2.5 has the lower risk but fails R
    (0.9 > 0.8), so 1.5 is recommended with R binding."""
    (rec,) = results.recommend(_spec(), {"table": _rows()}, "fn_hz")
    assert rec["recommended"] == 1.5 and rec["binding"] == "R" and rec["meets_all"] is True


def test_recommend_refuses_an_unknown_param_or_an_empty_table():
    """A param the table does not carry (zeta) is refused naming the swept one (fn_hz); an
    empty table is refused too (an InputError, not an IndexError)."""
    with pytest.raises(InputError, match=r"'zeta'.*swept: fn_hz"):
        results.recommend(_spec(), {"table": _rows()}, "zeta")
    with pytest.raises(InputError, match="swept: $"):
        results.recommend(_spec(), {"table": []}, "fn_hz")


def test_wilson_lower_bound_of_no_successes_is_zero_never_below():
    """At k = 0 the Wilson lower bound is (z²/2n − z·√(z²/4n²))/(1 + z²/n) = 0 exactly, and a
    share cannot go below 0: for every n from 1 to 100 the bound is 0 to within rounding
    (< 1e-15) and never negative (unclipped, the rounding gives −1.4e−17 at n = 21); the
    table's interval of 0 bottomed impacts out of 21 starts at 0.0 exactly."""
    lows = [results._wilson(0, n)[0] for n in range(1, 101)]
    assert all(0.0 <= lo < 1e-15 for lo in lows)
    imp = pa.table({"run": [0] * 21, "seat_peak_g": [1.0] * 21, "bottoming_events": [0] * 21})
    row = results.table([{"run": 0, "impacts": 21}], imp)[0]
    assert row["bottoming_rate"] == 0.0 and row["bottoming_rate_ci95"][0] == 0.0


def test_segmented_occupant_columns_skip_impacts_without_a_pelvis_peak():
    """pelvis/head p99 and the lift-off share over the impacts that carry a pelvis peak: the
    fourth impact (pelvis None, head 50 g) is left out.  By hand, numpy's default linear
    percentile of 3 values at 99 % sits at index 0.99·2 = 1.98: pelvis [1, 2, 11] →
    2 + 0.98·9 = 10.82 g, head [0.5, 1, 3] → 1 + 0.98·2 = 2.96 g; lift-offs [0, 1, 2] → 2/3."""
    imp = pa.table({"run": [0, 0, 0, 0], "seat_peak_g": [1.0, 1.0, 1.0, 1.0], "bottoming_events": [0, 0, 0, 0],
                    "pelvis_peak_g": [1.0, 11.0, None, 2.0], "head_peak_g": [0.5, 3.0, 50.0, 1.0],
                    "lift_off_events": [0, 2, 5, 1]})
    row = results.table([{"run": 0, "impacts": 4}], imp)[0]
    assert row["pelvis_peak_p99_g"] == pytest.approx(10.82, abs=1e-12)
    assert row["head_peak_p99_g"] == pytest.approx(2.96, abs=1e-12)
    assert row["lift_off_share"] == pytest.approx(2 / 3, abs=1e-15)


Z975 = 1.959963984540054  # standard normal, 97.5th percentile (table value 1.960)


def test_table_topping_share_dri_and_counts_over_the_impacts():
    """One design point of runs 0 (4 impacts, topping [0, 3, 0, 0], DRI [5, –, 7, –]) and 1
    (a run row without an ``impacts`` count and no impact rows: 0 impacts).  By hand: 4 + 0
    = 4 impacts over 2 runs; topping share 1/4 = 0.25 (an impact with 3 events counts once)
    with the Wilson interval (k + z²/2)/(n + z²) ± z/(n + z²)·√(k(n − k)/n + z²/4), k = 1,
    n = 4; DRI p95 over the two impacts that carry one: 5 + 0.95·2 = 6.9."""
    imp = pa.table({"run": [0, 0, 0, 0], "seat_peak_g": [1.0, 2.0, 3.0, 4.0], "bottoming_events": [0, 0, 0, 0],
                    "topping_events": [0, 3, 0, 0], "dri": [5.0, None, 7.0, None]})
    row = results.table([{"run": 0, "impacts": 4}, {"run": 1}], imp)[0]
    assert (row["runs"], row["impacts"]) == (2, 4)
    assert row["topping_share"] == 0.25
    centre = (1 + Z975 ** 2 / 2) / (4 + Z975 ** 2)
    half = Z975 / (4 + Z975 ** 2) * math.sqrt(1 * 3 / 4 + Z975 ** 2 / 4)
    assert row["topping_share_ci95"] == pytest.approx([centre - half, centre + half], abs=1e-12)
    assert row["dri_p95"] == pytest.approx(6.9, abs=1e-12)


HEAD = ["x", "runs", "impacts", "p99 g (10 Hz)", "max g (10 Hz)", "bottoming %", "(95 %)", "topping %", "R",
        "(95 %)", "R_mod", "(95 %)", "P_mod %", "> 4 g", "A(8) m/s²", "VDV/day m/s^1.75"]


def _table_rows():
    """Point x = 0 (few keys: the "–" cells) given before point x = −0.5 (every key)."""
    zero = {"param_x": 0.0, "sea_hs_m": 1.0, "runs": 1, "impacts": 4, "seat_peak_p99_g": None,
            "max_seat_peak_g": 1.5, "bottoming_rate": 0.0, "bottoming_rate_ci95": None}
    full = {"param_x": -0.5, "sea_hs_m": 1.0, "runs": 2, "impacts": 10, "seat_peak_p99_g": 3.456,
            "max_seat_peak_g": 4.0, "bottoming_rate": 0.2, "bottoming_rate_ci95": [0.05, 0.5], "topping_share": 0.1,
            "R": 0.81234, "R_ci95": [0.7, 0.9], "R_modified": None, "R_modified_ci95": None,
            "probability_modified": None, "impacts_above_iso2631_5_validity": 3, "a8_m_s2": 0.5,
            "vdv_daily_m_s1_75": 9.1, "pelvis_peak_p99_g": 3.14159, "head_peak_p99_g": None, "lift_off_share": 0.25}
    return [zero, full]


def test_summary_columns_header_order_and_cells():
    """The header: the swept key x (sea_hs_m takes one value: not a column), the fixed
    columns, then the occupant's three (a row carries pelvis_peak_p99_g).  Rows sorted by x:
    −0.5 before 0.  Cells formatted by hand: 3.456 → "3.46", share 0.2 → "20.0", its interval
    [0.05, 0.5] → "5.0–50.0", R 0.81234 → "0.812", [0.7, 0.9] → "0.70–0.90", pelvis 3.14159 →
    "3.1", lift-off 0.25 → "25"; a missing value "–"."""
    head, body = results.summary_columns(_table_rows())
    assert head == HEAD + ["pelvis p99 g", "head p99 g", "lift-off %"]
    assert body == [
        ["-0.5", "2", "10", "3.46", "4.00", "20.0", "5.0–50.0", "10.0", "0.812", "0.70–0.90", "–", "–", "–", "3",
         "0.500", "9.10", "3.1", "–", "25"],
        ["0", "1", "4", "–", "1.50", "0.0", "–", "–", "–", "–", "–", "–", "–", "0", "–", "–", "–", "–", "–"]]


def test_summary_columns_without_an_occupant_and_summary_lines_align():
    """Without pelvis columns the header stops at VDV; summary_lines right-aligns each column
    to its widest cell, joined by two spaces (widths by hand: "x" over "0" → 1, "runs" → 4)."""
    rows = [{k: v for k, v in r.items() if k not in ("pelvis_peak_p99_g", "head_peak_p99_g", "lift_off_share")}
            for r in _table_rows()[:1]]
    head, body = results.summary_columns(rows)
    assert head == HEAD and len(body) == 1 and len(body[0]) == len(HEAD)
    lines = results.summary_lines(rows)
    assert lines[0].startswith("x  runs  impacts  p99 g (10 Hz)") and lines[1].startswith("0     1        4")
    assert results.summary_lines([]) == ["(no runs)"]


def test_pan_and_gas_columns_from_the_impact_rows():
    """The pan's unfiltered p99 and the highest gas pressure over a point's impacts, leaving
    out None and NaN: by hand, pan [2, 4, 10] at 99 % → 4 + 0.98·6 = 9.88 g; gas [150, NaN,
    310] → 310 bar, and with a closed column (inf: no finite pressure) inf.  The text table puts them after VDV and before the
    occupant's three; a point without them reads "–"."""
    imp = pa.table({"run": [0, 0, 0, 1], "seat_peak_g": [1.0, 1.0, 1.0, 1.0], "bottoming_events": [0, 0, 0, 0],
                    "seat_peak_unfiltered_g": [2.0, 10.0, 4.0, None],
                    "gas_peak_bar": [150.0, float("nan"), 310.0, None]})
    row = results.table([{"run": 0, "impacts": 3}], imp)[0]
    assert row["seat_peak_unfiltered_p99_g"] == pytest.approx(9.88, abs=1e-12)
    assert row["gas_peak_max_bar"] == 310.0
    closed = imp.set_column(4, "gas_peak_bar", pa.array([150.0, float("inf"), 310.0, None]))
    assert results.table([{"run": 0, "impacts": 3}], closed)[0]["gas_peak_max_bar"] == float("inf")
    assert "gas_peak_max_bar" not in results.table([{"run": 1, "impacts": 1}], imp)[0]
    rows = _table_rows()
    rows[1].update(seat_peak_unfiltered_p99_g=12.345, gas_peak_max_bar=251.6)
    head, body = results.summary_columns(rows)
    assert head == HEAD + ["pan p99 g", "gas max bar", "pelvis p99 g", "head p99 g", "lift-off %"]
    assert body[0][len(HEAD):len(HEAD) + 2] == ["12.3", "252"] and body[1][len(HEAD):len(HEAD) + 2] == ["–", "–"]


def test_recommendation_lines_name_only_the_keys_that_differ():
    """Two groups that differ in b and share the sea: each line names b alone (not hs_m, nor
    the recommendation's own keys), the value (50.0 → "50"), the risk where known
    (R_mod 0.500, P 10.0 %), the binding criterion or "none (lowest risk)", and the reason."""
    recs = [{"param_b": 1, "sea_hs_m": 1.0, "recommended": 50.0, "R_modified": 0.5, "probability_modified": 0.1,
             "binding": "R", "reason": "r1"},
            {"param_b": 2, "sea_hs_m": 1.0, "recommended": 100.0, "R_modified": None, "probability_modified": None,
             "binding": None, "reason": "r2"}]
    assert results.recommendation_lines(recs, "setting_pct") == [
        "b=1: setting_pct = 50 (R_mod 0.500, P 10.0 %), binding: R; r1",
        "b=2: setting_pct = 100, binding: none (lowest risk); r2"]
    assert results.recommendation_lines(recs[:1], "setting_pct") == [
        "setting_pct = 50 (R_mod 0.500, P 10.0 %), binding: R; r1"]
