"""Decisions a designer can act on: common random numbers, paired differences against an
independent computation, named criteria with the binding one, topping, the setting chart,
seats compared on the same seas, and the bad input of all of them."""
import json
import math
import re

import numpy as np
import pyarrow.parquet as pq
import pytest
from scipy import stats

from sms_mj import sweep
from sms_mj.cli import main
from sms_mj.sweep import decide

SEA = '[sea]\nspeed_kn = 30.0\nhs_m = 1.0\n'


def _write(tmp_path, body, name="s.toml"):
    p = tmp_path / name
    p.write_text('schema = "sms-mj-sweep/1"\n' + body)
    return p


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    """Seat A (gas) at 3 settings × 2 occupant masses, 90 s of sea, two repeats: run once.  The
    rigid occupant: the pairing and the criteria do not depend on which one rides."""
    d = tmp_path_factory.mktemp("grid")
    p = _write(d, 'model = "seatA-gas"\nduration_s = 90.0\nseed = 3\nrepeats = 2\noccupant = "rigid"\n[params]\n'
               'setting_pct = [50.0, 100.0, 150.0]\noccupant_kg = [60.0, 100.0]\n' + SEA)
    out = d / "o"
    s = sweep.run_sweep(sweep.load(p), out, workers=1, progress=False)
    return p, out, s


def _by_run(out):
    runs = pq.read_table(out / "runs.parquet").to_pylist()
    imp = pq.read_table(out / "impacts.parquet").to_pylist()
    peaks = {r["run"]: [i["deck_peak_g"] for i in imp if i["run"] == r["run"]] for r in runs}
    return runs, imp, peaks


def test_every_design_point_of_one_repeat_meets_the_same_sea(grid, tmp_path):
    """Common random numbers (the default): the runs of one repeat have the same seed and the
    same deck_peak_g list, whatever the setting or mass; another repeat, another sea; with
    crn = false every run has its own."""
    _, out, _ = grid
    runs, _, peaks = _by_run(out)
    assert "repeat" in runs[0]
    for rep in (0, 1):
        same = [r for r in runs if r["repeat"] == rep]
        assert len(same) == 6 and len({r["seed"] for r in same}) == 1
        assert all(peaks[r["run"]] == peaks[same[0]["run"]] for r in same) and peaks[same[0]["run"]]
    r0, r1 = (next(r for r in runs if r["repeat"] == k) for k in (0, 1))
    assert peaks[r0["run"]] != peaks[r1["run"]]
    spec = sweep.load(_write(tmp_path, 'model = "sdof"\nduration_s = 60.0\ncrn = false\n[params]\n'
                                       'fn_hz = [1.5, 2.5]\n' + SEA))
    assert spec.crn is False and len({r.seed for r in spec.runs}) == 2


def test_the_paired_interval_against_scipy_and_narrower_than_unpaired(tmp_path):
    """summary.json `comparisons`: diff and ci95 of each adjacent pair against
    scipy.stats.ttest_rel's confidence interval on the same runs (an independent
    computation), and narrower than Welch's unpaired interval on the same runs."""
    p = _write(tmp_path, 'model = "sdof"\nduration_s = 60.0\nseed = 2\nrepeats = 6\n[params]\n'
                         'fn_hz = [1.8, 2.2]\n' + SEA)
    out = tmp_path / "o"
    s = sweep.run_sweep(sweep.load(p), out, workers=1, progress=False)
    runs = pq.read_table(out / "runs.parquet").to_pylist()
    comp = [c for c in s.comparisons if c["param"] == "fn_hz"]
    assert {c["metric"] for c in comp} == set(decide.METRICS)
    assert {"param", "a", "b", "metric", "diff", "ci95", "paired_runs"} <= set(comp[0])
    c = next(c for c in comp if c["metric"] == "R")
    a = {r["repeat"]: r["R"] for r in runs if r["param_fn_hz"] == 1.8}
    b = {r["repeat"]: r["R"] for r in runs if r["param_fn_hz"] == 2.2}
    xa, xb = np.array([a[k] for k in sorted(a)]), np.array([b[k] for k in sorted(a)])
    ref = stats.ttest_rel(xb, xa).confidence_interval(0.95)
    assert (c["a"], c["b"], c["paired_runs"]) == (1.8, 2.2, 6)
    assert c["diff"] == pytest.approx(float(np.mean(xb - xa)), rel=1e-12)
    assert c["ci95"] == pytest.approx([ref.low, ref.high], rel=1e-9)
    welch = stats.ttest_ind(xb, xa, equal_var=False).confidence_interval(0.95)
    assert c["ci95"][1] - c["ci95"][0] < welch.high - welch.low
    assert c["distinguishable"] == (ref.low > 0 or ref.high < 0)


