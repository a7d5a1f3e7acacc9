"""MuJoCo ⇄ FEM cross-check and the chapter-5 case study (reduced in CI; SMS_MJ_FULL=1 runs
the whole cross suite)."""
import json
import subprocess
import sys

import numpy as np
import pytest

from sms_mj.studies import case_study, cross

from sms_mj import seats
from tests.conftest import FULL


# The cross-check's pass criteria, stated here: per quantity (relative, absolute floor); a
# difference passes when it is at most max(relative * |FEM value|, floor).  The default
# seats' values are about twice the largest disagreement observed over the suite; seat B's and
# seat C's come from MuJoCo's own discretisation error (the change of each quantity from 16 to
# 24, or from 8 to 16, elements per leaf; seat B's R and S_ed from 24 to 48, where R moved by
# 1.9 % at 6 g / 200 ms against 0.02 % from 16 to 24), see sms_mj/studies/cross.py.
TOLERANCES = {
    "default": {"peak_vertical_g": [0.015, 0.01], "peak_horizontal_g": [0.03, 0.01],
                "peak_vertical_unfiltered_g": [0.03, 0.01], "dri": [0.005, 0.01], "R": [0.025, 0.001],
                "Sed_MPa": [0.025, 0.003], "spring_length_m": [0.0, 2.5e-4], "time_of_peak_s": [0.0, 1e-3]},
    "seatB": {"peak_vertical_g": [0.015, 0.01], "peak_horizontal_g": [0.025, 0.01],
              "peak_vertical_unfiltered_g": [0.15, 0.01], "dri": [0.015, 0.01], "R": [0.04, 0.001],
              "Sed_MPa": [0.04, 0.003], "spring_length_m": [0.0, 2e-3], "time_of_peak_s": [0.0, 1e-3]},
    "seatC": {"peak_vertical_g": [0.01, 0.01], "peak_horizontal_g": [0.025, 0.01],
              "peak_vertical_unfiltered_g": [0.06, 0.01], "dri": [0.01, 0.01], "R": [0.01, 0.001],
              "Sed_MPa": [0.01, 0.003], "spring_length_m": [0.0, 1.6e-3], "time_of_peak_s": [0.0, 2e-3]},
}
# the time of the vertical peak is compared where the FEM's filtered vertical peak reaches 0.5 g
TIME_OF_PEAK_MIN_G = 0.5
SCALARS = ("peak_vertical_g", "peak_horizontal_g", "peak_vertical_unfiltered_g", "dri", "R", "Sed_MPa")
# R and S_ed are compared averaged over eight phases of ISO 2631-5's 160 Hz grid (one record
# moved by a fraction of a sample changes them by up to 19 %); the single-phase values a user
# reads are reported beside them
COMPARED = {"R": "R_phase_mean", "Sed_MPa": "Sed_MPa_phase_mean"}
# model differences the rows must flag: seat B's armature on its leaf hinges and axial slide
# (MuJoCo only); every row: the rest state both solvers take from fem_reference/seat.py
FLAGGED = {"seatB": ("armature",)}


def _assert_within_the_stated_tolerances(r):
    """The reported numbers of both solvers against this test's tolerances (not the code's flag)."""
    tol = TOLERANCES.get(r["seat"], TOLERANCES["default"])
    assert r["tolerance_table"] == tol
    mj, fe = r["mujoco"], r["fem"]
    flags = r["model_differences"]
    assert "fem_reference/seat.py" in flags[-1] and "rest state" in flags[-1]
    assert len(flags) == 1 + len(FLAGGED.get(r["seat"], ())) and all(w in " ".join(flags[:-1]) for w in FLAGGED.get(r["seat"], ()))
    for q in SCALARS:
        c = COMPARED.get(q, q)
        assert mj[q] is not None and fe[q] is not None and mj[c] is not None and fe[c] is not None, q
        d = abs(mj[c] - fe[c])
        bound = max(tol[q][0] * abs(fe[c]), tol[q][1])
        assert r["margins"][q] == pytest.approx(d / bound), q
        assert d <= bound, (q, mj[q], fe[q])
    d_len = max(abs(mj[q] - fe[q]) for q in ("min_spring_length_m", "max_spring_length_m"))
    assert d_len <= tol["spring_length_m"][1]
    assert r["margins"]["spring_length_m"] == pytest.approx(d_len / tol["spring_length_m"][1])
    if fe["peak_vertical_g"] >= TIME_OF_PEAK_MIN_G:
        d_t = abs(mj["time_of_peak_s"] - fe["time_of_peak_s"])
        assert d_t <= tol["time_of_peak_s"][1]
        assert r["margins"]["time_of_peak_s"] == pytest.approx(d_t / tol["time_of_peak_s"][1])
    # the counts on the main spring: equal in both solvers
    assert mj["bottoming_count"] == fe["bottoming_count"] and mj["topping_count"] == fe["topping_count"]
    assert mj["bottoming_events"] == fe["bottoming_events"]
    assert mj["grid_dt_s"] == fe["grid_dt_s"] == 5e-4
    assert r["passed"], r["checks"]


