"""Deck motion on the deck nodes: closed-form kinematics, records equal to pulses."""
import math

import numpy as np
import pytest

from fem_reference import assembly, dynamic, structure
from fem_reference.excitation import Channel, DeckMotion

EX = structure.Path(structure.__file__).parent / "examples"


def test_half_sine_integrals():
    """v = A T/π (1 − cos πt/T), x = A T/π (t − T/π sin πt/T) during the pulse; Δv = 2AT/π."""
    A, T = 30.0, 0.2
    ch = Channel("half-sine", peak=A, duration=T, start=0.0)
    t = np.array([0.05, 0.1, 0.2, 0.5])
    a, v, x = ch(t)
    w = math.pi / T
    assert v[:3] == pytest.approx(A / w * (1 - np.cos(w * t[:3])))
    assert x[:3] == pytest.approx(A / w * (t[:3] - np.sin(w * t[:3]) / w))
    assert v[3] == pytest.approx(2 * A * T / math.pi)
    assert x[3] == pytest.approx(A / w * T + 2 * A / w * 0.3)


def test_sampled_channel_exact_for_piecewise_linear():
    t = np.array([0.0, 0.1, 0.3])
    a = np.array([0.0, 10.0, 0.0])
    ch = Channel("sampled", t=t, a=a)
    # v(0.3) = area = ½·0.3·10, x(0.1) = 10/0.1 · 0.1³/6
    assert ch(np.array([0.3]))[1][0] == pytest.approx(1.5)
    assert ch(np.array([0.1]))[2][0] == pytest.approx(100 * 0.1 ** 3 / 6)


def test_pitch_kinematics_of_a_deck_node():
    """Pure pitch: a node at ρ from the pivot sits at R(θ_d) ρ, θ_d = −∫∫ pitch_acc."""
    A, T = 2.0, 0.1
    dm = DeckMotion({"pitch_acc": Channel("half-sine", peak=A, duration=T, start=0.0)}, [0.0, 0.0])
    t = np.linspace(0, 0.3, 31)
    d, v, acc, th, om, al = dm.node_motion(t, np.array([[1.0, 0.5]]))
    w = math.pi / T
    th_ex = -np.where(t <= T, A / w * (t - np.sin(w * np.minimum(t, T)) / w), A / w * T + 2 * A / w * (t - T))
    assert th == pytest.approx(th_ex, abs=1e-10)
    R = np.stack([np.cos(th) * 1.0 - np.sin(th) * 0.5, np.sin(th) * 1.0 + np.cos(th) * 0.5], 1)
    assert d[:, 0] == pytest.approx(R - np.array([1.0, 0.5]), abs=1e-10)
    # centripetal + tangential acceleration of the rotating point
    JR = np.stack([-R[:, 1], R[:, 0]], 1)
    assert acc[:, 0] == pytest.approx(al[:, None] * JR - (om ** 2)[:, None] * R, abs=1e-9)


def test_record_equals_pulse(tmp_path):
    """The sdof seat driven by a CSV record of the pulse (sampled at 0.1 ms) follows the
    pulse-driven run to the interpolation error."""
    s = structure.load(EX / "sdof.toml")
    from fem_reference.excitation import deck_motion

    m = assembly.Model(s, dynamic=True)
    r1 = dynamic.simulate(m, deck_motion(s.excitation), duration=0.6, dt=1e-3, method="newmark")
    t = np.arange(0, 0.4001, 1e-4)
    az = np.where(t <= 0.2, 4.0 * np.sin(math.pi * t / 0.2), 0.0)
    rec = tmp_path / "deck.csv"
    rec.write_text("t,az\n" + "\n".join(f"{a:.6f},{b:.12g}" for a, b in zip(t, az)))
    ex = dict(s.excitation)
    ex.pop("pulse")
    ex.update(record=str(rec), units="g")
    r2 = dynamic.simulate(m, deck_motion(ex), duration=0.6, dt=1e-3, method="newmark")
    j = 3 * s.node_index("seat") + 1
    assert np.max(np.abs(r1.qdd[:, j] - r2.qdd[:, j])) < 1e-4 * np.max(np.abs(r1.qdd[:, j]))
