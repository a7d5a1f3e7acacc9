"""The gas spring's elastomer bumper (eq. B.1–B.2 of :mod:`sms_mj.elements.gas_spring`) in
both solvers against its closed form, the energy and tangent it implies, its zone, its input
checks, the strut's rated pressure, and a deep bottoming with and without it.

Closed form (written here from the docstring's equation), remaining stroke L_s, bumper
contact at L_bump = b, ζ = (L_bump − L_s)/b::

    F_b = k_b b (ζ³ − ζ⁴/2)   0 < ζ < 1;   k_b (L_bump − L_s − b/2)   ζ ≥ 1;   0   L_s ≥ L_bump
    F_d = −α_b L̇ F_b
"""
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from fem_reference.elements import gas_spring as fem_gas
from sms_mj.elements import LAWS
from sms_mj.elements import gas_spring as gs
from sms_mj.elements import NUSER_TENDON

# seat A's strut (table 5.4) at the 100 % setting with 70 kg, and its library bumper
STRUT = dict(p0=829147.0, A0=0.001963, stroke=0.071, L_pr=0.233, gamma=1.4, delta=0.05, k_stop=3.6e5, delta_stop=0.05)
BUMP = dict(L_bump=0.0071, k_bump=1.0e8)
# a strut with a dead volume, so that the bumper's linear part (L_s < 0) is reachable
DEAD = dict(STRUT, L_dead=0.01, L_bump=0.02, k_bump=5.0e7)


def bumper_closed_form(ls, L_bump, k_bump):
    b = L_bump
    z = (L_bump - np.asarray(ls, dtype=float)) / b
    zc = np.clip(z, 0.0, 1.0)
    return np.where(z <= 0, 0.0, np.where(z < 1, k_bump * b * (zc ** 3 - zc ** 4 / 2), k_bump * (L_bump - ls - b / 2)))


def arr(p, n):
    """FEM parameters (n,) as the structure parser gives them: every optional key at its default."""
    full = {k: d for k, (_, d) in fem_gas.OPTIONAL.items() if isinstance(d, float)}
    full["delta_stop"] = p["delta"]
    full.update({k: v for k, v in p.items() if k != "gas_model"})
    out = {k: np.full(n, float(v)) for k, v in full.items()}
    out["gas_model"] = np.full(n, p.get("gas_model", "thesis"))
    return out


def lengths(p, lo, hi, n=401):
    return p["L_pr"] + np.linspace(lo, hi, n)