SURGE = ("surge half-sine 2 g 200 ms", {"kind": "half-sine", "channel": "surge", "peak_g": 2, "duration_ms": 200})
PITCH = ("pitch half-sine 2 rad/s² 200 ms", {"kind": "half-sine", "channel": "pitch", "peak": 2.0, "duration_ms": 200})
COMBINED = ("combined surge, heave and pitch record", {"kind": "combined"})


@pytest.mark.parametrize("seat, case, stops", [
    ("seatA-gas", ("half-sine 5 g 250 ms", {"kind": "half-sine", "peak_g": 5, "duration_ms": 250}), True),
    ("seatA-coil", ("half-sine 8 g 100 ms", {"kind": "half-sine", "peak_g": 8, "duration_ms": 100}), True),
    ("seatE", ("half-sine 4 g 300 ms", {"kind": "half-sine", "peak_g": 4, "duration_ms": 300}), True),
    # the leaf-spring chain (rigid finite elements vs co-rotational beams), large deflection
    ("seatC", ("half-sine 5 g 250 ms", {"kind": "half-sine", "peak_g": 5, "duration_ms": 250}), False),
    # clamped-clamped leaves, welded loop, ~215 mm of leaf deflection (n = 24 per leaf)
    ("seatB", ("half-sine 7 g 150 ms", {"kind": "half-sine", "peak_g": 7, "duration_ms": 150}), False),
    # seat D on the synthetic three-impact deck record (the cross suite's record input; 6 stop
    # entries measured in both solvers)
    ("seatD", ("synthetic three-impact record", {"kind": "record"}), True),
    # surge: the rail carriage rides with the deck; pitch: the deck turns on past the pulse
    ("seatD", SURGE, False),
    ("seatA-gas", PITCH, False),
])
def test_mujoco_and_fem_agree(seat, case, stops):
    r = cross.compare(seat, *case)
    _assert_within_the_stated_tolerances(r)
    if stops:  # the case reaches the stops: it tests the laws, not just the linkage
        assert r["mujoco"]["bottoming_events"] > 0


def test_the_counts_tell_the_two_ends_apart():
    """seat A's gas spring on 5 g / 250 ms: it bottoms once (short end) and tops out twice
    (long end, the rebounds onto the extension stop), in both solvers."""
    r = cross.compare("seatA-gas", "half-sine 5 g 250 ms", {"kind": "half-sine", "peak_g": 5, "duration_ms": 250})
    for side in ("mujoco", "fem"):
        assert (r[side]["bottoming_count"], r[side]["topping_count"]) == (1, 2)


@pytest.mark.slow
@pytest.mark.skipif(not FULL, reason="the combined record: SMS_MJ_FULL=1")
def test_mujoco_and_fem_agree_on_the_combined_record():
    _assert_within_the_stated_tolerances(cross.compare("seatA-coil", *COMBINED))


