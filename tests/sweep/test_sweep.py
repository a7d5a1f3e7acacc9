"""Sweeps: reproducible whatever the workers or scheduler, resumable after a kill, windowed
simulation equal to one continuous run, bad sweep files refused."""
import json
import re
import subprocess
import sys
import time

import pyarrow.parquet as pq
import numpy as np
import pytest

from sms_mj.errors import InputError

from sms_mj import G, sweep
from sms_mj.cli import main
from sms_mj.engine.deck import DeckExcitation
from sms_mj.models import build
from sms_mj.engine.simulate import simulate
from sms_mj.waves import seastate

SWEEP = '''schema = "sms-mj-sweep/1"
model = "sdof"
duration_s = {dur}
seed = 5
repeats = {rep}
[params]
fn_hz = [1.5, 2.5]
[sea]
speed_kn = 35.0
hs_m = 1.0
'''


def write(tmp_path, dur=20.0, rep=1, name="s.toml"):
    p = tmp_path / name
    p.write_text(SWEEP.format(dur=dur, rep=rep))
    return p


def tables(out):
    return pq.read_table(out / "impacts.parquet"), pq.read_table(out / "runs.parquet")


def test_same_results_for_any_worker_count_and_dask(tmp_path, capsys, monkeypatch):
    """One worker, two processes and Dask: the same tables."""
    f = write(tmp_path)
    assert main(["sweep", str(f), "--out", str(tmp_path / "w1"), "--workers", "1", "--json"]) == 0
    s = json.loads(capsys.readouterr().out)
    assert {"runs", "impacts", "wall_s", "impacts_per_s"} <= set(s) and s["runs"] == 2 and s["impacts"] > 0
    assert main(["sweep", str(f), "--out", str(tmp_path / "w2"), "--workers", "2", "--json"]) == 0
    from distributed import LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        assert main(["sweep", str(f), "--out", str(tmp_path / "dk"), "--scheduler", cluster.scheduler_address,
                     "--json"]) == 0
    capsys.readouterr()
    a = tables(tmp_path / "w1")
    for other in ("w2", "dk"):
        b = tables(tmp_path / other)
        assert a[0].equals(b[0]) and a[1].equals(b[1])


def test_runs_of_one_model_in_one_process_equal_fresh_ones():
    """A thread keeps each design point's model, compile and rest states for its next runs
    (sweep.run._prepared): seat A's runs taken one after another, and in reverse order, in
    one process equal each run taken in a fresh state (nothing prepared), value for value;
    two threads running those runs at once get the same values, each with its own models."""
    import tomllib

    from sms_mj.sweep import run as run_mod

    d = tomllib.loads(sweep.DEFAULT_SWEEP.read_text())
    spec = sweep.parse({**d, "duration_s": 45.0, "seed": 4, "repeats": 2, "params": {"setting_pct": [50.0, 150.0]},
                        "sea": {**d["sea"], "speed_kn": 35.0}}, "t")

    def rows(order, fresh):
        out = {}
        for r in order:
            if fresh:
                run_mod._prepared_cache().clear()
            imp, rr = sweep.run_one(spec, r)
            out[r.run] = ([x.to_dict() for x in imp], {k: v for k, v in rr.to_dict().items() if k != "wall_s"})
        return out

    want = rows(spec.runs, fresh=True)
    assert sum(len(v[0]) for v in want.values()) >= 4  # impacts to compare
    run_mod._prepared_cache().clear()
    assert rows(spec.runs, fresh=False) == want
    assert rows(spec.runs[::-1], fresh=False) == want
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(2) as ex:
        got = list(ex.map(lambda order: rows(order, fresh=False), [spec.runs, spec.runs[::-1]]))
    assert got == [want, want]


