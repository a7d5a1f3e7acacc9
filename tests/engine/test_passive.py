"""The Python passive callback (sms_mj.engine.passive) against the native one: the same joint
forces at the same states, the same runs; and a short run in a fresh process loads neither
numba nor scipy and prints the numbers the compiled path gives."""
import json
import subprocess
import sys

import mujoco
import numpy as np
import pytest

import sms_mj
from sms_mj import G
from sms_mj.engine import native, passive
from sms_mj.engine.deck import DeckExcitation, HalfSine
from sms_mj.engine.simulate import simulate

# surge, heave and pitch at once, so that every term of the deck loading (the Coriolis and
# the torques included) is exercised
COMBINED = DeckExcitation(ax=HalfSine(2 * G, 0.2), az=HalfSine(4 * G, 0.1, 0.05), pitch_acc=HalfSine(1.0, 0.25, 0.1))
CASES = [
    ("sdof", {}, DeckExcitation(az=HalfSine(4 * G, 0.2))),
    ("seatA-gas", {}, COMBINED),
    ("seatA-gas", {"occupant": "boileau-rakheja"}, COMBINED),
    ("seatC", {}, COMBINED),
]


@pytest.fixture(autouse=True)
def _native_after():
    yield
    passive.MODE = "auto"
    passive.install(python=False)


@pytest.mark.parametrize("name, kw, deck", CASES, ids=[f"{c[0]}{'-occ' if c[1] else ''}" for c in CASES])
def test_same_joint_forces(name, kw, deck):
    """qfrc_passive of both callbacks at random states and times through the pulses: equal to
    1e-12 of its size (the same laws; the Jacobians formed two ways)."""
    model = sms_mj.load_model(name, **kw)
    m = model.compile(deck=deck)
    d = mujoco.MjData(m)
    rng = np.random.default_rng(7)
    checked = 0
    for time in (0.03, 0.12, 0.21, 0.4):
        d.qpos[:] = m.qpos0 + 1e-3 * rng.normal(size=m.nq)
        d.qvel[:] = 0.3 * rng.normal(size=m.nv)
        d.time = time
        out = []
        for python in (False, True):
            passive.install(python=python)
            mujoco.mj_forward(m, d)
            out.append(d.qfrc_passive.copy())
        scale = np.max(np.abs(out[0]))
        assert scale > 0
        np.testing.assert_allclose(out[1], out[0], rtol=0, atol=1e-12 * scale)
        checked += 1
    assert checked == 4


@pytest.mark.parametrize("name, deck, duration", [("sdof", DeckExcitation(az=HalfSine(4 * G, 0.2)), 0.6),
                                                   ("seatA-gas", COMBINED, 0.4)])
def test_same_runs(name, deck, duration):
    """A run with the Python callback is the run with the native one, sample for sample."""
    model = sms_mj.load_model(name)
    runs = []
    for mode in ("native", "python"):
        passive.MODE = mode
        runs.append(simulate(model, deck, duration=duration))
    a, b = runs
    assert a.t.shape == b.t.shape
    for key in ("seat_acc", "lengths", "body_pos"):
        x, y = np.asarray(getattr(a, key)), np.asarray(getattr(b, key))
        np.testing.assert_allclose(y, x, rtol=0, atol=1e-9 * np.max(np.abs(x)))
    assert native._INSTALLED is False  # the Python run took the native one out


def test_choose_rule():
    """The Python callback only where numba is not loaded and the work is small."""
    m = sms_mj.load_model("sdof").compile()
    assert not passive.choose(m, 1e3, "RK4")  # numba is loaded in this process
    passive.MODE = "python"
    assert passive.choose(m, 1e9, "RK4")
    passive.MODE = "native"
    assert not passive.choose(m, 1.0, "RK4")


COMMAND = ["simulate", "--model", "sdof", "--fn-hz", "2", "--zeta", "0.3", "--pulse", "half-sine", "--peak-g", "4",
           "--duration-ms", "200", "--json"]


def test_short_run_loads_neither_numba_nor_scipy():
    """The start-up benchmark's command in a fresh process: neither numba nor any of scipy is
    imported, and it prints what the compiled path prints here."""
    code = ("import sys, json; from sms_mj.cli import main; sys.argv = ['sms-mj'] + sys.argv[1:]; rc = main(); "
            "print(json.dumps(sorted(m for m in sys.modules if m.split('.')[0] in ('numba', 'scipy', 'matplotlib'))))")
    out = subprocess.run([sys.executable, "-c", code, *COMMAND], capture_output=True, text=True, check=True).stdout
    lines = out.strip().splitlines()
    assert json.loads(lines[-1]) == []
    fresh = json.loads(lines[-2])
    here = subprocess.run([sys.executable, "-c", "import numba, sys; from sms_mj.cli import main; "
                           "sys.argv = ['sms-mj'] + sys.argv[1:]; main()", *COMMAND],
                          capture_output=True, text=True, check=True).stdout
    compiled = json.loads(here)
    assert fresh.keys() == compiled.keys()
    for k in ("peak_seat_accel_g", "peak_seat_accel_unfiltered_g", "min_spring_length_m", "max_spring_length_m"):
        assert fresh[k] == pytest.approx(compiled[k], rel=1e-12)


def test_no_python_callback_left_behind():
    """After a short run in a process without numba, MuJoCo still compiles the caller's own
    models and the native callback still loads (the Python callback is taken out at the end)."""
    code = ("import mujoco, sms_mj, sys; from sms_mj.engine.simulate import simulate; "
            "r = simulate(sms_mj.load_model('sdof'), sms_mj.half_sine(peak_g=4, duration_ms=100), duration=0.3); "
            "assert 'numba' not in sys.modules and mujoco.get_mjcb_passive() is None; "
            "mujoco.MjModel.from_xml_string('<mujoco><worldbody><body><joint/><geom size=\".1\"/></body></worldbody></mujoco>'); "
            "from sms_mj.engine import native; native.install(); print('ok', r.t.size)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split()[0] == "ok" and int(out.stdout.split()[1]) > 100


def test_tangent_stiffness_compiled_once_numba_is_loaded():
    """With the law's module compiled (numba loaded), many lengths take the compiled loop, and
    it gives the Python loop's values."""
    from sms_mj.engine import timestep

    model = sms_mj.load_model("seatA-gas")
    el = next(e for e in model.elements if e.law == "gas_spring")
    plain = getattr(el.module.force_kernel, "py_func", el.module.force_kernel)
    assert hasattr(el.module.force_kernel, "py_func")  # compiled: the native callback is loaded here
    timestep._LOOPS.clear()
    L = np.linspace(0.25, 0.4, 3 * 10 ** 5)
    k = timestep.tangent_stiffness(el, L, np.zeros_like(L))
    assert any(key[0] is el.module.force_kernel for key in timestep._LOOPS)
    p = el.param_tuple()
    for i in (0, 12345, L.size - 1):
        e = 1e-7 * max(1.0, abs(L[i]))
        assert k[i] == abs(plain(L[i] + e, 0.0, *p) - plain(L[i] - e, 0.0, *p)) / (2 * e)
