"""The adaptive time-step path against the reference path (the fixed step from the stiffest
law), impact by impact, with and without bottoming, per spring law; and its detector."""
import dataclasses

import numpy as np
import pytest

import sms_mj
from sms_mj.engine import adaptive
from sms_mj.engine.physics import SeatPhysics
from sms_mj.engine.simulate import simulate

# (seat, setting, pulse): gas at 100 % does not bottom under 2 g / 300 ms and bottoms under
# 8 g / 100 ms; at 150 % it rests on its extension stop; the coil seat (cubic stops) bottoms
# under both; seat D is the rail principle; "legacy" is seat A coil with a legacy (jumping)
# bottoming coil (reference step 2.5e-6 s: a short run)
# under 7 g / 150 ms the gas at 50 % bottoms deep (1.7 mm of stroke left, 88 g unfiltered),
# far past its law's max_stiffness (the stiffness at 10 % of the stroke); after 8 g / 100 ms
# the coil seat's settling grazes its extension stop at its third rebound (1.92 s): a
# settling step of 32 ms ran late there and lost that touch
CASES = [("seatA-gas", 100, (2, 300)), ("seatA-gas", 100, (8, 100)), ("seatA-gas", 50, (5, 250)),
         ("seatA-gas", 50, (7, 150)), ("seatA-gas", 150, (3, 200)), ("seatA-coil", None, (3, 200)),
         ("seatA-coil", None, (8, 100)), ("seatD", None, (6, 200)), ("legacy", None, (8, 100))]


def _legacy_coil():
    """Seat A coil, its coil a legacy law (k0 = 20 kN/m doubled below 0.237 m and above 0.40 m),
    the cubic stops removed (as in bench/stepping_equivalence.py)."""
    import copy

    from sms_mj.models.base import Element

    m = copy.copy(sms_mj.load_model("seatA-coil"))
    coil = next(e for e in m.elements if e.name == "coil")
    leg = Element("coil", "legacy_bottoming", dict(k0=coil.params["k"], L0=coil.params["L0"], L_min=0.237,
                                                  L_max=0.40, factor=2.0), coil.site_a, coil.site_b)
    m.elements = [leg if e.name == "coil" else e for e in m.elements if e.name != "stops"]
    m.__dict__.pop("_static_cache", None)
    return m


@pytest.mark.parametrize("seat,setting,pulse", CASES)
def test_adaptive_matches_reference(seat, setting, pulse):
    if seat == "legacy":
        model, duration = _legacy_coil(), 0.5
    else:
        model, duration = sms_mj.load_model(seat, **({"setting_pct": setting} if setting else {})), None
    deck = sms_mj.half_sine(peak_g=pulse[0], duration_ms=pulse[1])
    ref = simulate(model, deck, duration=duration, record_bodies=False, stepping="reference")
    ada = simulate(model, deck, duration=duration, record_bodies=False, stepping="adaptive")
    assert ada.stepping == "adaptive" and ada.steps["large"] > 0 and ada.dt == ref.dt
    a, b = ref.summary, ada.summary
    # the adaptive path's bounds: 1 % (or 0.05 g) on the peak, 0.5 mm on the spring, equal bottoming
    assert abs(b.peak_seat_accel_g - a.peak_seat_accel_g) <= max(0.01 * a.peak_seat_accel_g, 0.05)
    assert abs(b.min_spring_length_m - a.min_spring_length_m) <= 5e-4
    assert abs(b.max_spring_length_m - a.max_spring_length_m) <= 5e-4
    assert b.bottoming_events == a.bottoming_events
    # small steps where the detector calls the reference's own states hot
    ph = SeatPhysics(model, model.compile())
    ph.d.qpos[:] = ref.qpos[0]
    meff = ph.effective_masses(constrained=True)
    need = adaptive.needed_step(model, ref.lengths, ref.rates, meff, ada.dt_large, h_small=ref.dt,
                                h_large=ada.dt_large)
    if need.min() < 0.5 * ada.dt_large:
        assert ada.steps["small"] > 0
    if seat == "seatA-gas" and pulse == (7, 150):
        assert need.min() == ref.dt  # the deep bottoming needs the reference step itself
    if seat == "legacy":
        assert a.bottoming_events > 0  # the jump is crossed (the closures' time constant held)


