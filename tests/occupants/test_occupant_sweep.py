"""Sweeps with an occupant: the TOML keys and the command-line flags, the occupant's impact
columns, and bad occupant input refused before any run."""
import subprocess
import sys

import numpy as np
import pyarrow.parquet as pq
import pytest

from sms_mj import sweep
from sms_mj.errors import InputError

BASE = {"schema": sweep.SCHEMA, "model": "seatA-gas", "duration_s": 40.0, "seed": 5,
        "params": {"setting_pct": 100.0, "occupant_kg": 80.0}, "sea": {"a_mean_g": 1.2, "speed_kn": 30.0}}


def test_the_occupant_reaches_every_run_and_its_columns(tmp_path):
    spec = sweep.parse({**BASE, "occupant": "boileau-rakheja", "equipment_kg": 5.0}, "t")
    assert all(r.params["occupant"] == "boileau-rakheja" and r.params["equipment_kg"] == 5.0 for r in spec.runs)
    s = sweep.run_sweep(spec, tmp_path / "o", workers=1, progress=False)
    assert s.impacts > 0
    imp = pq.read_table(tmp_path / "o" / "impacts.parquet").to_pylist()
    from sms_mj.engine.body import gas_pressure

    model, spring = sweep.build_model("seatA-gas", spec.runs[0].params)
    (gas,) = [el for el in model.elements if el.name == spring]
    for row in imp:
        assert row["pelvis_peak_g"] > 0 and row["head_peak_g"] > 0 and row["lumbar_peak_n"] > 0
        assert row["lift_off_events"] >= 0
        # the pressure rises as the column shortens: its peak sits at the shortest length
        assert row["gas_peak_bar"] == pytest.approx(gas_pressure(gas, row["min_spring_length_m"]) / 1e5, rel=1e-12)
        assert row["seat_peak_unfiltered_g"] > 0
    # the summary carries the body beside the seat: the 99th percentiles of the impact rows
    (r,) = s.table
    assert r["pelvis_peak_p99_g"] == pytest.approx(np.percentile([x["pelvis_peak_g"] for x in imp], 99), rel=1e-12)
    assert r["lift_off_share"] == sum(x["lift_off_events"] > 0 for x in imp) / len(imp)
    head, _ = sweep.summary_columns(s.table)
    assert head[-3:] == ["pelvis p99 g", "head p99 g", "lift-off %"]


def test_occupants_swept_in_one_sweep_gather_into_one_table(tmp_path):
    """occupant = ["rigid", "boileau-rakheja"] in [params]: both run on the same seas and
    gather into one impacts table, the rigid rows' body cells null; the table has a row per
    occupant, the body's columns only on the published one's."""
    spec = sweep.parse({**BASE, "duration_s": 20.0,
                        "params": {**BASE["params"], "occupant": ["rigid", "boileau-rakheja"]}}, "t")
    s = sweep.run_sweep(spec, tmp_path / "o", workers=1, progress=False)
    imp = pq.read_table(tmp_path / "o" / "impacts.parquet")
    runs = {r["run"]: r["param_occupant"] for r in pq.read_table(tmp_path / "o" / "runs.parquet").to_pylist()}
    rows = imp.to_pylist()
    assert {runs[r["run"]] for r in rows} == {"rigid", "boileau-rakheja"}
    for r in rows:
        assert (r["pelvis_peak_g"] is None) == (runs[r["run"]] == "rigid") and r["gas_peak_bar"] > 0
    by = {r["param_occupant"]: r for r in s.table}
    assert "pelvis_peak_p99_g" in by["boileau-rakheja"] and "pelvis_peak_p99_g" not in by["rigid"]


def test_a_sweep_that_names_no_occupant_takes_the_published_one():
    """Without an occupant key a seat's points carry the published occupant, unbelted; the
    rigid one is named; a swept list keeps its values."""
    from sms_mj import occupants

    assert sweep.spec.SWEEP_OCCUPANT == occupants.DEFAULT == "boileau-rakheja"
    spec = sweep.parse(BASE, "t")
    assert all(r.params["occupant"] == "boileau-rakheja" and "belted" not in r.params for r in spec.runs)
    assert all("occupant" not in r.params for r in sweep.parse({**BASE, "occupant": "rigid"}, "t").runs)
    belted = sweep.parse({**BASE, "belted": True}, "t")
    assert all(r.params["occupant"] == "boileau-rakheja" and r.params["belted"] is True for r in belted.runs)
    swept = sweep.parse({**BASE, "params": {**BASE["params"], "occupant": ["rigid", "boileau-rakheja"]}}, "t")
    assert [r.params["occupant"] for r in swept.runs] == ["rigid", "boileau-rakheja"]