def test_each_task_carries_its_own_run_not_the_sweeps_list(tmp_path):
    """A task sent to a worker (a part of a run, or its finish) holds the spec without
    ``runs`` (which would make the bytes sent grow with the square of the runs) and its one
    run; a finish holds that run's parts alone; the rows equal run_sweep's."""
    from sms_mj.sweep.execute import SerialExecutor, execute

    spec = sweep.parse(__import__("tomllib").loads(SWEEP.format(dur=15.0, rep=2)), "t")
    sent = []

    class Recording(SerialExecutor):
        def submit(self, fn, /, *args, **kwargs):
            sent.append(args)
            return super().submit(fn, *args, **kwargs)

    n = execute(spec, tmp_path / "a", spec.runs, Recording(), in_flight=1)
    assert all(a[0].runs == () for a in sent)
    assert [a[1] for i, a in enumerate(sent) if i == 0 or a[1] != sent[i - 1][1]] == list(spec.runs)
    finishes = [a for a in sent if isinstance(a[2], list)]
    assert [a[1] for a in finishes] == list(spec.runs)
    for a in finishes:  # the run's parts, each sent once, in its own tasks just before
        assert sorted(p.part for p in a[2]) == list(range(sweep.run_parts(spec, a[1])))
        assert all(r.run == a[1].run for p in a[2] for r in p.impacts)
    assert n > 0
    s = sweep.run_sweep(spec, tmp_path / "b", workers=1, progress=False)
    from sms_mj.sweep.results import gather

    gather(spec, tmp_path / "a", 0.0, len(spec.runs), n)
    assert s.impacts == n and tables(tmp_path / "a")[0].equals(tables(tmp_path / "b")[0])


def test_killed_sweep_resumes_without_loss_or_duplicates(tmp_path):
    f = write(tmp_path, dur=15.0, rep=3)  # 6 runs
    out = tmp_path / "o"
    cmd = [sys.executable, "-m", "sms_mj.cli", "sweep", str(f), "--out", str(out), "--workers", "1", "--json"]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline and len(list((out / "runs").glob("run-*.json")) if (out / "runs").exists() else []) < 2:
        time.sleep(0.05)
    p.kill()
    p.wait()
    done_before = len(list((out / "runs").glob("run-*.json")))
    assert 2 <= done_before < 6
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["runs"] == 6 and s["runs_this_call"] == 6 - done_before
    imp, runs = tables(out)
    assert sorted(runs.column("run").to_pylist()) == list(range(6))
    pairs = list(zip(imp.column("run").to_pylist(), imp.column("impact").to_pylist()))
    assert len(pairs) == len(set(pairs))
    ref = tmp_path / "ref"
    assert main(["sweep", str(f), "--out", str(ref), "--workers", "1", "--json"]) == 0
    assert tables(ref)[0].equals(imp)


def test_the_run_s_impact_peaks_equal_a_continuous_simulation_of_its_sea(tmp_path):
    """The per-impact seat peaks of a run equal those of one continuous simulation of the sea's
    whole deck record, over each impact's span (midpoint to midpoint between listed impacts),
    through the 10 Hz rigid-body convention written out with scipy."""
    # ā = 1 g (trial data): a slam-rich sea, so that 20 s hold several impacts
    spec = sweep.parse({"schema": sweep.SCHEMA, "model": "sdof", "duration_s": 20.0, "seed": 9,
                        "params": {"fn_hz": 2.0}, "sea": {"speed_kn": 35.0, "hs_m": 1.0, "a_mean_g": 1.0}})
    run = spec.runs[0]
    rows, _ = sweep.run_one(spec, run)
    assert len(rows) >= 2
    sea = seastate.sea_state("frisc", speed_kn=35.0, hs_m=1.0, duration_s=20.0, seed=run.seed, a_mean_g=1.0)
    t, az = sea.deck_record()
    res = simulate(build("sdof", fn_hz=2.0), DeckExcitation(az=az, t=t), duration=float(t[-1]), record_bodies=False)
    from scipy import signal  # the peaks' 10 Hz rigid-body convention, written out

    seat = signal.sosfiltfilt(signal.butter(4, 10.0, fs=1.0 / res.dt, output="sos"), res.seat_acc[:, 2])
    cuts = [0.0] + [0.5 * (a + b) for a, b in zip(sea.times[:-1], sea.times[1:])] + [1e9]
    for r in rows:
        m = (res.t >= cuts[r["impact"]]) & (res.t < cuts[r["impact"] + 1])
        assert r["filter_hz"] == 10.0
        assert r["seat_peak_g"] == pytest.approx(seat[m].max() / G, rel=2e-3)