def test_the_spring_laws_in_the_detector():
    """Hot near the gas spring's bottoming, not at rest; a legacy law's force jump is hot
    where the reach of the next step crosses it."""
    model = sms_mj.load_model("seatA-gas", setting_pct=100)
    res = simulate(model, None, duration=0.1, record_bodies=False)
    gas = model.elements.index(next(e for e in model.elements if e.name == "gas"))
    meff = np.full(len(model.elements), 1.0)
    L0 = res.lengths[-1].copy()
    V0 = np.zeros_like(L0)
    k_rest = adaptive.tangent_stiffness(model.elements[gas], L0[gas:gas + 1], V0[gas:gas + 1])[0]
    h = 0.9 * 0.3 / np.sqrt(k_rest / meff[gas])  # just inside the bound at rest
    assert not adaptive.hot(model, L0[None, :], V0[None, :], meff, h)[0]
    Lb = L0.copy()
    gp = model.elements[gas].params
    Lb[gas] = gp["L_pr"] + gp.get("L_br", 0.0) + 0.05 * gp["stroke"]  # 5 % of the stroke left
    assert adaptive.hot(model, Lb[None, :], V0[None, :], meff, h)[0]

    from sms_mj.models.base import Element, SeatModel
    from sms_mj.models.base import SLIDE, inertial

    leg = Element("s", "legacy_bottoming", dict(k0=1e4, L0=0.5, L_min=0.3, L_max=0.6, factor=10.0), "a", "b")

    def build(spec, _):
        b = spec.worldbody.add_body(name="m", pos=[0, 0, 0.45])
        b.add_joint(name="z", type=SLIDE, axis=[0, 0, 1])
        inertial(b, 10.0)
        b.add_site(name="b")
        spec.worldbody.add_site(name="a")

    m2 = SeatModel("leg", {}, build, [leg], "b")
    meff2 = np.array([10.0])
    h2 = 1e-3  # soft stiffness: 1e4 N/m on 10 kg is ω 31.6 rad/s, h·ω = 0.03
    L = np.array([[0.302], [0.35]])
    V = np.array([[-2.0], [-2.0]])  # the reach 2|V|h = 4 mm crosses L_min = 0.3 only from 0.302
    assert adaptive.hot(m2, L, V, meff2, h2).tolist() == [True, False]


def test_linear_seat_takes_only_large_steps_and_a_given_dt_is_kept():
    sdof = sms_mj.load_model("sdof", fn_hz=2.0, zeta=0.3)  # no zones: never hot
    deck = sms_mj.half_sine(peak_g=4, duration_ms=200)
    ref = simulate(sdof, deck, stepping="reference")
    ada = simulate(sdof, deck, stepping="adaptive")
    assert ada.steps["small"] == 0 and ada.dt_large > ref.dt
    assert ada.summary.peak_seat_accel_g == pytest.approx(ref.summary.peak_seat_accel_g, rel=1e-3)
    fixed = simulate(sdof, deck, stepping="adaptive", dt=5e-4)
    assert fixed.stepping == "reference" and fixed.dt == 5e-4
    assert simulate(sdof, deck).stepping == "adaptive"  # the default


def test_cli_stepping_flag(capsys):
    import json

    from sms_mj.cli import main

    argv = ["simulate", "--seat", "seatA-gas", "--setting", "100", "--pulse", "half-sine", "--peak-g", "5",
            "--duration-ms", "250", "--json"]
    assert main(argv) == 0  # adaptive, the default
    ada = json.loads(capsys.readouterr().out)
    assert main(argv + ["--stepping", "reference"]) == 0
    ref = json.loads(capsys.readouterr().out)
    assert ada["dt_s"] == ref["dt_s"]
    assert ada["peak_seat_accel_g"] == pytest.approx(ref["peak_seat_accel_g"], rel=0.01)
    assert main(argv + ["--stepping", "sometimes"]) == 2  # argparse's refusal, returned by main()
    assert "--stepping: invalid choice: 'sometimes'" in capsys.readouterr().err


def test_resample_recovers_a_peak_between_large_steps():
    """A cosine of ω = 150 rad/s sampled at h = 2 ms (h·ω = 0.3), its peak halfway between two
    samples: linear interpolation loses 1 − cos(hω/2) = 1.1 % there; the cubic spline's error
    is of order (hω)⁴/384 = 2e-5 of the amplitude (closed forms)."""
    w, h = 150.0, 2e-3
    t = np.concatenate([np.arange(0.0, 0.1, h / 8), np.arange(0.1, 0.3, h)])  # a small-step stretch, then large steps
    t0 = 0.2 + h / 2  # the peak, halfway between two large-step samples
    y = np.cos(w * (t - t0))[:, None]
    grid, out = adaptive.resample(t, y, 1e-5)
    exact = np.cos(w * (grid - t0))
    inner = (grid > 0.11) & (grid < 0.29)
    assert 1 - np.cos(w * h / 2) > 0.011  # what a linear interpolation would lose at the peak
    assert np.max(np.abs(out[inner, 0] - exact[inner])) < 2 * (w * h) ** 4 / 384
    assert out[inner, 0].max() == pytest.approx(1.0, abs=1e-4)