def test_belted_as_a_params_axis_and_a_top_level_belt_over_swept_occupants():
    """belted in [params] is true/false (a string is refused by name, never read as a truth
    value); a top-level belt over swept occupants belts those that can wear one; a sweep of
    seats and other models gives the seats the published occupant and the others none, and
    takes no occupant keys in [params]; belted = false asks nothing of a model that is not a seat."""
    axis = sweep.parse({**BASE, "params": {**BASE["params"], "belted": [False, True]}}, "t")
    assert [r.params["belted"] for r in axis.runs] == [False, True]
    assert all(r.params["occupant"] == "boileau-rakheja" for r in axis.runs)
    with pytest.raises(InputError, match=r"\[params\], key 'belted': 'false' is not true or false"):
        sweep.parse({**BASE, "params": {**BASE["params"], "belted": "false"}}, "t")
    both = sweep.parse({**BASE, "belted": True,
                        "params": {**BASE["params"], "occupant": ["rigid", "boileau-rakheja"]}}, "t")
    assert [(r.params["occupant"], r.params.get("belted")) for r in both.runs] == [("rigid", None),
                                                                                  ("boileau-rakheja", True)]
    bare = {k: v for k, v in BASE.items() if k != "model"}
    mixed = sweep.parse({**bare, "params": {"model": ["seatA-gas", "sdof"]}}, "t")
    assert [(r.params["model"], r.params.get("occupant")) for r in mixed.runs] == [("seatA-gas", "boileau-rakheja"),
                                                                                    ("sdof", None)]
    with pytest.raises(InputError, match="occupant keys at the top level only"):
        sweep.parse({**bare, "params": {"model": ["seatA-gas", "sdof"], "occupant": "rigid"}}, "t")
    sdof = {**BASE, "model": "sdof", "params": {}}
    assert all("belted" not in r.params for r in sweep.parse({**sdof, "belted": False}, "t").runs)
    with pytest.raises(InputError, match="cannot carry an occupant"):
        sweep.parse({**sdof, "belted": True}, "t")


def test_the_embedded_default_carries_the_belted_published_occupant():
    """`sms-mj sweep` without a file: the published occupant, belted; --no-belted drops the
    belt, and --occupant rigid needs --no-belted, which the refusal names."""
    from importlib.resources import files

    default = files("sms_mj") / "data" / "default-sweep.toml"
    spec = sweep.load(default)
    assert all(r.params["occupant"] == "boileau-rakheja" and r.params["belted"] is True for r in spec.runs)
    assert all(r.params["belted"] is False for r in sweep.load(default, belted=False).runs)
    rigid = sweep.load(default, occupant="rigid", belted=False).runs
    assert all("occupant" not in r.params and "belted" not in r.params for r in rigid)
    with pytest.raises(InputError, match=r"key 'belted': belted: the rigid occupant .*--no-belted"):
        sweep.load(default, occupant="rigid")


@pytest.mark.parametrize("extra, words", [
    ({"occupant": "bob"}, "key 'occupant': occupant 'bob' is unknown"),
    ({"occupant": "rigid", "belted": True}, "cannot be belted"),
    ({"occupant": "boileau-rakheja", "belted": "yes"}, "accepted true or false"),
    ({"occupant": "boileau-rakheja", "equipment_kg": -1.0}, "0–60 kg"),
    ({"occupant": "boileau-rakheja", "params": {"occupant": "rigid", "setting_pct": 100.0}}, "in one place"),
    ({"model": "sdof", "occupant": "boileau-rakheja", "params": {}}, "cannot carry an occupant"),
])
def test_bad_occupant_keys(extra, words):
    with pytest.raises(InputError, match=words):
        sweep.parse({**BASE, **extra}, "t")


def test_flags_on_sweep_and_recommend(tmp_path):
    f = tmp_path / "s.toml"
    f.write_text('schema = "sms-mj-sweep/1"\nmodel = "seatA-gas"\nduration_s = 20.0\n[params]\n'
                 'setting_pct = [100.0]\n[sea]\na_mean_g = 1.2\n')
    for cmd in (["sweep", str(f), "--out", str(tmp_path / "a")],
                ["recommend", str(f), "--out", str(tmp_path / "b"), "--param", "setting_pct"]):
        r = subprocess.run([sys.executable, "-m", "sms_mj", *cmd, "--occupant", "rigid", "--belted"],
                           capture_output=True, text=True, cwd=tmp_path, timeout=300)
        assert r.returncode == 2 and "cannot be belted" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()


def test_no_belted_on_the_command_line_overrides_the_file():
    """--no-belted sets belted false over a file's belted = true; --belted and --no-belted parse
    to the one key, and neither given leaves the file's."""
    from sms_mj.cli import parser
    from sms_mj.cli._common import occupant_options

    p = parser()
    for argv, want in ((["--no-belted"], {"belted": False}), (["--belted"], {"belted": True}), ([], {})):
        assert occupant_options(p.parse_args(["sweep", "s.toml", *argv])) == want
