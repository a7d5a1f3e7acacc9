"""Values through the command line: `metrics --json` (DRI, CDRR, IRC, ISO), `simulate --drop`,
`--integrator`, `--rerun`, and a `--dt` refusal whose suggested step then runs.

References: the closed-form half-sine DRI and DOP853 with events (tests/injury/test_sdof_dri.py,
written there, not taken from the package), tables 3.3–3.5 typed there, Galilean invariance
(a drop test seen from the deck), and the recording read back from its file."""
import json
import math
import re

import numpy as np
import pytest

from sms_mj import G
from sms_mj.cli import main
from tests.cli.test_cli_metrics import three_impacts
from tests.engine.test_recording import chunks, series
from tests.injury.test_sdof_dri import TABLE_3_3, TABLE_3_4, TABLE_3_5, _piecewise_reference, closed_form_dri

IMPACTS = ((1.0, 6.0, 0.08), (4.0, 3.0, 0.12), (7.0, 4.5, 0.1))  # three_impacts: (t0 s, peak g, duration s)


def run(argv, capsys):
    rc = main(argv)
    out, err = capsys.readouterr()
    return rc, out, err


@pytest.fixture(scope="module")
def record_and_metrics(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("m")
    return three_impacts(tmp)


def _metrics_json(p, capsys):
    rc, out, _ = run(["metrics", "--record", str(p), "--units", "g", "--json"], capsys)
    assert rc == 0
    return json.loads(out)


def _dri_history(t, a, neg, pos):
    """DRI_k(t) of the (possibly sign-dependent) model by DOP853 on the linearly interpolated
    record, from the first sample where the input is non-zero (before it the model is at rest),
    read at the record's samples from the solver's dense output."""
    i0 = int(np.argmax(np.abs(a) > 0))
    t0 = t[i0 - 1] if i0 > 0 else t[0]

    def u(s):
        return float(np.interp(s + t0, t, a))

    s = t - t0
    tr, xr = _piecewise_reference(u, float(s[-1]), neg, pos, t_eval=s[s >= 0])
    x = np.interp(s, tr, xr, left=0.0)  # at the samples themselves: no interpolation
    w = np.where(x >= 0, 2 * math.pi * pos[0], 2 * math.pi * neg[0])
    return w * w * x / G


def test_metrics_json_dri_per_impact_is_the_closed_form(record_and_metrics, capsys):
    """Three half-sines 3 s apart (the DRI model settles between them): each impact's DRI is the
    closed-form half-sine DRI (eq. 3.17–3.18).  Measured: ≤ 1.9e-4 at 1 kHz sampling (80–120
    samples per pulse, 9 significant digits in the CSV); 1e-3 demanded."""
    m = _metrics_json(record_and_metrics, capsys)
    ref = [closed_form_dri(pk * G, d) for _, pk, d in IMPACTS]
    assert m["dri"]["per_impact"] == pytest.approx(ref, rel=1e-3)
    assert m["dri"]["max"] == pytest.approx(max(ref), rel=1e-3)


def test_metrics_json_irc_and_cdrr_values(record_and_metrics, capsys):
    """IRC (eq. 3.20–3.21, tables 3.4–3.5) and CDRR (eq. 3.19, table 3.3 with the low limits)
    of a record whose x channel changes sign, against DOP853 with events on the same samples.
    The reference runs over the first 3.9 s (the largest impact, 6 g at 1 s, and its ringing):
    the record's maxima must lie there.  Both integrate the same linearly interpolated samples:
    measured 1.6e-10 with the reference read from its dense output at the samples (scipy
    1.17.1; a straight line between its steps was off by 1.1e-5 there); 1e-6 demanded."""
    m = _metrics_json(record_and_metrics, capsys)
    d = np.loadtxt(record_and_metrics, delimiter=",", skiprows=1)
    d = d[d[:, 0] <= 3.9]
    t, chans = d[:, 0], {"ax": d[:, 1] * G, "az": d[:, 2] * G}
    assert chans["ax"].min() < 0 < chans["ax"].max()
    irc_dri = {k: _dri_history(t, a, TABLE_3_4[k][-1], TABLE_3_4[k][+1]) for k, a in chans.items()}
    for level, lim in TABLE_3_5.items():
        irc = np.sqrt(sum((v / np.where(v >= 0, lim[k][1], lim[k][0])) ** 2 for k, v in irc_dri.items()))
        assert m["irc"]["by_level"][level] == pytest.approx(irc.max(), rel=1e-6)
    assert m["irc"]["value"] == pytest.approx(m["irc"]["by_level"]["low"])
    cd_dri = {k: _dri_history(t, a, TABLE_3_3[k], TABLE_3_3[k]) for k, a in chans.items()}
    low = TABLE_3_5["low"]
    cdrr = np.sqrt(sum((v / np.where(v >= 0, low[k][1], low[k][0])) ** 2 for k, v in cd_dri.items()))
    assert m["cdrr"] == pytest.approx(cdrr.max(), rel=1e-6)


def test_metrics_json_iso_values_equal_the_library_on_the_si_record(record_and_metrics, capsys):
    """The CLI's ISO 2631-1 and 2631-5 numbers (record in g) equal the injury package's on the
    same record in SI, computed here (the package's values are checked against their sources
    in tests/injury)."""
    from sms_mj.injury import Exposure
    from sms_mj.injury.iso2631_1 import health_metrics
    from sms_mj.injury.iso2631_5 import iso2631_5_2004
    from sms_mj.injury.records import SeatRecord

    m = _metrics_json(record_and_metrics, capsys)
    d = np.loadtxt(record_and_metrics, delimiter=",", skiprows=1)
    rec = SeatRecord(d[:, 0], {"ax": d[:, 1] * G, "az": d[:, 2] * G})
    ex = Exposure(**m["exposure"])  # the CLI's defaults, as it reports them
    i5, _ = iso2631_5_2004(rec, ex)
    for k in ("Dz", "Dx", "Se_MPa", "Sed_MPa", "R"):
        assert m["iso2631_5"][k] == pytest.approx(i5[k], rel=1e-9), k
    assert m["iso2631_5"]["Dz"] > 0 and m["iso2631_5"]["R"] > 0
    h = health_metrics(rec, hours_per_day=ex.hours_per_day)
    for ax in ("x", "z"):
        for q in ("aw", "vdv", "mtvv"):
            assert m["iso2631_1"][ax][q] == pytest.approx(h[ax][q], rel=1e-9), (ax, q)


def test_dt_refusal_suggests_a_step_that_runs(capsys):
    """A refused --dt names the largest stable step; that step (as printed) then runs."""
    rc, _, err = run("simulate --model sdof --fn-hz 10 --dt 0.05 --json".split(), capsys)
    assert rc == 2
    hit = re.search(r"use --dt <= ([0-9.e+-]+) s", err)
    assert hit, err
    rc, out, err = run(f"simulate --model sdof --fn-hz 10 --dt {hit.group(1)} --json".split(), capsys)
    assert rc == 0, err
    assert json.loads(out)["dt_s"] == float(hit.group(1))


def test_simulate_drop_is_the_half_sine_seen_from_the_deck(monkeypatch, capsys):
    """--drop: the rig falls at −Δv (Δv = 2 a T/π, eq. 4.5) and the pulse stops it.  Seen from the
    deck the motion is the same as the half-sine from rest (Galilean invariance), so the seat
    numbers are equal; the deck the CLI built starts at −Δv."""
    from sms_mj import api

    decks = []
    real = api.simulate

    def spy(model, deck, **kw):
        decks.append(deck)
        return real(model, deck, **kw)

    monkeypatch.setattr(api, "simulate", spy)
    base = "simulate --model drop --peak-g 6 --duration-ms 150 --json".split()
    plain = json.loads(run(base, capsys)[1])
    drop = json.loads(run(base + ["--drop"], capsys)[1])
    dv = 2 * 6 * G * 0.15 / math.pi
    v = decks[1].deck_velocity(np.array([0.0, 0.15, 0.5]))
    assert v[0, 1] == pytest.approx(-dv, rel=1e-12) and abs(v[2, 1]) < 1e-9
    assert decks[0].deck_velocity(np.array([0.0]))[0, 1] == 0.0
    for k in ("peak_seat_accel_g", "min_spring_length_m", "max_spring_length_m", "time_of_peak_s"):
        assert drop[k] == pytest.approx(plain[k], rel=1e-9, abs=1e-12), k


@pytest.mark.parametrize("integrator", ["euler", "implicitfast", "implicit"])
def test_simulate_integrator_reaches_the_engine(integrator, capsys):
    """--integrator: every integrator gives the RK4 peak within 1 % at the default step, and not
    the identical numbers (the flag reached MuJoCo)."""
    base = "simulate --model sdof --fn-hz 2 --zeta 0.3 --peak-g 4 --duration-ms 200 --json".split()
    rk4 = json.loads(run(base, capsys)[1])
    rc, out, err = run(base + ["--integrator", integrator], capsys)
    assert rc == 0, err
    other = json.loads(out)
    assert other["peak_seat_accel_g"] == pytest.approx(rk4["peak_seat_accel_g"], rel=1e-2)
    assert other["peak_seat_accel_g"] != rk4["peak_seat_accel_g"]


def test_simulate_rerun_recording_holds_the_reported_run(tmp_path, capsys):
    """--rerun PATH writes the recording the JSON names; its seat acceleration peaks where the
    JSON says, at the reported value."""
    path = tmp_path / "sdof.rrd"
    rc, out, err = run(f"simulate --model sdof --peak-g 4 --duration-ms 200 --json --rerun {path}".split(), capsys)
    assert rc == 0, err
    s = json.loads(out)
    assert s["recording"] == str(path) and path.stat().st_size > 0
    rec = chunks(path)
    t, az = series(rec["/plots/vertical_accel/seat_rigid"])  # g, the 10 Hz series of the reported peak
    k = int(np.argmax(az))
    assert az[k] == pytest.approx(s["peak_seat_accel_g"], rel=1e-9)
    assert t[k] == pytest.approx(s["time_of_peak_s"], abs=1e-9)
    _, raw = series(rec["/plots/vertical_accel/seat"])
    assert raw.max() == pytest.approx(s["peak_seat_accel_unfiltered_g"], rel=1e-9)