def test_resample_is_the_not_a_knot_spline_and_keeps_kinks():
    """Without breaks the pieces are scipy's not-a-knot ``CubicSpline`` (an independent
    implementation; uneven steps, with 1e-7 s steps onto breakpoints among 8 ms ones, and
    2, 3, 4 samples); with a break at a sample a kink is kept: |t − 0.5| is piecewise
    linear, so the two pieces give it exactly, where one spline rings on both sides."""
    from scipy.interpolate import CubicSpline

    rng = np.random.default_rng(3)
    for n in (2, 3, 4, 5, 60, 700):
        dt = rng.uniform(1e-4, 8e-3, n - 1)
        if n > 10:
            dt[rng.integers(0, n - 1, 6)] = 1e-7
        t = np.concatenate([[0.0], np.cumsum(dt)])
        y = rng.normal(size=(n, 4))
        grid, out = adaptive.resample(t, y, t[-1] / 97 if n < 10 else 2e-4)
        ref = CubicSpline(t, y, axis=0)(grid)
        assert np.max(np.abs(out - ref)) < 1e-12 * np.max(np.abs(ref))
    t = np.linspace(0.0, 1.0, 41)
    y = np.abs(t - 0.5)[:, None]
    grid, out = adaptive.resample(t, y, 0.01, breaks=[0.5, 2.0])  # a break past the samples is ignored
    assert np.max(np.abs(out[:, 0] - np.abs(grid - 0.5))) < 1e-14
    _, one = adaptive.resample(t, y, 0.01)
    assert np.max(np.abs(one[:, 0] - np.abs(grid - 0.5))) > 1e-3