@pytest.mark.parametrize("text,match", [
    ('schema = "sms-mj-sweep/1"\ncolour = 1\n', "key 'colour': unknown key"),
    ('schema = "x"\n', "key 'schema'"),
    ('schema = "sms-mj-sweep/1"\nmodel = "chair"\n', "unknown model 'chair'"),
    ('schema = "sms-mj-sweep/1"\nduration_s = 1.0\n', "duration_s"),
    ('schema = "sms-mj-sweep/1"\n[params]\nfn_hz = -2.0\n', "fn_hz"),
    ('schema = "sms-mj-sweep/1"\n[sea]\nwind = 3\n', r"\[sea\], key 'wind'"),
    ('schema = "sms-mj-sweep/1"\n[sea]\nhs_m = nan\n', r"\[sea\], key 'hs_m': nan is not a finite number"),
    ('schema = "sms-mj-sweep/1"\n[sea]\nthreshold_g = -1.0\n', r"\[sea\]: threshold_g = -1"),
    ('schema = "sms-mj-sweep/1"\nmodel = "seatA-gas"\n[params]\nfn_hz = 2.0\n', "a library seat takes setting_pct, occupant_kg"),
    ('schema = "sms-mj-sweep/1"\nmodel = "seatA-gas"\n[params]\nsetting_pct = 300.0\n', "setting_pct.*0–200"),
])
def test_bad_sweep_file(tmp_path, capsys, text, match):
    f = tmp_path / "bad.toml"
    f.write_text(text)
    rc = main(["sweep", str(f), "--out", str(tmp_path / "o")])
    assert rc == 2 and re.search(match, capsys.readouterr().err)
    assert not (tmp_path / "o").exists()


def test_recommend_plots_and_rerun(tmp_path, capsys, monkeypatch):
    f = write(tmp_path)
    monkeypatch.chdir(tmp_path)
    assert main(["sweep", str(f), "--out", str(tmp_path / "o"), "--workers", "1", "--json", "--rerun"]) == 0
    s = json.loads(capsys.readouterr().out)
    assert set(s["plots"]) == {"risk_vs_setting.png", "bottoming_rate.png", "exceedance.png"}
    (rrd,) = s["reruns"]
    assert (tmp_path / rrd).stat().st_size > 0
    assert main(["recommend", str(f), "--out", str(tmp_path / "o"), "--param", "fn_hz", "--json"]) == 0
    (rec,) = json.loads(capsys.readouterr().out)["recommendations"]
    runs = pq.read_table(tmp_path / "o" / "runs.parquet").to_pylist()
    best = min((r for r in runs if r["bottoming_rate"] == 0), key=lambda r: r["R_modified"])
    assert rec["setting"] == best["param_fn_hz"]
    assert main(["recommend", str(f), "--out", str(tmp_path / "o"), "--param", "zeta"]) == 2
    assert "not a swept parameter" in capsys.readouterr().err


def test_record_replay_equals_synthetic_and_bootstrap_keeps_impacts(tmp_path):
    """A sweep replaying the deck record of a synthetic run finds the same impacts and the same
    seat peaks; the block bootstrap is seeded (same seed, same run) and never cuts an impact."""
    syn = sweep.parse({"schema": sweep.SCHEMA, "model": "sdof", "duration_s": 30.0, "seed": 4,
                       "params": {"fn_hz": 2.0}, "sea": {"speed_kn": 35.0, "hs_m": 1.0, "a_mean_g": 1.0}})
    rows_syn, _ = sweep.run_one(syn, syn.runs[0])
    assert len(rows_syn) >= 3
    sea = seastate.sea_state("frisc", speed_kn=35.0, hs_m=1.0, duration_s=30.0, seed=syn.runs[0].seed,
                             a_mean_g=1.0)
    t, az = sea.deck_record()
    peaks = sea.deck_peaks
    rec = tmp_path / "deck.csv"
    rec.write_text("t,az\n" + "\n".join(f"{float(a):.6f},{float(b):.10g}" for a, b in zip(t, az)))
    rep = sweep.parse({"schema": sweep.SCHEMA, "model": "sdof", "duration_s": 30.0, "seed": 4,
                       "params": {"fn_hz": 2.0}, "sea": {"record": str(rec)}})
    rows_rep, _ = sweep.run_one(rep, rep.runs[0])
    assert len(rows_rep) == len(rows_syn)
    for a, b in zip(rows_syn, rows_rep):
        assert b["t_s"] == pytest.approx(a["t_s"], abs=2e-3)
        assert b["seat_peak_g"] == pytest.approx(a["seat_peak_g"], rel=2e-3)
    boot = sweep.parse({"schema": sweep.SCHEMA, "model": "sdof", "duration_s": 30.0, "seed": 4, "repeats": 2,
                        "params": {"fn_hz": 2.0}, "sea": {"record": str(rec), "mode": "bootstrap"}})
    r0, _ = sweep.run_one(boot, boot.runs[0])
    r0b, _ = sweep.run_one(boot, boot.runs[0])
    assert r0 == r0b
    deck_peaks = {round(p / G, 3) for p in peaks}
    assert {round(r["deck_peak_g"], 3) for r in r0} <= deck_peaks  # whole impacts, drawn from the record


