"""Values of ``sms_mj.sweep.decide`` on small hand-made inputs (run dicts, a tiny impacts
table, summary rows): the recommendation's groups, the per-run shares of bottoming and
topping, the paired comparisons (pairing, intervals, distinguishable) and the setting
chart's edge notes.  Every expected value is computed by hand in the test."""
from __future__ import annotations

import math

import pyarrow as pa
import pytest

from sms_mj.sweep import decide

T975_2 = 4.302652729749462  # Student t, 97.5th percentile, 2 degrees of freedom (table value 4.303)


def test_recommend_groups_by_every_other_param():
    """Recommending a with b also swept: one answer per value of b.  By hand (only R's
    limit 0.8, met everywhere): for b = 1 the lowest R_modified is a = 2 (0.2 < 0.3); for
    b = 2 it is a = 1 (0.1 < 0.4)."""
    def row(a, b, rmod):
        return {"param_a": a, "param_b": b, "sea_hs_m": 1.0, "R": 0.5, "R_modified": rmod,
                "probability_modified": rmod / 2}
    table = [row(1.0, 1.0, 0.3), row(2.0, 1.0, 0.2), row(1.0, 2.0, 0.1), row(2.0, 2.0, 0.4)]
    recs = decide.recommend(table, "a", {"R": 0.8})
    assert [(r["param_b"], r["sea_hs_m"], r["recommended"], r["binding"]) for r in recs] == [
        (1.0, 1.0, 2.0, "R_modified"), (2.0, 1.0, 1.0, "R_modified")]
    assert all("param_a" not in r for r in recs)


def _impacts(**cols):
    return pa.table({"run": [0, 0, 0, 0, 1, 1], "seat_peak_g": [1.0, 2.0, 3.0, 4.0, 1.0, 3.0],
                     "bottoming_events": [0, 2, 0, 1, 0, 0], **cols})


def test_run_shares_count_impacts_with_one_event_or_more():
    """Per run, the share of impacts with at least one event (an impact with 0 events does
    not count; one with 2 or 3 counts once).  By hand: run 0, bottoming [0, 2, 0, 1] → 2/4 =
    0.5, topping [0, 3, 0, 0] → 1/4 = 0.25; run 1, bottoming [0, 0] → 0.0, topping [1, 0] →
    1/2 = 0.5.  Peaks p95 of [1, 2, 3, 4] (linear, index 0.95·3 = 2.85) → 3.85; DRI p95 over
    the impacts that carry one: run 0 [5, 7] → 5 + 0.95·2 = 6.9, run 1 none → None."""
    imp = _impacts(topping_events=[0, 3, 0, 0, 1, 0], dri=[5.0, None, 7.0, None, None, None])
    runs = [{"run": 0, "R": 0.3, "probability_modified": 0.1}, {"run": 1}]
    m = decide.run_metrics(runs, imp)
    assert m[0]["bottoming_share"] == 0.5 and m[0]["topping_share"] == 0.25
    assert m[1]["bottoming_share"] == 0.0 and m[1]["topping_share"] == 0.5
    assert m[0]["seat_peak_p95_g"] == pytest.approx(3.85, abs=1e-12)
    assert m[0]["dri_p95"] == pytest.approx(6.9, abs=1e-12) and m[1]["dri_p95"] is None
    assert (m[0]["R"], m[0]["probability_modified"], m[1]["R"]) == (0.3, 0.1, None)


def test_run_shares_without_a_topping_column_are_zero():
    """Impact rows written before topping_events existed carry no topping: the topping
    share is 0 events per impact → 0.0 (the bottoming share still 2/4 and 0/2)."""
    m = decide.run_metrics([{"run": 0}, {"run": 1}], _impacts())
    assert (m[0]["topping_share"], m[1]["topping_share"]) == (0.0, 0.0)
    assert (m[0]["bottoming_share"], m[1]["bottoming_share"]) == (0.5, 0.0)
    assert m[0]["dri_p95"] is None


def _grid():
    """a = 1, 2, 3 with repeats 0, 1, 2 (no impacts: the metrics compared are R and
    probability_modified, the run rows').  R: a = 1 [0.10, 0.20, 0.30], a = 2 [0.40, 0.51,
    0.59], a = 3 [0.10, 0.20, 0.30]; probability: a = 1 [0.1, 0.2, 0.3], a = 2 [0.2, 0.1, 0.3],
    a = 3 [0.25, 0.15, 0.35]."""
    r = {1.0: [0.10, 0.20, 0.30], 2.0: [0.40, 0.51, 0.59], 3.0: [0.10, 0.20, 0.30]}
    p = {1.0: [0.1, 0.2, 0.3], 2.0: [0.2, 0.1, 0.3], 3.0: [0.25, 0.15, 0.35]}
    runs = []
    for a in (1.0, 2.0, 3.0):
        for rep in range(3):
            runs.append({"run": len(runs), "repeat": rep, "param_a": a, "sea_hs_m": 1.0,
                         "R": r[a][rep], "probability_modified": p[a][rep]})
    return runs


