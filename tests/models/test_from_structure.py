"""A MuJoCo model compiled from the FEM's structure file: the same seat in both solvers.

References: the hand-built linkage-f3 MuJoCo model, eq. F.31 integrated directly, the
thesis' printed equilibria (F.4), and the FEM solving the same file."""
import json
import math
from pathlib import Path

import numpy as np
import pytest

import fem_reference
from fem_reference import structure
from sms_mj.cli import main
from sms_mj.errors import InputError
from sms_mj.models import build
from sms_mj.models.from_structure import seat_from_structure
from sms_mj.engine.simulate import simulate, static_equilibrium

EX = Path(fem_reference.__file__).parent / "examples"


def compiled():
    s = structure.load(EX / "linkage-f3.toml")
    return seat_from_structure(s, seat_node=s.seat["seat_node"])


def test_equilibria_of_f4():
    sm = compiled()
    assert math.degrees(static_equilibrium(sm)[0] + sm.angle_offset) == pytest.approx(49.88, abs=0.005)
    assert math.degrees(static_equilibrium(sm, with_loads=True)[0] + sm.angle_offset) == pytest.approx(44.71, abs=0.005)


def test_f4_run_equals_hand_built_model_and_f31():
    from test_linkage_f3 import integrate_f31  # same directory: pytest puts it on sys.path

    sm = compiled()
    r = simulate(sm, duration=5.0, record_bodies=False)
    ref = simulate(build("linkage-f3"), duration=5.0, record_bodies=False)
    assert np.max(np.abs(np.interp(ref.t, r.t, r.angle) - ref.angle)) < 1e-6
    lk = build("linkage-f3")
    f31 = integrate_f31(lk.params, r.angle[0], r.t)
    assert np.max(np.abs(r.angle - f31)) < 1e-3


@pytest.mark.parametrize("channel,peak", [("heave", "2"), ("surge", "2"), ("pitch", "0.05")])
def test_mujoco_and_fem_agree_on_the_same_file(capsys, channel, peak):
    """Issue-5 tolerances: peaks (10 Hz zero-phase low-pass in both) within 3 %, extreme
    spring length within 2 mm, time of the peak within 5 ms — for heave, surge and pitch
    pulses (MuJoCo in the deck frame with fictitious forces, the FEM in the inertial frame
    with the deck motion prescribed)."""
    base = ["simulate", "--seat", str(EX / "linkage-f3.toml"), "--pulse", "half-sine", "--channel", channel,
            "--peak-g", peak, "--duration-ms", "200", "--duration", "2", "--lowpass-hz", "10", "--json"]
    assert main(base) == 0
    mj = json.loads(capsys.readouterr().out)
    assert main(base + ["--solver", "fem", "--dt", "2e-4"]) == 0
    fe = json.loads(capsys.readouterr().out)
    for k in ("peak_seat_accel_g", "peak_seat_accel_horizontal_g"):
        assert fe[k] == pytest.approx(mj[k], rel=0.03)
    assert fe["time_of_peak_s"] == pytest.approx(mj["time_of_peak_s"], abs=5e-3)
    for k in ("min_spring_length_m", "max_spring_length_m"):
        assert fe[k] == pytest.approx(mj[k], abs=2e-3)


def test_compiler_refusals(tmp_path):
    text = (EX / "linkage-f3.toml").read_text()
    cases = [
        (text.replace('type = "bar"\nnodes = ["A", "B"]', 'type = "beam-large-rotation"\nI = 1.0\nnodes = ["A", "B"]', 1),
         "has no MuJoCo counterpart yet"),
        (text.replace('fy = -5000.0', 'fy = -5000.0\nm = 3.0'), "moment loads"),
        (text.replace('[[load]]\nnode = "C"', '[[load]]\nnode = "B"'), None),
    ]
    for i, (t, match) in enumerate(cases):
        p = tmp_path / f"c{i}.toml"
        p.write_text(t)
        s = structure.load(p)
        if match is None:
            sm = seat_from_structure(s, seat_node="C")  # a load at B is at AB's centre of mass
            assert sm.loads
            continue
        with pytest.raises(InputError, match=match):
            seat_from_structure(s, seat_node="C")
    rc = main(["simulate", "--seat", str(EX / "sdof.toml"), "--json"])
    assert rc == 2


def test_modes_of_the_same_file_agree(capsys):
    """First natural frequency: MuJoCo linearised, FFT of its free response and the FEM's modal
    analysis, all about the unloaded equilibrium of the same file."""
    assert main(["modes", "--seat", str(EX / "linkage-f3.toml"), "--json"]) == 0
    f = json.loads(capsys.readouterr().out)["frequencies_hz"]
    assert f["fem"][0] == pytest.approx(f["mujoco_linearised"][0], rel=1e-3)
    assert f["fft"][0] == pytest.approx(f["mujoco_linearised"][0], rel=5e-3)