def test_pitch_on_a_rail_seat_is_skipped_with_the_fems_reason(monkeypatch, capsys):
    """The FEM cannot hold a rail that turns with the deck: the case is skipped, and said so."""
    r = cross.compare("seatD", *PITCH)
    assert r["passed"] is None and "mujoco" not in r
    assert "rail" in r["skipped"] and "pitch" in r["skipped"]
    from sms_mj.cli import main

    monkeypatch.setattr(cross, "cases", lambda reduced=False: [PITCH])
    assert main(["validate", "--suite", "cross", "--seat", "seatD", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["cases"] == [] and out["skipped"][0]["case"] == PITCH[0] and "rail" in out["skipped"][0]["skipped"]


def test_rest_state_against_the_static_balance():
    """Seat D at 100 %: the gas spring carries the carriage and the occupant, g (m_S + m_o)
    (virtual work on a vertical rail: the carriage moves 1:1 with the spring length), at the
    start of the top transition, L_s = s (1 − δ), so p0 = W (1 − δ)^γ / A0; both solvers'
    rest length satisfies p0 A0 (s / L_s)^γ = W (the adiabatic law from the top of the stroke)."""
    from fem_reference.excitation import Channel
    from sms_mj.engine.simulate import simulate
    from sms_mj.models import seat_model

    st = seats.load("seatD", setting_pct=100, occupant_kg=80)
    s_node = st.node_index("S")
    m = sum(float(mm) for n, mm in zip(st.masses["node"], st.masses["m"]) if n == s_node)
    W = 9.81 * m
    assert m == pytest.approx(18.0 + 1.0 + 80.0)
    gas = next(g for g in st.groups if list(g.names) == ["gas"]).params
    p0, A0, s, gam, dl, Lpr = (float(gas[k][0]) for k in ("p0", "A0", "stroke", "gamma", "delta", "L_pr"))
    assert p0 == pytest.approx(W * (1 - dl) ** gam / A0, rel=1e-9)
    L_rest = Lpr + s * (W / (p0 * A0)) ** (-1 / gam)
    res = simulate(seat_model(st), duration=0.01, record_bodies=False)
    assert res.lengths[0, res.element_names.index("gas")] == pytest.approx(L_rest, abs=1e-6)
    r, _ = cross.fem_seat_run(st, {"az": Channel("zero")}, duration=0.01, lowpass_hz=None)
    assert r.lengths["gas"][0] == pytest.approx(L_rest, abs=1e-6)


@pytest.mark.parametrize("seat, case", [
    ("seatA-gas", ("half-sine 5 g 250 ms", {"kind": "half-sine", "peak_g": 5, "duration_ms": 250})),
    ("seatA-coil-identified", ("half-sine 5 g 100 ms", {"kind": "half-sine", "peak_g": 5, "duration_ms": 100})),
    ("seatD", ("synthetic three-impact record", {"kind": "record"})),
])
def test_mujoco_and_fem_agree_with_the_published_occupant(seat, case):
    """Both solvers carry the segmented occupant from the same structure (rails, chain,
    one-sided contact): the same stated tolerances as the rigid occupant's."""
    r = cross.compare(seat, *case, occupant="boileau-rakheja")
    assert r["occupant"] == "boileau-rakheja"
    _assert_within_the_stated_tolerances(r)


def test_cross_suite_inputs():
    """The suite's inputs: the eight half-sines of table 4.5, the synthetic record, surge,
    pitch and the combined record; --reduced keeps a surge and a pitch case."""
    names = [n for n, _ in cross.cases()]
    assert len(names) == 12 and names[8] == "synthetic three-impact record"
    red = [c for _, c in cross.cases(reduced=True)]
    assert {c.get("channel") for c in red} >= {"surge", "pitch"}
    for _, c in cross.cases():
        t, ch, duration = cross._input(c)
        if c["kind"] == "combined" or c.get("channel") in ("surge", "pitch"):
            end = max(float(t[np.flatnonzero(a)[-1]]) for a in ch.values())
            assert duration > end + 1.0  # past the pulse + 1 s
    _, ch, _ = cross._input(COMBINED[1])
    assert set(ch) == {"ax", "az", "pitch_acc"}


@pytest.mark.slow
@pytest.mark.skipif(not FULL, reason="full cross suite: SMS_MJ_FULL=1")
def test_full_cross_suite_cli():
    r = subprocess.run([sys.executable, "-m", "sms_mj.cli", "validate", "--suite", "cross", "--json"],
                       capture_output=True, text=True)
    out = json.loads(r.stdout)
    assert r.returncode == 0 and out["passed"]
    # pitch and the combined record are skipped on the rail seats D and E (the FEM refuses them)
    assert len(out["cases"]) == 12 * len(seats.SEATS) - 4
    assert {(s["seat"], s["case"]) for s in out["skipped"]} == {
        (s, c) for s in ("seatD", "seatE") for c in (PITCH[0], COMBINED[0])}


def test_cross_cli_rejects_unknown_seat():
    r = subprocess.run([sys.executable, "-m", "sms_mj.cli", "validate", "--suite", "cross", "--seat", "nope"],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "--seat 'nope'" in r.stderr


@pytest.fixture(scope="module")
def study():
    return case_study.run(settings=(0, 75, 150))


def test_case_study_trends_of_the_thesis_hold(study):
    rows = {(r["spring"], r["setting_pct"]): r for r in study["rows"]}
    g0, g150, coil = rows[("gas", 0)], rows[("gas", 150)], rows[("coil", None)]
    # gas spring: worst at 0 %, improving with pressure (tables 5.5, 5.8)
    assert all(a["peak_vertical_g"] > b["peak_vertical_g"] for a, b in zip(g0["impacts"], g150["impacts"]))
    assert g0["R"] > rows[("gas", 75)]["R"] > g150["R"]
    assert g0["P_male_pct"] >= g150["P_male_pct"] and g0["P_female_pct"] >= g150["P_male_pct"]
    # coil spring amplifies the deck peaks (table 5.6: TF > 1) and bottoms
    assert coil["impacts"][0]["transmissibility"] > 1.5 and coil["min_spring_length_m"] < 0.233
    # the modified method's female probability is at least the male one (table 5.8)
    assert all(r["P_female_pct"] >= r["P_male_pct"] for r in study["rows"])
    # the thesis' values travel with every row
    assert g0["thesis"]["peak_vertical_g"] == [13.69, 6.58, 9.28]
    assert len(g0["impacts"]) == 3


def test_case_study_rejects_occupant_out_of_range(tmp_path):
    r = subprocess.run([sys.executable, "-m", "sms_mj.cli", "case-study", "--occupant-kg", "20", "--out",
                        str(tmp_path / "o")], capture_output=True, text=True)
    assert r.returncode == 2 and "'occupant_kg': 20 kg is outside the accepted range 30–200 kg" in r.stderr
    assert not (tmp_path / "o").exists()


def test_r_phase_mean_is_the_mean_over_the_160_hz_phases():
    """The check's R: the record read k/8 of a 6.25 ms sample earlier, k = 0 … 7, each through
    the public metrics() as a user reads R, averaged; on one 8 g, 40 ms impact the eight
    phases span more than 1 % (why a single phase is not compared)."""
    from sms_mj.api import metrics
    from sms_mj.injury.records import SeatRecord

    t = np.arange(0.0, 2.0, 2e-4)
    az = 8 * 9.80665 * np.where((t > 0.3) & (t < 0.34), np.sin(np.pi * (t - 0.3) / 0.04), 0.0)
    ax = 0.2 * az
    got = cross._reads(t, az, ax, 1.9, "test")
    tg = np.arange(0.0, 1.9 + 0.5 * cross.GRID_DT, cross.GRID_DT)
    rs = []
    for k in range(8):
        d = k / (8 * 160.0)
        rec = SeatRecord(tg, {"ax": np.interp(tg + d, t, ax), "az": np.interp(tg + d, t, az)}, label="k")
        rs.append(metrics(rec, only="iso2631-5").to_dict()["iso2631_5"]["R"])
    assert got["R"] == pytest.approx(rs[0], rel=1e-12)
    assert got["R_phase_mean"] == pytest.approx(np.mean(rs), rel=1e-12)
    assert got["R_phase_range"] == pytest.approx([min(rs), max(rs)], rel=1e-12)
    assert max(rs) > 1.01 * min(rs)