def test_library_seat_sweep_and_embedded_default(tmp_path, capsys, monkeypatch):
    """A sweep over a library seat's settings: each run's model is the seat file with the
    setting applied (the same structure as `simulate --seat`), and the embedded default runs
    from a bare `sms-mj sweep` with its traces and plots."""
    from sms_mj import seats

    spec = sweep.parse({"schema": sweep.SCHEMA, "model": "seatA-gas", "duration_s": 8.0, "seed": 3,
                        "params": {"setting_pct": [60.0, 140.0]},
                        "sea": {"speed_kn": 35.0, "hs_m": 1.0, "a_mean_g": 1.5}}, "t")
    model, spring = sweep.build_model("seatA-gas", {"setting_pct": 140.0})
    st = seats.load("seatA-gas", setting_pct=140.0)
    assert spring == "gas"
    p0 = next(e.params["p0"] for e in model.elements if e.name == "gas")
    assert p0 == st.group("gas-spring").params["p0"][0]
    s = sweep.run_sweep(spec, tmp_path / "lib", workers=1, progress=False)
    assert s.runs == 2 and s.impacts > 0
    monkeypatch.chdir(tmp_path)

    def short(path, **kw):  # the embedded default, shortened, in a slam-rich sea (ā = 1.5 g) so that it has impacts
        d = __import__("tomllib").loads(open(path).read())
        return sweep.parse({**d, "duration_s": 10.0, "sea": {**d["sea"], "a_mean_g": 1.5}}, str(path), **kw)

    monkeypatch.setattr(sweep, "load", short)
    assert main(["sweep", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["runs"] == 6 and out["reruns"]  # 3 settings × 2 repeats
    (rec,) = out["recommendations"]  # the setting recommend would give, for the one sea state
    ok = [r for r in out["table"] if r["bottoming_rate"] == 0 and r["R_modified"] is not None]
    assert rec["setting"] == (min(ok, key=lambda r: r["R_modified"])["param_setting_pct"] if ok else None) and (tmp_path / out["reruns"][0]).is_file()
    assert (tmp_path / "sweeps" / "default" / "runs.parquet").is_file()
    assert {r["param_setting_pct"] for r in out["table"]} == {50.0, 100.0, 150.0}


def test_plots_vary_what_the_sweep_varies(tmp_path, monkeypatch):
    """The default sweep varies the setting at one occupant mass: the setting is on the x-axis,
    one line (no legend of constants), one exceedance curve per setting; a second swept key
    (speed) makes one line per value."""
    import pyarrow as pa

    from sms_mj.sweep import plots as P

    runs = [{"run": i, "param_setting_pct": s, "param_occupant_kg": 70.0, "sea_craft": "frisc", "sea_speed_kn": v,
             "Sed_MPa": 0.1 + s / 1000 + v / 1000, "record_s": 60.0, "bottoming_rate": 0.0, "impacts": 3,
             "max_seat_peak_g": 2.0, "R": 1.0, "R_modified": 1.0}
            for i, (s, v) in enumerate((s, v) for s in (50.0, 100.0, 150.0) for v in (30.0, 35.0))]
    imp = pa.table({"run": [r["run"] for r in runs for _ in range(3)],
                    "seat_peak_g": [float(k) for r in runs for k in range(3)],
                    "bottoming_events": [0 for r in runs for _ in range(3)]})
    figs = {}
    monkeypatch.setattr(P, "_save", lambda fig, path: figs.__setitem__(path.name, fig))
    one_sea = [r for r in runs if r["sea_speed_kn"] == 35.0]
    assert P.swept_axes(one_sea) == ("param_setting_pct", [])
    keep = {r["run"] for r in one_sea}
    imp_one = pa.Table.from_pylist([x for x in imp.to_pylist() if x["run"] in keep])
    P.plots(one_sea, imp_one, tmp_path, sweep.table(one_sea, imp_one))
    ax = figs["risk_vs_setting.png"].axes[0]
    assert ax.get_xlabel() == "setting_pct" and len(ax.lines) == 1
    assert list(ax.lines[0].get_xdata()) == [50.0, 100.0, 150.0]
    want = {r["param_setting_pct"]: r["R_modified"] for r in sweep.table(one_sea)}  # pooled, per setting
    assert list(ax.lines[0].get_ydata()) == [want[x] for x in (50.0, 100.0, 150.0)]
    assert want[50.0] < want[100.0] < want[150.0]  # the synthetic doses rise with the setting
    assert [ln.get_label() for ln in figs["exceedance.png"].axes[0].lines] == [
        "setting_pct = 50", "setting_pct = 100", "setting_pct = 150"]
    assert P.swept_axes(runs) == ("param_setting_pct", ["sea_speed_kn"])
    P.plots(runs, imp, tmp_path, sweep.table(runs, imp))
    labels = [ln.get_label() for ln in figs["risk_vs_setting.png"].axes[0].lines]
    assert labels == ["speed_kn = 30", "speed_kn = 35"]


def test_pooled_dose_equals_the_dose_of_the_joined_record():
    """R of a design point comes from the dose pooled over its runs: the ISO 2631-5 daily dose
    of two seat records pooled (sweep.pooled_sed) equals that of the one record made by joining
    them, computed here by the injury metrics directly."""
    from sms_mj.injury import Exposure
    from sms_mj.injury.iso2631_5 import iso2631_5_2004
    from sms_mj.injury.records import SeatRecord

    fs = 160.0 * 4
    rng = np.random.default_rng(3)

    def record(seconds, shocks):
        t = np.arange(0.0, seconds, 1 / fs)
        az = np.zeros_like(t)
        for t0, pk in zip(rng.uniform(2, seconds - 2, shocks), rng.uniform(2, 6, shocks)):
            on = (t >= t0) & (t <= t0 + 0.15)
            az[on] += pk * G * np.sin(np.pi * (t[on] - t0) / 0.15)
        return t, az

    ex = Exposure()
    (t1, a1), (t2, a2) = record(60.0, 5), record(100.0, 12)
    r1 = SeatRecord(t1, {"az": a1})
    r2 = SeatRecord(t2, {"az": a2})
    s1, s2 = (iso2631_5_2004(r, ex)[0]["Sed_MPa"] for r in (r1, r2))
    joined = SeatRecord(np.arange(t1.size + t2.size) / fs, {"az": np.concatenate([a1, a2])})
    s12 = iso2631_5_2004(joined, ex)[0]["Sed_MPa"]
    assert sweep.pooled_sed([s1, s2], [r1.duration, r2.duration]) == pytest.approx(s12, rel=2e-3)


def test_summary_table_is_over_impacts_and_pooled(tmp_path):
    """max_seat_peak_g is the largest impact of the design point (not a mean of run maxima),
    the percentiles are over all its impacts, the bottoming share is over its impacts, R comes
    from the pooled dose and lies within the runs' spread, and the text table shows them."""
    import pyarrow.parquet as pq

    spec = sweep.parse({"schema": sweep.SCHEMA, "model": "sdof", "duration_s": 40.0, "seed": 2, "repeats": 3,
                        "params": {"fn_hz": 2.0, "zeta": 0.3}, "sea": {"speed_kn": 35.0, "hs_m": 1.0, "a_mean_g": 1.0}})
    s = sweep.run_sweep(spec, tmp_path / "o", workers=1, progress=False)
    (row,) = s.table
    imp = pq.read_table(tmp_path / "o" / "impacts.parquet").to_pylist()
    runs = pq.read_table(tmp_path / "o" / "runs.parquet").to_pylist()
    peaks = [r["seat_peak_g"] for r in imp]
    assert row["runs"] == 3 and row["impacts"] == len(imp) > 5
    assert row["max_seat_peak_g"] == max(peaks)
    assert row["seat_peak_p50_g"] == pytest.approx(float(np.percentile(peaks, 50)))
    assert row["bottoming_rate"] == sum(r["bottoming_events"] > 0 for r in imp) / len(imp)
    lo, hi = row["R_runs"]
    assert lo <= row["R"] <= hi and row["R_ci95"][0] <= row["R"] <= row["R_ci95"][1]
    sed = [r["Sed_MPa"] for r in runs]
    assert row["Sed_MPa"] == pytest.approx((np.mean(np.array(sed) ** 6)) ** (1 / 6), rel=1e-9)  # equal run lengths
    text = "\n".join(sweep.summary_lines(s.table))
    assert "p99 g (10 Hz)" in text and f"{row['R']:.3f}" in text


def _assert_merged_record_is_one_continuous_run(src, rr, zeta):
    """The run's seat record, merged from its extended windows, against one continuous
    simulation of the whole deck record: the same z exposure (a_w, VDV; ISO 2631-1) and S_ed
    (ISO 2631-5), computed here from the continuous run by the injury metrics directly."""
    from sms_mj.api import metrics
    from sms_mj.injury.iso2631_5 import Exposure
    from sms_mj.injury.records import SeatRecord

    fs = 1000.0
    t = np.arange(0.0, src.duration_s, 1 / fs)
    az = src.signal(t, range(len(src.times)))
    res = simulate(build("sdof", fn_hz=1.0, zeta=zeta, spring_length=50.0), DeckExcitation(az=az, t=t),
                   duration=float(t[-1]), record_bodies=False)
    seat = np.interp(t, res.t, res.seat_acc[:, 2])
    m = metrics(SeatRecord(t, {"az": seat}), exposure=Exposure(),  # the spec has no [exposure]
                windows=[(0, len(t))]).to_dict()
    # measured: 2e-4 (a_w), 2.6e-4 (VDV), 5e-4 (S_ed) at ζ = 0.3; 2e-3 demanded (4× the largest)
    assert rr["aw_z"] == pytest.approx(m["iso2631_1"]["z"]["aw"], rel=2e-3)
    assert rr["vdv_z"] == pytest.approx(m["iso2631_1"]["z"]["vdv"], rel=2e-3)
    assert rr["Sed_MPa"] == pytest.approx(m["iso2631_5"]["Sed_MPa"], rel=2e-3)


def test_random_design_draws_inside_its_ranges_and_is_reproducible():
    """design = "random": ``samples`` points, each range {min, max} drawn uniformly inside it,
    each list by choice from the list; the same seed gives the same points, another seed others."""
    d = {"schema": sweep.SCHEMA, "model": "sdof", "duration_s": 30.0, "seed": 4, "design": "random",
         "samples": 40, "repeats": 2, "params": {"fn_hz": {"min": 1.0, "max": 3.0}, "zeta": [0.1, 0.2, 0.3]},
         "sea": {"speed_kn": 35.0, "hs_m": 1.0}}
    runs = sweep.parse(d).runs
    assert len(runs) == 40 * 2
    fn = np.array([r.params["fn_hz"] for r in runs[::2]])
    assert np.all((fn >= 1.0) & (fn <= 3.0)) and len(set(fn)) == 40
    assert fn.min() < 1.3 and fn.max() > 2.7  # 40 uniform draws: P(miss) = 2·0.85^40 < 0.3 %
    assert {r.params["zeta"] for r in runs} == {0.1, 0.2, 0.3}
    assert [r.params for r in runs[::2]] == [r.params for r in runs[1::2]]  # repeats share the point
    assert [r.params for r in sweep.parse(d).runs] == [r.params for r in runs]
    assert [r.params for r in sweep.parse({**d, "seed": 5}).runs] != [r.params for r in runs]


def test_an_out_folder_of_another_sweep_is_refused_not_mixed(tmp_path):
    """A finished run in --out whose parameters (or seed) are not this sweep's run of that
    number is refused by name, before any run: a resume would have mixed two sweeps (an old
    rigid-occupant default folder under the published occupant's labels). The same sweep
    resumes."""
    base = {"schema": sweep.SCHEMA, "model": "sdof", "duration_s": 5.0, "seed": 2,
            "params": {"fn_hz": 2.0, "zeta": 0.3}, "sea": {"speed_kn": 35.0, "hs_m": 1.0}}
    sweep.run_sweep(sweep.parse(base, "a"), tmp_path / "o", workers=1, progress=False)
    before = sorted(p.name for p in (tmp_path / "o").rglob("*"))
    with pytest.raises(InputError, match=r"--out .*o: run 0 there belongs to another sweep \(param_fn_hz: 2.0 there, "
                                         r"3.0 here\)"):
        sweep.run_sweep(sweep.parse({**base, "params": {"fn_hz": 3.0, "zeta": 0.3}}, "b"), tmp_path / "o",
                        workers=1, progress=False)
    with pytest.raises(InputError, match=r"another sweep \(seed: \d+ there, \d+ here\)"):
        sweep.run_sweep(sweep.parse({**base, "seed": 3}, "c"), tmp_path / "o", workers=1, progress=False)
    assert sorted(p.name for p in (tmp_path / "o").rglob("*")) == before
    assert sweep.run_sweep(sweep.parse(base, "a"), tmp_path / "o", workers=1, progress=False).runs_this_call == 0
