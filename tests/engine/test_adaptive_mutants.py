"""The adaptive path's chunk lengths (``sms_mj.engine.adaptive``, ``_Stepping._chunk_steps``)
against the rule its docstrings state, the numbers written here as documented: an optimistic
chunk at the large step h_L is 0.25 s long (``LARGE_CHUNK_S``, "the optimistic chunk at the
large step"), about as many steps at any large level (h ≥ h_L: the quiet levels h_L·2^j);
at a smaller step it is 0.02 s (``SMALL_CHUNK_S``, "the chunk at the small step before the
state is checked again"); no chunk runs across a deck breakpoint, and a run of equally spaced
breaks closer than h is taken in one chunk at their spacing (``step``: "a run of breaks
spaced equally closer than h is stepped at their spacing").  Units: s.
"""
import math

import mujoco
import numpy as np
import pytest

import sms_mj
from sms_mj.engine import adaptive
from sms_mj.engine.physics import SeatPhysics


def _stepping(*, h_large, h_small=1e-4, breaks=None):
    """A run's stepping state on the 2 Hz sdof seat, its chunk count limit lifted (1 << 16,
    the largest a chunk grows to) so that the chunk length is what bounds a chunk."""
    sdof = sms_mj.load_model("sdof", fn_hz=2.0, zeta=0.3)
    m = sdof.compile()
    ph = SeatPhysics(sdof, m)
    mujoco.mj_forward(m, ph.d)
    run = adaptive._Stepping(m, ph.d, sdof, ph, duration=100.0, h_small=h_small, h_large=h_large,
                             meff=ph.effective_masses(constrained=True), stop=None, stop_after=0.0, breaks=breaks,
                             quiet_from=math.inf, h_quiet=None)
    run.n_chunk = 1 << 16
    return run


def test_first_chunk_is_a_quarter_second_of_large_steps():
    """A run starts with chunks of 0.25 s/h_L steps: 50 at h_L = 5 ms."""
    sdof = sms_mj.load_model("sdof", fn_hz=2.0, zeta=0.3)
    m = sdof.compile()
    ph = SeatPhysics(sdof, m)
    run = adaptive._Stepping(m, ph.d, sdof, ph, duration=1.0, h_small=1e-4, h_large=5e-3,
                             meff=ph.effective_masses(constrained=True), stop=None, stop_after=0.0, breaks=None,
                             quiet_from=math.inf, h_quiet=None)
    assert run.n_chunk == round(0.25 / 5e-3) == 50


@pytest.mark.parametrize("h,want", [
    (5e-3, 50),     # h_L: 0.25 s / 5 ms
    (10e-3, 50),    # a quiet level 2·h_L: 0.25 s·(h/h_L) / h, the same count
    (20e-3, 50),    # 4·h_L
    (2.5e-3, 8),    # h_L/2: 0.02 s / 2.5 ms
    (1.25e-3, 16),  # h_L/4: 0.02 s / 1.25 ms
])
def test_chunk_length_at_each_level(h, want):
    """The chunk's step count from the chunk length: 0.25 s·h/h_L at any level h ≥ h_L
    (h_L = 5 ms: 50 steps each), 0.02 s below it; the step is h itself (no break near)."""
    run = _stepping(h_large=5e-3)
    assert run._chunk_steps(0.0, 100.0, h) == (want, h)


def test_chunk_length_is_bounded_by_the_time_left():
    """Near the end the chunk takes the steps left (rounded): 0.1 s left at 5 ms is 20 steps."""
    run = _stepping(h_large=5e-3)
    assert run._chunk_steps(0.0, 0.1, 5e-3) == (20, 5e-3)


def test_a_run_of_equally_spaced_breaks_is_one_chunk():
    """Breaks every 1 ms from 0.4 s (30 of them, a noisy record's), h = 4 ms: from the break
    at 0.4 s one chunk of the 29 breaks left, at their spacing; at h = 2 ms the 0.02 s chunk
    holds 20 of them; from 0.41 s the 19 left; from 0.4005 s (off the breaks' grid: 0.5 ms to
    the next, not their spacing) one short step onto 0.401 s; from 0.3 s the chunk ends on
    the first break, 25 steps of 4 ms."""
    breaks = 0.4 + 1e-3 * np.arange(30)
    cases = [(0.4, 4e-3, 29, 1e-3), (0.4, 2e-3, 20, 1e-3), (0.41, 4e-3, 19, 1e-3), (0.4005, 4e-3, 1, 0.5e-3),
             (0.3, 4e-3, 25, 4e-3)]
    for now, h, n, step in cases:
        run = _stepping(h_large=4e-3, breaks=breaks)
        got_n, got_step = run._chunk_steps(now, 10.0, h)
        assert (got_n, got_step) == (n, pytest.approx(step, rel=1e-9)), (now, h)
        assert np.min(np.abs(breaks - (now + got_n * got_step))) < 1e-12  # it ends on a break


