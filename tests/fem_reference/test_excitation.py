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


def _deck_ode(chans, t_end):
    """The deck ODE integrated here over the whole span (independent of DeckMotion): state
    (x_O, z_O, v_x, v_z, θ_d, θ̇_d), a_O = R(θ_d) (ax, az), θ̈_d = −pitch_acc."""
    from scipy.integrate import solve_ivp

    def rhs(t, y):
        ax, az, al = (float(chans[c](np.array([t]))[0][0]) if c in chans else 0.0 for c in ("ax", "az", "pitch_acc"))
        c, s = math.cos(y[4]), math.sin(y[4])
        return [y[2], y[3], c * ax - s * az, s * ax + c * az, y[5], -al]

    return solve_ivp(rhs, (0.0, t_end), np.zeros(6), method="DOP853", rtol=1e-12, atol=1e-14, max_step=2e-3,
                     dense_output=True)


def test_pitching_deck_followed_to_any_time():
    """Pitch with surge and heave, evaluated seconds after the last pulse: the deck's position,
    angle and rate equal the deck ODE integrated over the whole span, and after the pulses the
    angle grows linearly at the rate 2AT/π of the pitch pulse."""
    A, T = 2.0, 0.2
    chans = {"pitch_acc": Channel("half-sine", peak=A, duration=T, start=0.0),
             "ax": Channel("half-sine", peak=9.0, duration=0.1, start=0.05),
             "az": Channel("half-sine", peak=20.0, duration=0.15, start=0.1)}
    dm = DeckMotion(chans, [0.0, 0.0])
    t = np.array([0.1, 0.3, 1.0, 1.5, 2.5, 4.0])
    sol = _deck_ode(chans, 4.0)
    ref = sol.sol(t).T
    dO, vO, aO, th, om, al = dm.origin(t)
    assert dO == pytest.approx(ref[:, 0:2], abs=1e-9)
    assert vO == pytest.approx(ref[:, 2:4], abs=1e-9)
    assert th == pytest.approx(ref[:, 4], abs=1e-10)
    assert om == pytest.approx(ref[:, 5], abs=1e-10)
    late = t > T
    assert om[late] == pytest.approx(-2 * A * T / math.pi, rel=1e-9)
    assert np.all(aO[t > 0.25] == 0.0) and np.all(al[late] == 0.0)


def _rail(tmp_path, channel):
    """The sdof seat (its seat node on a vertical rail: u fixed) with the rail listed as a deck
    node and the 4 g / 200 ms pulse on ``channel``."""
    text = (EX / "sdof.toml").read_text()
    for a, b in (('nodes = ["deck"]', 'nodes = ["deck", "seat"]'), ('channel = "heave"', f'channel = "{channel}"')):
        assert a in text
        text = text.replace(a, b)
    p = tmp_path / f"rail-{channel}.toml"
    p.write_text(text)
    return structure.load(p)


def test_rail_carriage_follows_the_deck_in_surge(tmp_path):
    """A deck node fixed in u only (a carriage on a vertical rail on the deck) is carried in u
    by the deck, u = ∫∫ ax, while v stays free; the spring, along the rail, keeps its length."""
    from fem_reference.excitation import deck_motion

    s = _rail(tmp_path, "surge")
    r = dynamic.simulate(assembly.Model(s, dynamic=True), deck_motion(s.excitation), duration=0.5, dt=1e-3,
                         method="hht", alpha=0.0)
    j = s.node_index("seat")
    A, T = 4.0 * 9.80665, 0.2
    w = math.pi / T
    tt = np.minimum(r.t, T)
    u = A / w * (tt - np.sin(w * tt) / w) + 2 * A / w * np.maximum(r.t - T, 0.0)
    assert r.q[:, 3 * j] == pytest.approx(u, abs=1e-12)
    assert r.qdd[:, 3 * j] == pytest.approx(np.where(r.t <= T, A * np.sin(w * tt), 0.0), abs=1e-9)
    L = r.lengths["spring"]
    assert np.ptp(L) < 1e-9
    assert L[0] == pytest.approx(0.56298 - 140.0 * 9.80665 / 2.180e4, abs=1e-9)  # v free: the static sag m g / k


def test_rail_carriage_under_pitch_refused(tmp_path):
    """A rail that turns with the deck is a constraint along a rotated axis, which the
    inertial (u, v, θ) dofs cannot hold: refused, naming the node."""
    from fem_reference.errors import StructureError
    from fem_reference.excitation import deck_motion

    s = _rail(tmp_path, "pitch")
    with pytest.raises(StructureError, match=r"deck node 'seat' has only u fixed .* pitches"):
        dynamic.simulate(assembly.Model(s, dynamic=True), deck_motion(s.excitation), duration=0.2, dt=1e-3,
                         method="hht")


def test_sampled_channel_between_samples_and_after_the_record():
    """The triangle a = 100 t (t ≤ 0.1 s), 10 − 50 (t − 0.1) (0.1–0.3 s), zero after, m/s²,
    integrated by hand: v = 50 t², x = 100 t³/6 on the rise; with s = t − 0.1,
    v = 0.5 + 10 s − 25 s², x = x(0.1) + 0.5 s + 5 s² − 25 s³/3 on the fall; after the record
    the velocity v(0.3) = 1.5 m/s is kept.  Evaluated off the samples, where the cubic terms
    of the interpolation count."""
    ch = Channel("sampled", t=np.array([0.0, 0.1, 0.3]), a=np.array([0.0, 10.0, 0.0]))
    t = np.array([0.05, 0.2, 0.25, 0.5])
    a, v, x = ch(t)
    s = t[1:3] - 0.1
    x1 = 100 * 0.1 ** 3 / 6
    x3 = x1 + 0.5 * 0.2 + 5 * 0.2 ** 2 - 25 * 0.2 ** 3 / 3
    assert a == pytest.approx([5.0, 5.0, 2.5, 0.0])
    assert v == pytest.approx([50 * 0.05 ** 2, *(0.5 + 10 * s - 25 * s ** 2), 1.5])
    assert x == pytest.approx([100 * 0.05 ** 3 / 6, *(x1 + 0.5 * s + 5 * s ** 2 - 25 * s ** 3 / 3), x3 + 1.5 * 0.2])


def test_a_row_of_blank_cells_in_a_deck_record_is_skipped(tmp_path):
    """A row of empty cells (``,``) between samples is skipped like an empty line: the
    channels equal those of the same record without it."""
    from fem_reference.excitation import read_deck_csv

    body = ["t,az", "0.0,0.0", "0.1,10.0", "0.3,0.0"]
    plain, blank = tmp_path / "plain.csv", tmp_path / "blank.csv"
    plain.write_text("\n".join(body) + "\n")
    blank.write_text("\n".join(body[:2] + [" , "] + body[2:]) + "\n")
    a, b = read_deck_csv(plain), read_deck_csv(blank)
    t = np.linspace(0.0, 0.4, 9)
    for name in ("az",):
        np.testing.assert_array_equal(np.array(a[name](t)), np.array(b[name](t)))


def test_a_sampled_channel_is_at_rest_before_its_record():
    """A record that starts at 0.2 s: before it the deck has no acceleration, no velocity and
    no displacement (the integrals start at the record's first sample)."""
    ch = Channel("sampled", t=np.array([0.2, 0.3, 0.5]), a=np.array([0.0, 10.0, 0.0]))
    a, v, x = ch(np.array([0.0, 0.1, 0.19]))
    assert np.all(a == 0.0) and np.all(v == 0.0) and np.all(x == 0.0)