def test_comparisons_pair_adjacent_values_by_repeat():
    """Adjacent values only (1→2, 2→3), each pair of runs with the same repeat: 3 pairs.  By
    hand, R 1→2: d = [0.30, 0.31, 0.29], mean 0.30, s = 0.01, half = t(0.975, 2)·0.01/√3 →
    [0.2752, 0.3248], above 0: distinguishable; R 2→3: d = −[0.30, 0.31, 0.29], below 0:
    distinguishable; probability 1→2: d = [0.1, −0.1, 0], mean 0, s = 0.1, the interval
    ±0.2484 straddles 0: not distinguishable; probability 2→3: d = [0.05, 0.05, 0.05]
    (s = 0 up to rounding), mean 0.05 > 0: distinguishable."""
    out = decide.comparisons(_grid(), None)
    got = {(c["metric"], c["a"], c["b"]): c for c in out}
    assert sorted(got) == [("R", 1.0, 2.0), ("R", 2.0, 3.0), ("probability_modified", 1.0, 2.0),
                           ("probability_modified", 2.0, 3.0)]
    assert all(c["param"] == "a" and c["paired_runs"] == 3 and c["where"] == {} for c in out)
    half = T975_2 * 0.01 / math.sqrt(3)
    c = got[("R", 1.0, 2.0)]
    assert c["diff"] == pytest.approx(0.30, abs=1e-12)
    assert c["ci95"] == pytest.approx([0.30 - half, 0.30 + half], abs=1e-9) and c["distinguishable"] is True
    c = got[("R", 2.0, 3.0)]
    assert c["ci95"] == pytest.approx([-0.30 - half, -0.30 + half], abs=1e-9) and c["distinguishable"] is True
    c = got[("probability_modified", 1.0, 2.0)]
    half_p = T975_2 * 0.1 / math.sqrt(3)
    assert c["diff"] == pytest.approx(0.0, abs=1e-12)
    assert c["ci95"] == pytest.approx([-half_p, half_p], abs=1e-9) and c["distinguishable"] is False
    c = got[("probability_modified", 2.0, 3.0)]
    assert c["diff"] == pytest.approx(0.05, abs=1e-12) and c["distinguishable"] is True


def test_a_run_row_without_repeat_is_repeat_zero():
    """A run row that carries no ``repeat`` (rows written before the column) is the first
    repeat, 0: it pairs with the adjacent value's repeat-0 run.  By hand: one pair, R 0.5 −
    0.2 = 0.3, no interval for one pair (None), so distinguishable None."""
    runs = [{"run": 0, "param_a": 1.0, "R": 0.2}, {"run": 1, "param_a": 2.0, "repeat": 0, "R": 0.5}]
    (c,) = decide.comparisons(runs, None)
    assert (c["metric"], c["a"], c["b"], c["paired_runs"]) == ("R", 1.0, 2.0, 1)
    assert c["diff"] == pytest.approx(0.3, abs=1e-15) and c["ci95"] is None and c["distinguishable"] is None


def _rec(kg, pct, binding):
    crit = {"R": {"value": 0.5, "limit": 0.8, "met": True}}
    return {"param_occupant_kg": kg, "recommended": pct, "criteria": crit, "binding": binding, "meets_all": True,
            "reason": "r", "R_modified": 0.3, "candidates": [{"value": 100.0}, {"value": 50.0}, {"value": 150.0}]}


def test_chart_notes_a_setting_at_either_edge_of_the_swept_range():
    """Settings 50, 100, 150 swept: a recommendation decided by the risk itself (binding
    R_modified) at 150 (the highest) or at 50 (the lowest) is noted, "sweep beyond it"; one
    at 100 (inside), or at an edge but decided by another criterion (R), is not."""
    ch = decide.chart([_rec(60.0, 150.0, "R_modified"), _rec(80.0, 50.0, "R_modified"),
                       _rec(100.0, 100.0, "R_modified"), _rec(120.0, 150.0, "R")])
    assert list(ch.notes[:2]) == [
        "60 kg: 150 % is the highest setting swept and the risk still falls towards it: sweep beyond it",
        "80 kg: 50 % is the lowest setting swept and the risk still falls towards it: sweep beyond it"]
    assert not any(n.startswith(("100 kg", "120 kg")) for n in ch.notes)


def test_default_criteria_are_the_documented_limits():
    """No [criteria] in the sweep file: the limits of the sources (module docstring,
    docs/decisions.md): R 0.8 (ISO 2631-5:2004 annex), DRI 15.2 on the 95th percentile
    (thesis table 3.2, Brinkley's low risk), 5 % bottoming and topping shares (project
    defaults); so a point at DRI p95 15.0 meets the DRI criterion and one at 15.3 does not."""
    def err(key, msg):
        return ValueError(key)
    assert decide.check_criteria({}, err) == {"R": 0.8, "dri_p95": 15.2, "bottoming_share": 0.05,
                                              "topping_share": 0.05}
    crit = decide.check_criteria({}, err)
    assert decide.criteria_of({"dri_p95": 15.0}, crit)["dri_p95"]["met"] is True
    assert decide.criteria_of({"dri_p95": 15.3}, crit)["dri_p95"]["met"] is False


def test_conflicting_criteria_choose_the_value_least_over_its_limits():
    """No value meets both R ≤ 0.8 and bottoming ≤ 0.05 though each is met by some value:
    the value whose worst value/limit is smallest.  By hand: a = 1 [0.9/0.8, 0/0.05] → worst
    1.125; a = 2 [0.5/0.8, 0.1/0.05] → 2.0; a = 3 (R not computed: infinitely over) → inf.
    a = 1 is chosen, though a = 2 and a = 3 have the lower R_modified, R binding."""
    table = [{"param_a": 1.0, "R": 0.9, "bottoming_share": 0.0, "R_modified": 0.5, "probability_modified": 0.3},
             {"param_a": 2.0, "R": 0.5, "bottoming_share": 0.1, "R_modified": 0.2, "probability_modified": 0.1},
             {"param_a": 3.0, "R": None, "bottoming_share": 0.0, "R_modified": 0.1, "probability_modified": 0.05}]
    (rec,) = decide.recommend(table, "a", {"R": 0.8, "bottoming_share": 0.05})
    assert (rec["recommended"], rec["binding"], rec["meets_all"]) == (1.0, "R", False)
    assert rec["reason"] == ("no value of a meets every criterion that some value meets; 1.0 is the least over "
                             "its limits, its worst being R 0.9 against 0.8")