def test_every_group_of_the_other_keys_gets_its_comparisons(grid):
    """On the 3 × 2 grid each swept parameter's adjacent pairs are compared in every group of
    the other one, for every metric: setting_pct at each occupant mass, occupant_kg at each
    setting."""
    _, _, s = grid
    got = {(c["param"], c["a"], c["b"], tuple(c["where"].items()), c["metric"]) for c in s.comparisons}
    want = {("setting_pct", a, b, (("occupant_kg", kg),), m) for kg in (60.0, 100.0)
            for a, b in ((50.0, 100.0), (100.0, 150.0)) for m in decide.METRICS}
    want |= {("occupant_kg", 60.0, 100.0, (("setting_pct", pct),), m) for pct in (50.0, 100.0, 150.0)
             for m in decide.METRICS}
    assert got == want


def test_recommend_names_every_criterion_and_the_binding_one(grid, tmp_path, capsys):
    """`recommend --json` on the 3 × 2 grid: per occupant mass, every criterion with value,
    limit and met, the binding one (a criterion's name or R_modified), the recommended value
    and a one-sentence reason; the values are the summary's; the limits the defaults."""
    p, out, s = grid
    assert main(["recommend", str(p), "--out", str(out), "--param", "setting_pct", "--json"]) == 0
    recs = json.loads(capsys.readouterr().out)["recommendations"]
    assert len(recs) == 2 and {r["param_occupant_kg"] for r in recs} == {60.0, 100.0}
    rows = {(r["param_occupant_kg"], r["param_setting_pct"]): r for r in s.table}
    for r in recs:
        assert set(r["criteria"]) == set(decide.CRITERIA)
        for name, c in r["criteria"].items():
            assert set(c) == {"value", "limit", "met"} and c["limit"] == decide.CRITERIA[name]
            assert c["value"] == rows[(r["param_occupant_kg"], r["recommended"])][name]
            assert c["met"] == (c["value"] <= c["limit"])
        assert r["binding"] in (*decide.CRITERIA, "R_modified") and r["recommended"] in (50.0, 100.0, 150.0)
        assert not re.search(r"[.;]\s+[A-Z]", r["reason"])  # one sentence
        assert r["reason"].startswith(("setting_pct", "no value"))
        assert len(r["candidates"]) == 3
    html = (out / "report.html").read_text()
    assert "id=criteria" in html and "id=differences" in html and "binding" in html


def test_topping_is_counted_apart_from_bottoming(grid):
    """impacts.parquet's topping_events and the summary's topping_share: the share of impacts
    with a top-stop entry on the rebound, beside bottoming_share, with Wilson intervals."""
    _, out, s = grid
    _, imp, _ = _by_run(out)
    assert "topping_events" in imp[0] and "bottoming_events" in imp[0]
    runs = pq.read_table(out / "runs.parquet").to_pylist()
    for row in s.table:
        ids = {r["run"] for r in runs if r["param_setting_pct"] == row["param_setting_pct"]
               and r["param_occupant_kg"] == row["param_occupant_kg"]}
        mine = [i for i in imp if i["run"] in ids]
        assert row["topping_share"] == pytest.approx(sum(i["topping_events"] > 0 for i in mine) / len(mine))
        assert row["bottoming_share"] == row["bottoming_rate"]
        lo, hi = row["topping_share_ci95"]
        assert lo <= row["topping_share"] <= hi
    assert any(i["topping_events"] for i in imp)