@pytest.mark.parametrize("p", [dict(STRUT, **BUMP), DEAD, dict(DEAD, gas_model="gauge")], ids=["seatA", "dead", "gauge"])
def test_bumper_force_against_closed_form_in_both_solvers(p):
    lo = -0.008 if p.get("L_dead") else 0.0005
    L = lengths(p, lo, 0.06, 1201)
    ls = L - p["L_pr"]
    ref = bumper_closed_form(ls, p["L_bump"], p["k_bump"])
    assert np.count_nonzero(ref) > 100 and (p.get("L_dead") is None or np.any(ls < 0))
    np.testing.assert_allclose(gs.bumper_force(L, **p), ref, rtol=1e-12, atol=1e-9)
    free = {k: v for k, v in p.items() if k not in ("L_bump", "k_bump")}
    scale = np.max(np.abs(gs.gas_spring_force(L, **p)))
    np.testing.assert_allclose(gs.gas_spring_force(L, **p) - gs.gas_spring_force(L, **free), ref, rtol=0, atol=1e-12 * scale)
    q, q_free = arr(p, len(L)), arr(free, len(L))
    F, _ = fem_gas.force_law(L, q)
    F0, _ = fem_gas.force_law(L, q_free)
    np.testing.assert_allclose(F - F0, ref, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(F, gs.gas_spring_force(L, **p), rtol=1e-11, atol=1e-9)


@pytest.mark.parametrize("p", [dict(STRUT, **BUMP), DEAD], ids=["seatA", "dead"])
def test_tangent_and_energy_derivative(p):
    """MuJoCo: stiffness = −dF/dL and −dU/dL = F; FEM: its tangent dF/dl and −dU/dl = F, all by
    central differences across the bumper's contact and its whole travel."""
    lo = -0.006 if p.get("L_dead") else 0.001
    L = lengths(p, lo, 0.05, 301)
    h = 1e-7
    F = gs.gas_spring_force(L, **p)
    fd = (gs.gas_spring_force(L + h, **p) - gs.gas_spring_force(L - h, **p)) / (2 * h)
    np.testing.assert_allclose(gs.gas_spring_stiffness(L, **p), -fd, rtol=2e-6, atol=1e-3 * p["k_bump"] * 1e-3)
    dU = (gs.gas_spring_energy(L + h, **p) - gs.gas_spring_energy(L - h, **p)) / (2 * h)
    np.testing.assert_allclose(-dU, F, rtol=1e-6, atol=1e-6 * np.max(np.abs(F)))
    q = arr(p, len(L))
    Ff, dFf = fem_gas.force_law(L, q)
    fd_fem = (fem_gas.force_law(L + h, q)[0] - fem_gas.force_law(L - h, q)[0]) / (2 * h)
    np.testing.assert_allclose(dFf, fd_fem, rtol=2e-6, atol=1e-3 * p["k_bump"] * 1e-3)
    X = np.stack([np.zeros_like(L), np.zeros_like(L), 0.6 * L, 0.8 * L], axis=1)  # a chord at an angle
    zero = np.zeros_like(X)

    def energy(dl):
        return fem_gas.energy(X * ((L + dl) / L)[:, None], zero, q)
    np.testing.assert_allclose(-(energy(h) - energy(-h)) / (2 * h), Ff, rtol=1e-6, atol=1e-6 * np.max(np.abs(Ff)))


def test_bumper_energy_closed_form():
    """U(with bumper) − U(without) = ∫_{L_s}^{L_bump} F_b = k_b b² (ζ⁴/4 − ζ⁵/10) inside the bumper."""
    p = dict(STRUT, **BUMP)
    L = lengths(p, 0.0006, 0.0071, 50)
    z = (p["L_bump"] - (L - p["L_pr"])) / p["L_bump"]
    ref = p["k_bump"] * p["L_bump"] ** 2 * (z ** 4 / 4 - z ** 5 / 10)
    free = dict(STRUT)
    np.testing.assert_allclose(gs.gas_spring_energy(L, **p) - gs.gas_spring_energy(L, **free), ref, rtol=1e-8,
                               atol=1e-9)
    q, q0 = arr(p, len(L)), arr(free, len(L))
    X = np.stack([np.zeros_like(L), np.zeros_like(L), L, np.zeros_like(L)], axis=1)
    np.testing.assert_allclose(fem_gas.energy(X, np.zeros_like(X), q) - fem_gas.energy(X, np.zeros_like(X), q0), ref,
                               rtol=1e-8, atol=1e-9)


def test_hunt_crossley_damping_in_both_solvers():
    """F(L, L̇) − F(L, 0) = −α L̇ F_b (MuJoCo); the FEM's damping force α l̇ F_b ∂l/∂q and its
    Jacobians against finite differences."""
    p = dict(STRUT, **BUMP, alpha_bump=0.6)
    L = lengths(p, 0.001, 0.02, 97)
    fb = bumper_closed_form(L - p["L_pr"], p["L_bump"], p["k_bump"])
    for rate in (-1.3, 0.4):
        np.testing.assert_allclose(gs.gas_spring_force(L, rate, **p) - gs.gas_spring_force(L, 0.0, **p),
                                   -p["alpha_bump"] * rate * fb, rtol=1e-9, atol=1e-6)
    rng = np.random.default_rng(3)
    n = 5
    q = arr(p, n)
    ls = np.array([0.002, 0.004, 0.0065, 0.01, 0.03])
    ang = rng.uniform(0, 2 * np.pi, n)
    ell = p["L_pr"] + ls
    X = np.stack([np.zeros(n), np.zeros(n), ell * np.cos(ang), ell * np.sin(ang)], axis=1)
    dq = rng.normal(0, 1e-4, (n, 4))
    qd = rng.normal(0, 0.8, (n, 4))
    f, Dq, Dv = fem_gas.damping(X, dq, qd, q)
    d = X[:, 2:] + dq[:, 2:] - X[:, :2] - dq[:, :2]
    l = np.linalg.norm(d, axis=1)
    e = d / l[:, None]
    g = np.concatenate([-e, e], axis=1)
    ld = np.einsum("ij,ij->i", g, qd)
    np.testing.assert_allclose(f, (p["alpha_bump"] * ld * bumper_closed_form(l - p["L_pr"], p["L_bump"],
                                                                             p["k_bump"]))[:, None] * g, rtol=1e-9, atol=1e-9)
    h = 1e-8
    for j in range(4):
        step = np.zeros((n, 4))
        step[:, j] = h
        num_q = (fem_gas.damping(X, dq + step, qd, q)[0] - fem_gas.damping(X, dq - step, qd, q)[0]) / (2 * h)
        num_v = (fem_gas.damping(X, dq, qd + step, q)[0] - fem_gas.damping(X, dq, qd - step, q)[0]) / (2 * h)
        np.testing.assert_allclose(Dq[:, :, j], num_q, rtol=1e-5, atol=1e-3)
        np.testing.assert_allclose(Dv[:, :, j], num_v, rtol=1e-5, atol=1e-3)


def test_series_coil_with_a_bumper_agrees():
    p = dict(STRUT, **BUMP, k_series=2e6, L_series=0.05)
    L = p["L_series"] + lengths(p, -0.02, 0.07, 501)
    F = gs.gas_spring_force(L, **p)
    F_fem, _ = fem_gas.force_law(L, arr(p, len(L)))
    np.testing.assert_allclose(F_fem, F, rtol=1e-9, atol=1e-6)


def test_without_a_bumper_the_law_is_bit_for_bit_the_bumper_free_one():
    """L_bump = 0 (the default): the closed forms of the gas law (thesis model, eq. 2.76) and of
    the extension stop beyond its ramp (eq. 2.85), evaluated here in the kernel's order of
    operations, are matched exactly; so are explicit zeros for the bumper's keys."""
    p = dict(STRUT)
    L = p["L_pr"] + np.array([0.0004, 0.002, 0.0071, 0.015, 0.04, 0.0674])
    F = gs.gas_spring_force(L, **p)
    ls = [x - p["L_pr"] - 0.0 for x in L]  # L_s = L_g − L_pr − L_br as the kernel forms it
    old = [p["p0"] * p["A0"] * ((p["stroke"] + 0.0) / (x + 0.0)) ** p["gamma"] - 0.0 * p["A0"] for x in ls]
    np.testing.assert_array_equal(F, old)
    lgmax = p["L_pr"] + 0.0 + p["stroke"]
    b = p["delta_stop"] * lgmax
    lg = lgmax + np.array([1.2, 2.0, 3.5]) * b
    np.testing.assert_array_equal(gs.gas_spring_force(lg, **p), [-p["k_stop"] * (x - lgmax - 0.5 * b) for x in lg])
    L = lengths(p, 0.0003, 0.08, 257)
    zeros = dict(L_bump=0.0, k_bump=0.0, alpha_bump=0.0)
    for f in (gs.gas_spring_force, gs.gas_spring_energy, gs.gas_spring_stiffness, gs.gas_zone):
        np.testing.assert_array_equal(f(L, **p), f(L, **p, **zeros))
    assert gs.max_stiffness(*gs.params_tuple(**p)) == gs.max_stiffness(*gs.params_tuple(**p, **BUMP))
    F_fem, dF_fem = fem_gas.force_law(L, arr(p, len(L)))
    F_fem0, dF_fem0 = fem_gas.force_law(L, arr(dict(p, **zeros), len(L)))
    np.testing.assert_array_equal(F_fem, F_fem0)
    np.testing.assert_array_equal(dF_fem, dF_fem0)


def test_zone_minus_two_is_the_last_tenth_or_the_bumper():
    s = STRUT["stroke"]
    ls = np.array([0.0005, 0.05 * s, 0.099 * s, 0.101 * s, 0.15 * s, 0.19 * s, 0.21 * s, 0.5 * s])
    L = STRUT["L_pr"] + ls
    np.testing.assert_array_equal(gs.gas_zone(L, **STRUT, **BUMP), [-2, -2, -2, 0, 0, 0, 0, 0])
    np.testing.assert_array_equal(gs.gas_zone(L, **STRUT), [-2, -2, -2, 0, 0, 0, 0, 0])
    deep = dict(STRUT, L_bump=0.2 * s, k_bump=1e7)
    np.testing.assert_array_equal(gs.gas_zone(L, **deep), [-2, -2, -2, -2, -2, -2, 0, 0])
    # a bumper past the last tenth adds its stiffness at 10 % to the time-step bound
    assert gs.max_stiffness(*gs.params_tuple(**deep)) > gs.max_stiffness(*gs.params_tuple(**STRUT))


def test_every_law_fits_a_tendon_user_row():
    for name, mod in LAWS.items():
        assert len(mod.PARAMS) + 1 <= NUSER_TENDON, name
    from sms_mj.models import load_model
    gas = next(e for e in load_model("seatA-gas").elements if e.law == "gas_spring")
    row = gas.userdata()
    assert len(row) == NUSER_TENDON and row[-3:] == [0.0071, 3.0e8, 0.6]


@pytest.mark.parametrize("bad, words", [
    (dict(k_bump=-1.0), "k_bump"), (dict(L_bump=0.08), "L_bump"), (dict(L_bump=-0.001), "L_bump"),
    (dict(L_bump=0.0, k_bump=1e8), "k_bump"), (dict(alpha_bump=-0.1), "alpha_bump"),
    (dict(k_series=1e6, L_series=0.05), "alpha_bump"),
])
def test_bad_bumper_parameters_in_both_solvers(bad, words):
    from sms_mj.errors import InputError
    p = dict(STRUT, **BUMP, alpha_bump=0.6)
    p.update(bad)
    with pytest.raises(InputError, match=words):
        gs.validate(*gs.params_tuple(**p))
    msg = fem_gas.check(p, "file.toml, [[element]] 1 ('gas')")
    if msg is None:  # a negative value: the parser's own kind check refuses it (below)
        assert min(v for k, v in bad.items()) < 0
    else:
        assert words in msg and "file.toml, [[element]] 1 ('gas')" in msg and "accepted" in msg


SEAT = Path(__file__).resolve().parents[2] / "sms_mj" / "seats" / "data" / "seatA-gas.toml"
DEEP = ["--setting", "50", "--occupant-kg", "90", "--pulse", "half-sine", "--peak-g", "7", "--duration-ms", "150",
        "--json"]


def seat_file(tmp_path, name, *, gas=None, seat=None):
    """The shipped seat A gas file with the gas element's and the [seat] table's keys changed
    (a value None drops the key)."""
    import tomllib

    from sms_mj.seats.toml_text import dumps
    doc = tomllib.loads(SEAT.read_text())
    for key, v in (gas or {}).items():
        el = next(e for e in doc["element"] if e["name"] == "gas")
        el.pop(key, None) if v is None else el.__setitem__(key, v)
    for key, v in (seat or {}).items():
        doc["seat"].pop(key, None) if v is None else doc["seat"].__setitem__(key, v)
    path = tmp_path / f"{name}.toml"
    path.write_text(dumps(doc))
    return path


def simulate(seat, cwd):
    return subprocess.run([sys.executable, "-m", "sms_mj", "simulate", "--seat", str(seat), *DEEP], capture_output=True,
                          text=True, cwd=cwd, timeout=600)


@pytest.mark.parametrize("gas, seat, words", [
    (dict(k_bump=-5.0), None, ["[[element]]", "'k_bump'", "≥ 0"]),
    (dict(L_bump=0.09), None, ["[[element]]", "'L_bump'", "L_bump < stroke = 0.071 m"]),
    (None, dict(rated_pressure_bar=-3.0), ["[seat]", "'rated_pressure_bar'", "> 0"]),
])
def test_bad_bumper_or_rating_in_a_file_exits_2(tmp_path, gas, seat, words):
    path = seat_file(tmp_path, "bad", gas=gas, seat=seat)
    run = tmp_path / "run"
    run.mkdir()
    r = simulate(path, run)
    assert r.returncode == 2 and "Traceback" not in r.stderr and r.stdout == ""
    for w in [str(path), *words]:
        assert w in r.stderr, (w, r.stderr)
    assert list(run.iterdir()) == []


def test_deep_bottoming_meets_the_bumper(tmp_path):
    """The deep bottoming (7 g / 150 ms at 50 % with 90 kg): with the library bumper the peak
    gas pressure is finite and under half the bumper-free law's, the pan's peaks finite (its
    10 Hz peak no higher; unfiltered, the bumper stops it harder than the gas alone), the piston
    stopped farther from the cylinder bottom; the warning names the file's rating as stated."""
    with_bump = json.loads(simulate("seatA-gas", tmp_path).stdout)
    free = json.loads(simulate(seat_file(tmp_path, "free", gas=dict(L_bump=None, k_bump=None, alpha_bump=None)),
                               tmp_path).stdout)
    p, p_free = with_bump["peak_gas_pressure_bar"], free["peak_gas_pressure_bar"]
    assert math.isfinite(p) and math.isfinite(p_free) and p < 0.5 * p_free
    assert p_free > 1000  # the bumper-free law
    assert math.isfinite(with_bump["peak_seat_accel_unfiltered_g"]) and math.isfinite(with_bump["peak_seat_accel_g"])
    assert with_bump["peak_seat_accel_g"] < free["peak_seat_accel_g"]
    assert with_bump["min_spring_length_m"] - 0.233 > 1.5 * (free["min_spring_length_m"] - 0.233)  # stopped farther up
    (w,) = with_bump["warnings"]
    assert "rated 250 bar (stated in the seat file)" in w and "bumper" in w


def test_the_rating_comes_from_the_file(tmp_path):
    """A file's own rating (and its source) decides the warning; a file without one falls back
    to the stated default, named as such."""
    from sms_mj.engine.body import RATED_PRESSURE_BAR, rated_pressure
    from sms_mj.models import load_model
    high = seat_file(tmp_path, "high", seat=dict(rated_pressure_bar=900.0, rated_pressure_source="the strut's data sheet"))
    none = seat_file(tmp_path, "none", seat=dict(rated_pressure_bar=None))
    assert rated_pressure(load_model(high)) == (900.0, "sourced: the strut's data sheet")
    assert rated_pressure(load_model("seatA-gas")) == (250.0, "stated in the seat file")
    assert rated_pressure(load_model(none)) == (RATED_PRESSURE_BAR, "a stated default: the seat file states no rating")
    out = json.loads(simulate(high, tmp_path).stdout)
    assert out["peak_gas_pressure_bar"] < 900 and not any("rated" in w for w in out.get("warnings", []))