def test_spline_columns_and_rows_are_scipys_spline():
    """A :class:`Spline`'s columns (a range, the grid cut short) and its rows at some grid
    samples are scipy's not-a-knot ``CubicSpline`` there (an independent implementation)."""
    from scipy.interpolate import CubicSpline

    rng = np.random.default_rng(8)
    t = np.concatenate([[0.0], np.cumsum(rng.uniform(1e-4, 8e-3, 300))])
    y = rng.normal(size=(t.size, 6))
    sp = adaptive.Spline(t, y, 2e-4)
    grid = np.arange(sp.n) * 2e-4
    ref = CubicSpline(t, y, axis=0)(grid)
    cols = sp.columns(2, 5, n=sp.n - 7)
    assert cols.shape == (sp.n - 7, 3) and np.max(np.abs(cols - ref[:-7, 2:5])) < 1e-12 * np.max(np.abs(ref))
    idx = np.array([0, 17, sp.n // 2, sp.n - 1])
    assert np.max(np.abs(sp.rows(4, 6, idx) - ref[idx, 4:6])) < 1e-12 * np.max(np.abs(ref))


def test_adaptive_result_fields_read_lazily_are_the_spline():
    """An adaptive run's fields that are evaluated on first read (seat_rel_pos … qpos) are the
    same arrays as its spline evaluated whole, and kept once read."""
    import sms_mj
    from sms_mj.engine.simulate import LAZY_FIELDS

    seat = sms_mj.load_model("seatA-gas", setting_pct=100, occupant_kg=70)
    res = sms_mj.simulate(seat, sms_mj.half_sine(peak_g=5, duration_ms=100), duration=0.4)
    assert res.stepping == "adaptive" and all(callable(res.lazy[f]) for f in LAZY_FIELDS if f != "angle")
    pos = res.seat_rel_pos
    assert res.seat_rel_pos is pos and pos.shape == (res.t.size, 3)
    assert res.rates.shape == res.lengths.shape and res.qpos.shape[0] == res.t.size
    with pytest.raises(dataclasses.FrozenInstanceError):
        res.t = res.t[:1]  # a result is frozen
    # the absolute acceleration from the lazily read relative signals and the deck
    from sms_mj.engine.physics import absolute_acceleration

    acc = absolute_acceleration(res.deck, res.seat_rel_pos, res.seat_rel_vel, res.seat_rel_acc)
    assert np.max(np.abs(acc - res.seat_acc)) < 1e-6 * np.max(np.abs(res.seat_acc))


def test_rest_before_the_deck_moves_is_not_stepped(monkeypatch):
    """From the static equilibrium the seat does not move until the deck does (here a free
    fall at 0.3 s): those large steps are not taken and their samples are the rest state;
    the run is the one that steps through the rest to within its drift (about 1e-10 m), and
    the seat is exactly at rest before the free fall (one spline through the jump rang at
    0.02 g there)."""
    from sms_mj import G
    from sms_mj.engine.deck import DeckExcitation

    model = sms_mj.load_model("seatA-gas", setting_pct=100)
    t = np.arange(0.0, 1.0, 1e-3)
    deck = DeckExcitation(az=np.where(t > 0.3, -G, 0.0), t=t)
    assert deck.rest_until() == pytest.approx(0.3)
    skip = simulate(model, deck, duration=0.6, record_bodies=False)
    monkeypatch.setattr(DeckExcitation, "rest_until", lambda self: 0.0)
    full = simulate(model, deck, duration=0.6, record_bodies=False)
    assert skip.steps == full.steps and skip.stepping == "adaptive"
    before = skip.t < 0.299
    assert np.all(skip.qpos[before] == skip.qpos[0]) and np.all(skip.seat_acc[before] == skip.seat_acc[0])
    assert np.max(np.abs(skip.qpos - full.qpos)) < 1e-9
    assert np.max(np.abs(skip.seat_acc - full.seat_acc)) < 1e-6 * G


def test_a_stop_asked_inside_the_rest_steps_the_rest():
    """A ``stop`` whose first check falls before the deck moves: the rest is stepped (the stop
    sees real samples), not skipped, and a stop that never fires gives the run without one to
    within the rest's drift (the skipped rest's samples once had no sensor data)."""
    from sms_mj import G
    from sms_mj.engine.deck import DeckExcitation

    model = sms_mj.load_model("seatA-gas", setting_pct=100)
    t = np.arange(0.0, 1.0, 1e-3)
    deck = DeckExcitation(az=np.where(t > 0.3, -G, 0.0), t=t)
    seen = []
    res = simulate(model, deck, duration=0.6, record_bodies=False, stop_after=0.0,
                   stop=lambda ph, row: seen.append(row[0]) is not None)
    ref = simulate(model, deck, duration=0.6, record_bodies=False)
    assert seen and res.t.size == ref.t.size
    # the stop is asked every 0.05 s (the docstring's cadence) from 0.05 s, on the first sample
    # past each check: 0.6 s gives 12 checks at most, and at least 9 with the ≤ 8 ms steps; a
    # skipped rest (the deck moves at 0.3 s) would leave 6 at most
    assert 9 <= len(seen) <= 12
    assert np.max(np.abs(res.qpos - ref.qpos)) < 1e-9
    assert np.max(np.abs(res.seat_acc - ref.seat_acc)) < 1e-6 * G


def test_deck_rest_until():
    """The time up to which the input is exactly zero: a half-sine's start; the sample before
    a record's first nonzero one (its interpolant is zero up to there); a record's first
    sample where that is nonzero (zero before the record); no input: forever."""
    from sms_mj.engine.deck import DeckExcitation, HalfSine

    t = np.arange(0.5, 1.0, 1e-3)
    az = np.zeros_like(t)
    az[100:] = 2.0
    assert DeckExcitation(az=az, t=t).rest_until() == pytest.approx(t[99])
    assert DeckExcitation(az=az[100:], t=t[100:]).rest_until() == pytest.approx(t[100])
    assert DeckExcitation(az=HalfSine(30.0, 0.1, start=0.2), ax=HalfSine(5.0, 0.1, start=0.4)).rest_until() == 0.2
    assert DeckExcitation().rest_until() == np.inf


def test_deck_quiet_from():
    """The time from which the deck is at rest for good: a half-sine's end; the sample after a
    record's last nonzero one; a record's last sample where that is nonzero (zero after the
    record); no input: from the start; a pitch input: never (it leaves the deck turning)."""
    from sms_mj.engine.deck import DeckExcitation, HalfSine

    t = np.arange(0.0, 1.0, 1e-3)
    az = np.zeros_like(t)
    az[100:400] = 2.0
    assert DeckExcitation(az=az, t=t).quiet_from() == pytest.approx(t[400])
    assert DeckExcitation(az=az[:300], t=t[:300]).quiet_from() == pytest.approx(t[299])
    assert DeckExcitation(az=HalfSine(30.0, 0.1, start=0.2), ax=HalfSine(5.0, 0.1, start=0.4)).quiet_from() == 0.5
    assert DeckExcitation().quiet_from() == 0.0
    assert DeckExcitation(az=HalfSine(30.0, 0.1), pitch_acc=HalfSine(1.0, 0.1)).quiet_from() == np.inf


def test_quiet_step_closed_form():
    """The settling step: HOT/(REST_MARGIN·ω) of a lightly damped one-degree-of-freedom seat
    (ω = 2π·f_n), rounded down to h_L·2^j: f_n = 3 Hz gives 0.3/(1.4·18.85) = 11.4 ms → 8 ms
    at h_L = 4 ms; f_n = 1 Hz gives 34.1 ms → QUIET_MAX = 16 ms; f_n = 10 Hz gives 3.4 ms,
    and the quiet step is never below h_L (8 ms)."""
    from sms_mj.engine import timestep

    for fn, h_l, want in ((3.0, 4e-3, 8e-3), (1.0, 4e-3, 16e-3), (10.0, 8e-3, 8e-3)):
        sdof = sms_mj.load_model("sdof", fn_hz=fn, zeta=0.05)
        ph = SeatPhysics(sdof, sdof.compile())
        meff = ph.effective_masses(constrained=True)
        assert timestep.quiet_step(sdof, ph, meff, h_large=h_l) == pytest.approx(want)
    assert 0.3 / (1.4 * 2 * np.pi * 3.0) == pytest.approx(11.37e-3, rel=1e-3)


def test_steps_grow_only_once_the_deck_is_quiet(monkeypatch):
    """After a 2 g / 400 ms half-sine on a 2 Hz seat the free settling takes 16 ms steps (the
    quiet step) where h_L = 8 ms (the input's 400 ms/50), and no step above h_L comes before
    the pulse's end (the pulse is longer than a chunk); the response agrees with the run held
    at h_L (peak, extreme lengths, the whole length history) and with the reference path."""
    from sms_mj.engine import timestep

    sdof = sms_mj.load_model("sdof", fn_hz=2.0, zeta=0.05)
    deck = sms_mj.half_sine(peak_g=2, duration_ms=400)
    seen = []
    roll = adaptive._roll

    def spy(m, d, state, nstep):
        seen.append((float(state[0]), float(m.opt.timestep)))
        return roll(m, d, state, nstep)

    monkeypatch.setattr(adaptive, "_roll", spy)
    quiet = simulate(sdof, deck, duration=3.0, record_bodies=False)
    t_h = np.array(seen)
    assert t_h[:, 1].max() == pytest.approx(16e-3) and quiet.dt_large == pytest.approx(8e-3)
    assert np.all(t_h[t_h[:, 1] > 8.001e-3, 0] >= 0.4 - 1e-9)
    monkeypatch.setattr(timestep, "quiet_step", lambda *a, h_large, **k: h_large)
    held = simulate(sdof, deck, duration=3.0, record_bodies=False)
    ref = simulate(sdof, deck, duration=3.0, record_bodies=False, stepping="reference")
    for other in (held, ref):
        assert quiet.summary.peak_seat_accel_g == pytest.approx(other.summary.peak_seat_accel_g, rel=1e-3)
        assert abs(quiet.lengths.max() - other.lengths.max()) < 1e-5
        assert abs(quiet.lengths.min() - other.lengths.min()) < 1e-5
        n = min(quiet.t.size, other.t.size)
        assert np.max(np.abs(quiet.lengths[:n] - other.lengths[:n])) < 1e-4


def test_step_levels():
    assert adaptive._level(1.0, 0.01, 1.0) == 1.0
    assert adaptive._level(0.6, 0.01, 1.0) == 0.5
    assert adaptive._level(0.25, 0.01, 1.0) == 0.25
    assert adaptive._level(0.001, 0.01, 1.0) == 0.01


def test_sea_window_with_a_sharp_deck_feature_matches_reference():
    """One window of the default sweep's sea at 35 kn (seed 11, run 3: 100 %, impact 11), whose sampled
    deck has a sharp rise: the absolute seat acceleration formed on the large steps' own
    times stays within the adaptive path's bound (resampling the relative one moved this peak by 3.7 %)."""
    import tomllib

    from sms_mj import G, sweep
    from sms_mj.engine.deck import DeckExcitation
    from sms_mj.sweep.sources import deck_source
    from sms_mj.sweep.spec import build_model

    d = tomllib.loads(sweep.DEFAULT_SWEEP.read_text())
    spec = sweep.parse({**d, "duration_s": 300.0, "seed": 11, "occupant": "rigid", "belted": False,
                        "sea": {**d["sea"], "speed_kn": 35.0}}, "test")
    run = spec.runs[3]
    src = deck_source(spec, run)
    model, _ = build_model(spec.model, run.params)
    w0, w1, idx = _impact_window(src, 11)
    t = np.arange(w0, w1, 1e-3)
    deck = DeckExcitation(az=src.signal(t, idx), t=t - t[0])
    out = [simulate(model, deck, duration=float(t[-1] - t[0]), record_bodies=False, stepping=s)
           for s in ("reference", "adaptive")]
    assert out[1].stepping == "adaptive"
    a, b = (r.seat_acc[:, 2].max() / G for r in out)
    assert abs(b - a) <= max(0.01 * a, 0.05)


def test_constrained_effective_mass_is_the_kinetic_energy_of_the_linkage():
    """Seat A is one degree of freedom once its closures hold: moving at spring length rate V,
    its kinetic energy is ½ m V², m the constrained effective mass along the spring.  Checked
    against the kinetic energy ½ q̇ᵀ M q̇ of a simulated state (q̇ from the positions by
    central differences), and far above the unconstrained mass 1/(J M⁻¹ Jᵀ)."""
    import mujoco

    model = sms_mj.load_model("seatA-gas", setting_pct=100)
    res = simulate(model, sms_mj.half_sine(peak_g=4, duration_ms=150), record_bodies=False, stepping="reference")
    gas = res.element_names.index("gas")
    k = int(np.argmax(np.abs(res.rates[:, gas])))  # fastest compression
    qdot = (res.qpos[k + 1] - res.qpos[k - 1]) / (2 * res.dt)
    ph = SeatPhysics(model, model.compile())
    ph.d.qpos[:] = res.qpos[k]
    mujoco.mj_forward(ph.m, ph.d)
    M = np.zeros((ph.m.nv, ph.m.nv))
    mujoco.mj_fullM(ph.m, ph.d, M)
    V = res.rates[k, gas]
    m_energy = float(qdot @ M @ qdot) / V ** 2
    m_c = ph.effective_masses(constrained=True)[gas]
    assert m_c == pytest.approx(m_energy, rel=2e-3)
    assert m_c > 50 * ph.effective_masses()[gas]


@pytest.mark.parametrize("seat,setting", [("seatA-gas", 50), ("seatA-gas", 150), ("seatA-coil", None),
                                          ("seatD", None), ("seatE", None)])
def test_zone_boundaries_of_laws_without_jumps_are_smooth(seat, setting):
    """The detector lets the stiffness bound alone set the step across a zone boundary of a
    law without a force jump: that rests on the force and its slope being continuous there.
    At each boundary of each such spring of the library seats (found by bisection on the
    zone) the force does not jump and the one-sided stiffnesses agree to 1e-4 of the law's
    largest stiffness (a stiffness step would differ by about all of it)."""
    model = sms_mj.load_model(seat, **({"setting_pct": setting} if setting else {}))
    n = 0
    for el in model.elements:
        if not el.is_spring or getattr(el.module, "force_jump", None) is not None:
            continue
        L = np.linspace(0.02, 1.5, 200_001)
        z = np.asarray(el.zone(L))
        for i in np.flatnonzero(np.diff(z) != 0):
            lo, hi = L[i], L[i + 1]
            zl = float(np.asarray(el.zone(np.array([lo])))[0])
            for _ in range(60):
                mid = 0.5 * (lo + hi)
                if float(np.asarray(el.zone(np.array([mid])))[0]) == zl:
                    lo = mid
                else:
                    hi = mid
            e = 1e-7
            f = np.asarray(el.force(np.array([lo - 2 * e, lo, hi, hi + 2 * e]), np.zeros(4)), dtype=float)
            if not np.all(np.isfinite(f)):
                continue  # past a law's own limit (a zero gas column), not a zone boundary
            k_left, k_right = (f[1] - f[0]) / (2 * e), (f[3] - f[2]) / (2 * e)
            jump = abs(f[2] - f[1])
            assert jump <= 1e-6 * max(1.0, abs(f[1])), (el.name, lo)
            # a stiffness step of the law would show at its full size (k0 to the bottomed k)
            assert abs(k_left - k_right) <= 1e-4 * el.max_stiffness(), (el.name, lo, k_left, k_right)
            n += 1
    assert n >= 2


def test_deck_breakpoints():
    """A sampled deck's jumps and kinks are breakpoints, its smooth content is not; a
    half-sine's breakpoints are its ends (closed forms: a 1 ms ramp of 1 g is a slope change
    of 9.81e3 m/s³ at each end; a 2 Hz sine of 3 g sampled at 1 kHz changes its slope by at
    most a ω² Δt = 4.65 m/s³ a sample)."""
    from sms_mj import G
    from sms_mj.engine.deck import BREAK_TOL, DeckExcitation

    t = np.arange(0.0, 1.0, 1e-3)
    az = 3 * G * np.sin(2 * np.pi * 2.0 * t)
    az[(t >= 0.3005) & (t < 0.6)] -= G * np.clip((t[(t >= 0.3005) & (t < 0.6)] - 0.3005) / 1e-3 + 0.5, 0, 1)
    h = 4e-3
    assert 3 * G * (2 * np.pi * 2.0) ** 2 * 1e-3 * h < BREAK_TOL * 4 * G  # the sine alone makes none
    b = DeckExcitation(az=az, t=t).breakpoints(h)
    assert b.tolist() == pytest.approx([0.0, 0.300, 0.301, 0.599, 0.600, 0.999], abs=1e-9)
    hs = sms_mj.half_sine(peak_g=5, duration_ms=120)
    assert hs.breakpoints(h).tolist() == pytest.approx([0.0, 0.12])


def test_steps_end_on_the_deck_breakpoints():
    """No step crosses a breakpoint: the step times include each one (here off the step grid,
    and a run of breaks 1 ms apart, closer than h_L)."""
    import mujoco

    sdof = sms_mj.load_model("sdof", fn_hz=2.0, zeta=0.3)
    m = sdof.compile()
    ph = SeatPhysics(sdof, m)
    meff = ph.effective_masses(constrained=True)
    breaks = np.concatenate([[0.1234, 0.1239, 0.3001], 0.4 + 1e-3 * np.arange(30)])  # the last: a noisy record's
    mujoco.mj_forward(m, ph.d)
    t, sd, qp, small, large = adaptive.step(m, ph.d, sdof, ph, duration=0.5, h_small=1e-4, h_large=4e-3, meff=meff,
                                            breaks=breaks)
    for tb in breaks:
        assert np.min(np.abs(t - tb)) < 1e-12
    assert np.all(np.diff(t) <= 4e-3 * (1 + 1e-9)) and large > 0 and small >= 2
    assert small + large == t.size  # every sample is a step taken, counted once


def test_the_stop_ends_the_run_at_its_first_true_check():
    """A stop that is true from the start, asked from stop_after = 0.1 s: the run ends on the
    first sample at or after 0.1 s (the cadence starts there), the samples after it dropped
    and the step counts cut with them."""
    import mujoco

    sdof = sms_mj.load_model("sdof", fn_hz=2.0, zeta=0.3)
    m = sdof.compile()
    ph = SeatPhysics(sdof, m)
    meff = ph.effective_masses(constrained=True)
    ph.d.qvel[:] = 0.2  # moving, so that nothing is skipped as rest
    mujoco.mj_forward(m, ph.d)
    t, sd, qp, small, large = adaptive.step(m, ph.d, sdof, ph, duration=1.0, h_small=1e-4, h_large=4e-3, meff=meff,
                                            stop=lambda ph_, row: True, stop_after=0.1)
    assert t[-1] == pytest.approx(0.1, abs=1e-9) and t.size == 26
    assert small + large == t.size and sd.shape[0] == qp.shape[0] == t.size


def test_closures_follow_the_step_under_a_bottoming_spike():
    """A deep gas bottoming in a sea (seat A gas 25 %, 90 kg, H1/3 1.5 m, 35 kn, seed 1, run
    1, impact 19: 180 g unfiltered within 2 ms, 0.8 mm of stroke left): with the closures'
    time constant held at the large step's 2 ms the linkage gives and the rebound's spring
    length came out 0.58 mm short of the reference path (itself converged: 0.04 mm from
    dt = 2.5e-5 s); following the step (down to 0.5 ms, an 8× span at h_L = 8 ms) it agrees
    to 0.1 mm (with the floor at 1 ms: 0.16 mm)."""
    import tomllib

    from sms_mj import sweep
    from sms_mj.engine.deck import DeckExcitation
    from sms_mj.sweep.sources import deck_source
    from sms_mj.sweep.spec import build_model

    d = tomllib.loads(sweep.DEFAULT_SWEEP.read_text())
    d.update(duration_s=300.0, params={"setting_pct": [25.0, 37.5, 50.0], "occupant_kg": 90.0},
             sea={**d["sea"], "hs_m": 1.5, "speed_kn": 35.0}, occupant="rigid", belted=False)
    spec = sweep.parse(d, "test")
    run = spec.runs[1]
    src = deck_source(spec, run)
    model, spring = build_model(spec.model, run.params)
    # the strut's bumper removed: the spike this test is about is the gas alone bottoming
    gas = next(e for e in model.elements if e.name == spring)
    gas.params.update(L_bump=0.0, k_bump=0.0, alpha_bump=0.0)
    w0, w1, idx = _impact_window(src, int(np.argmax(src.sea.peaks)))  # the hardest impact of the run
    t = np.arange(int(np.floor(w0 * 1000 + 1e-9)), int(np.ceil(w1 * 1000))) / 1000
    deck = DeckExcitation(az=src.signal(t, idx), t=t - t[0])
    out = [simulate(model, deck, duration=float(t[-1] - t[0]), record_bodies=False, stepping=s)
           for s in ("reference", "adaptive")]
    i = out[0].element_names.index(spring)
    L = [r.lengths[:, i] for r in out]
    assert L[0].min() - model.elements[i].params["L_pr"] < 1.5e-3  # deep: under 1.5 mm of stroke left
    assert abs(L[1].max() - L[0].max()) < 1e-4
    assert out[1].summary.peak_seat_accel_g == pytest.approx(out[0].summary.peak_seat_accel_g, rel=2e-3)


def test_a_model_compiled_once_gives_the_same_runs():
    """simulate(compiled_cache=) reuses one compiled model: a short deck, a longer one (the
    block grows), the short one again (stale samples past its block) on the reference path
    after an adaptive run (the closures' time constants reset), and a longer one still give
    exactly the runs of freshly compiled models; another model is never served the first's."""
    from sms_mj import G
    from sms_mj.engine.deck import DeckExcitation

    model = sms_mj.load_model("seatA-gas", setting_pct=100)
    t = np.arange(0.0, 1.2, 1e-3)
    long = DeckExcitation(az=3 * G * np.sin(np.pi * np.clip(t - 0.2, 0, 0.15) / 0.15), t=t)
    short = DeckExcitation(az=np.where(t[:600] < 0.1, -G, 0.0), t=t[:600])
    cache = {}
    longer = DeckExcitation(az=np.concatenate([long.az, long.az]), t=np.arange(2 * t.size) * 1e-3)
    for deck, stepping in ((short, "adaptive"), (long, "adaptive"), (short, "reference"), (longer, "adaptive")):
        a = simulate(model, deck, duration=0.8, record_bodies=False, stepping=stepping, compiled_cache=cache)
        b = simulate(model, deck, duration=0.8, record_bodies=False, stepping=stepping)
        assert np.array_equal(a.seat_acc, b.seat_acc) and np.array_equal(a.lengths, b.lengths)
    assert len(cache) == 1
    other = sms_mj.load_model("seatA-gas", setting_pct=50)
    a = simulate(other, short, duration=0.8, record_bodies=False, compiled_cache=cache)
    b = simulate(other, short, duration=0.8, record_bodies=False)
    assert np.array_equal(a.seat_acc, b.seat_acc)


def test_needed_step_is_the_bound_at_the_stiffest_probe():
    """needed_step against the rule written out here: 0.3·√(m/k) (RK4's accurate bound
    h·ω ≤ 0.3, stated here, not read from the code), k the largest tangent stiffness at
    L + q·2|V|h for q in −1, −½, 0, ½, 1, clipped to [h_S, h_L]; on seat A's gas spring
    approaching bottoming, where the stiffest probe is the one a full reach ahead."""
    model = sms_mj.load_model("seatA-gas", setting_pct=100)
    gas = next(i for i, e in enumerate(model.elements) if e.name == "gas")
    el = model.elements[gas]
    meff = np.full(len(model.elements), np.inf)
    meff[gas] = 600.0
    h, h_s, h_l = 4e-3, 1e-5, 4e-3
    Ls = el.params["L_pr"] + np.array([0.03, 0.02, 0.012, 0.009])  # stroke left, m
    V = np.full(Ls.size, -1.0)
    L = np.tile(el.params["L_pr"] + 0.05, (Ls.size, len(model.elements)))
    L[:, gas] = Ls
    R = np.zeros_like(L)
    R[:, gas] = V
    got = adaptive.needed_step(model, L, R, meff, h, h_small=h_s, h_large=h_l)
    reach = 2 * np.abs(V) * h
    k = np.max([adaptive.tangent_stiffness(el, Ls + q * reach, V) for q in (-1.0, -0.5, 0.0, 0.5, 1.0)], axis=0)
    want = np.clip(0.3 * np.sqrt(meff[gas] / k), h_s, h_l)
    assert got == pytest.approx(want, rel=1e-9)
    assert want.min() < h_l  # the rule bites here
    k_half = np.max([adaptive.tangent_stiffness(el, Ls + q * reach, V) for q in (-0.5, 0.0, 0.5, 1.0)], axis=0)
    assert np.any(k > 1.1 * k_half)  # the full-reach probe is the stiffest somewhere


@pytest.mark.parametrize("seat", ["seatA-gas", "seatA-coil"])
def test_chunk_scan_is_needed_step(seat):
    """The step loop's compiled scan over a chunk's sensor rows against needed_step on the
    same lengths and rates: the first row that needs less than h, the step it needs, and
    what the last row allows at another ceiling's reach; a chunk with no such row gives
    j = −1; the legacy bottoming's jump (h_S where a zone change is in reach) included."""
    model = _legacy_coil() if seat == "seatA-coil" else sms_mj.load_model(seat, setting_pct=100)
    ph = SeatPhysics(model, model.compile())
    meff = ph.effective_masses(constrained=True)
    ilen = [ph.sensor_slice(f"{e.name}_length") for e in model.elements]
    irate = [ph.sensor_slice(f"{e.name}_rate") for e in model.elements]
    checked = adaptive._Checked(model, meff, 16e-3)
    assert checked.items
    scan = checked.scanner(ilen, irate)
    rng = np.random.default_rng(5)
    L0, h_s = ph.element_lengths(), 2e-4
    for trial in range(40):
        n = int(rng.integers(1, 30))
        # lengths from rest down to deep in the bottoming zone, rates up to 3 m/s
        L = L0[None, :] * (1 - rng.uniform(0, 0.5, (n, L0.size)) * rng.uniform(0, 1) ** 3)
        V = rng.uniform(-3, 3, (n, L0.size)) * rng.uniform(0, 1)
        sens = np.zeros((n, ph.m.nsensordata))
        sens[:, ilen], sens[:, irate] = L, V
        h, top, top_new = [8e-3, 16e-3, 4e-3][trial % 3], 8e-3 if trial % 2 else 16e-3, 16e-3
        j, need_j, up = scan(sens, h, top, top_new, h_s, True)
        need = adaptive.needed_step(model, L, V, meff, h, h_small=h_s, h_large=top, checked=checked)
        bad = np.flatnonzero(need < h * (1 - 1e-9))
        want_up = adaptive.needed_step(model, L[-1:], V[-1:], meff, top_new, h_small=h_s, h_large=top_new,
                                       checked=checked)[0]
        if bad.size:
            assert (j, need_j) == (bad[0], need[bad[0]])
        else:
            assert (j, up) == (-1, want_up)
        j0, _, up0 = scan(sens, h, top, top_new, h_s, False)  # at h_S: nothing is cut
        assert (j0, up0) == (-1, want_up)


@pytest.mark.parametrize("duration", [0.35, 1.2])
def test_the_run_ends_at_its_duration(duration, monkeypatch):
    """adaptive.step goes on until a step starts at or after the duration and no further:
    its last sample (the state the last step starts from) lies within one quiet step of the
    duration (a run that went on would cost time only, its output cut to the duration)."""
    model = sms_mj.load_model("seatA-gas", setting_pct=100)
    seen = {}
    step = adaptive.step

    def spy(*a, **k):
        out = step(*a, **k)
        seen["t"], seen["h"] = out[0], max(k["h_large"], k["h_quiet"] or 0.0)
        return out

    monkeypatch.setattr(adaptive, "step", spy)
    res = simulate(model, sms_mj.half_sine(peak_g=4, duration_ms=200), duration=duration, record_bodies=False)
    assert res.stepping == "adaptive"
    assert duration - seen["h"] <= seen["t"][-1] <= duration + seen["h"]


def _impact_window(src, i):
    """(start, end, [i]) s of the sea: impact i of a sweep's deck source, from 0.3 s before its
    free fall to 1.5 s after its half-sine (a rerun's window, sms_mj.sweep.run.PRE_S/POST_S)."""
    return (max(src.times[i] - src.free_fall[i] - 0.3, 0.0), src.times[i] + src.durations[i] + 1.5, [i])