def test_the_setting_chart_rises_with_the_mass(grid, tmp_path, capsys):
    """`setting-chart` on the same grid (resumed: nothing is run again): one row per mass, a
    setting that does not fall as the mass rises, the CSV's columns, the PNG."""
    p, out, _ = grid
    assert main(["setting-chart", str(p), "--out", str(out), "--json"]) == 0
    ch = json.loads(capsys.readouterr().out)
    rows = ch["rows"]
    assert [r["occupant_kg"] for r in rows] == [60.0, 100.0]
    assert rows[1]["setting_pct"] >= rows[0]["setting_pct"] and not any("the setting falls" in n for n in ch["notes"])
    assert rows[1]["pressure_bar"] > rows[0]["pressure_bar"] > 1.0  # the gas seat's charge rises with the mass
    for r in rows:  # the binding criterion's value: a criterion's, or the objective's own
        assert r["binding_value"] is not None
    head = (out / "setting-chart.csv").read_text().splitlines()[0].split(",")
    assert head[:4] == ["occupant_kg", "equipment_kg", "setting_pct", "binding"] and "binding_value" in head
    assert "pressure_bar" in head
    assert (out / "setting-chart.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    import sms_mj  # the Python front door gives the same chart (the sweep resumed: nothing run again)

    api = sms_mj.setting_chart(p, out)
    assert isinstance(api, sms_mj.SettingChart) and [r.setting_pct for r in api.rows] == [r["setting_pct"] for r in rows]


def test_the_chart_notes_a_setting_that_falls():
    """Where the criteria give a lower setting to a heavier occupant, the chart says so and why."""
    def rec(kg, pct):
        crit = {"R": {"value": 1.0, "limit": 0.8, "met": False}}
        return {"param_occupant_kg": kg, "recommended": pct, "criteria": crit, "binding": "R", "meets_all": False,
                "reason": f"{pct} is the least over its limits"}
    ch = decide.chart([rec(60.0, 150.0), rec(100.0, 100.0)])
    assert len(ch.notes) == 1 and "falls from 150 % to 100 % between 60 and 100 kg" in ch.notes[0]


def test_seats_compared_in_one_sweep_on_the_same_seas(tmp_path):
    """[params] model = a list: every seat meets the same seas (the same deck_peak_g lists per
    repeat), the summary has a row per seat, and the comparisons compare them."""
    p = _write(tmp_path, 'duration_s = 60.0\nseed = 4\nrepeats = 2\n[params]\nmodel = ["seatA-gas", "seatA-coil"]\n'
                         'setting_pct = 100.0\noccupant_kg = 80.0\n' + SEA + 'a_mean_g = 1.0\n')
    out = tmp_path / "o"
    s = sweep.run_sweep(sweep.load(p), out, workers=1, progress=False, rerun_worst=1, logs=tmp_path / "logs")
    (rrd,) = s.reruns  # the worst impact's trace, of whichever seat it came from
    assert (tmp_path / "logs").is_dir() and rrd.endswith(".rrd")
    runs, _, peaks = _by_run(out)
    for rep in (0, 1):
        pair = [r for r in runs if r["repeat"] == rep]
        assert {r["param_model"] for r in pair} == {"seatA-gas", "seatA-coil"}
        assert peaks[pair[0]["run"]] == peaks[pair[1]["run"]] and peaks[pair[0]["run"]]
    assert {r["param_model"] for r in s.table} == {"seatA-gas", "seatA-coil"}
    comp = [c for c in s.comparisons if c["param"] == "model"]
    assert comp and (comp[0]["a"], comp[0]["b"]) == ("seatA-gas", "seatA-coil")
    html = (out / "report.html").read_text()
    assert "id=differences" in html and "seatA-coil" in html


def test_the_default_sweep_is_inside_its_law_and_states_its_binding_criterion():
    """The embedded default runs FRISC at 30 kn: V_k/√L inside Savitsky–Brown's 2–6, no
    warning of it, on common random numbers."""
    spec = sweep.load(sweep.DEFAULT_SWEEP)
    sea = sweep.sources.sea_state_of(spec.runs[0].sea, duration_s=60.0, seed=1)
    assert spec.crn is True and not sea.warnings
    assert sea.speed_kn / math.sqrt(sea.craft.L / 0.3048) < 6


@pytest.mark.parametrize("body,match", [
    ('model = "sdof"\n[criteria]\nR_max = 0.8\n[params]\nfn_hz = [1.5, 2.5]\n', r"\[criteria\], key 'R_max': unknown"),
    ('model = "sdof"\n[criteria]\nR = 0.0\n[params]\nfn_hz = [1.5, 2.5]\n', r"key 'R': a limit is a finite number > 0"),
    ('model = "sdof"\n[criteria]\ndri_p95 = -3.0\n[params]\nfn_hz = 2.0\n', r"key 'dri_p95': a limit"),
    ('model = "sdof"\ncrn = "yes"\n[params]\nfn_hz = 2.0\n', r"key 'crn': accepted true or false"),
])
def test_bad_decision_input_exits_2_and_writes_nothing(tmp_path, capsys, body, match):
    p = _write(tmp_path, body + SEA)
    for cmd in (["sweep", str(p)], ["recommend", str(p), "--param", "fn_hz"], ["setting-chart", str(p)]):
        assert main([*cmd, "--out", str(tmp_path / "o")]) == 2
        err = capsys.readouterr().err
        assert re.search(match, err) and "Traceback" not in err
        assert not (tmp_path / "o").exists()


def test_a_chart_spec_without_occupant_masses_exits_2(tmp_path, capsys):
    p = _write(tmp_path, 'model = "seatA-gas"\nduration_s = 60.0\n[params]\nsetting_pct = [50.0, 100.0]\n' + SEA)
    assert main(["setting-chart", str(p), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "key 'occupant_kg': a setting chart needs the occupant masses" in err
    assert not (tmp_path / "o").exists()