def test_two_and_three_sample_splines_with_a_break_at_the_first_sample():
    """``Spline``: "A piece of 2 or 3 samples is a line or a parabola"; a break at the first
    sample (a half-sine deck's start, t = 0) cuts nothing.  Two samples (0, [1, 2]) and
    (0.01 s, [3, −2]) give the line y0 + (y1 − y0)·t/0.01 on the 1 ms grid; three samples of
    y = 1 + 2t + 300t² (t = 0, 0.01, 0.03 s) give that parabola."""
    t = np.array([0.0, 0.01])
    y = np.array([[1.0, 2.0], [3.0, -2.0]])
    for breaks in (None, [0.0], [0.0, 0.2]):
        grid, out = adaptive.resample(t, y, 1e-3, breaks=breaks)
        assert grid == pytest.approx(1e-3 * np.arange(11), abs=1e-15)
        assert out == pytest.approx(y[0] + (y[1] - y[0]) * grid[:, None] / 0.01, rel=1e-12, abs=1e-12)
    t3 = np.array([0.0, 0.01, 0.03])
    par = lambda s: 1 + 2 * s + 300 * s ** 2  # noqa: E731
    for breaks in (None, [0.0]):
        grid, out = adaptive.resample(t3, par(t3)[:, None], 1e-3, breaks=breaks)
        assert out[:, 0] == pytest.approx(par(grid), rel=1e-12)


def test_a_run_of_one_large_step():
    """The 2 Hz seat under a 4 g / 200 ms half-sine: h_S = 1 ms (h_max) and h_L = 200 ms/50
    = 4 ms (docs/engine.md, "The large step": the input's feature/50); a run of 4 ms is one
    large step (two samples, the deck's break at t = 0 on the first) on the grid 0 … 4 ms:
    its ends within 1e-9 m of the reference path's spring length, the samples between them on
    the line through the two (a 2-sample spline)."""
    sdof = sms_mj.load_model("sdof", fn_hz=2.0, zeta=0.3)
    deck = sms_mj.half_sine(peak_g=4, duration_ms=200)
    ada = sms_mj.simulate(sdof, deck, duration=4e-3, record_bodies=False)
    ref = sms_mj.simulate(sdof, deck, duration=4e-3, record_bodies=False, stepping="reference")
    assert ada.stepping == "adaptive" and ada.dt_large == pytest.approx(4e-3) and ada.dt == pytest.approx(1e-3)
    assert ada.t == pytest.approx(1e-3 * np.arange(5), abs=1e-15)
    assert ada.lengths[[0, -1]] == pytest.approx(ref.lengths[[0, -1]], abs=1e-9)
    line = ada.lengths[0] + (ada.lengths[-1] - ada.lengths[0]) * (ada.t / 4e-3)[:, None]
    assert ada.lengths == pytest.approx(line, abs=1e-12)


def test_a_stop_that_always_fires_ends_the_run_at_the_first_check():
    """A stop that says True at once, asked from 0.05 s (the docstring's first check,
    max(stop_after, 0.05 s)): the run ends on the first sample at or past 0.05 s, within one
    large step (≤ 8 ms) of it, even though that sample lies inside a longer chunk; the samples
    after it are dropped."""
    import sms_mj
    from sms_mj import G
    from sms_mj.engine.deck import DeckExcitation
    from sms_mj.engine.simulate import simulate

    model = sms_mj.load_model("seatA-gas", setting_pct=100)
    t = np.arange(0.0, 1.0, 1e-3)
    deck = DeckExcitation(az=np.where(t > 0.3, -G, 0.0), t=t)
    res = simulate(model, deck, duration=0.6, record_bodies=False, stop_after=0.0, stop=lambda ph, row: True)
    assert 0.05 - 1e-9 <= res.t[-1] <= 0.05 + 8e-3
