"""The time-step rules of ``sms_mj.engine.timestep`` against closed forms written here.

The seats are the one-degree-of-freedom ``sdof`` with ``tuning="seat"`` (k = (2π f_n)²·m_seat,
c = 2ζ√(k·m_seat): √(k/m_seat) = 2π f_n and c/m_seat = 2ζ·2π f_n exactly, eq. 4.3–4.4 of
``sms_mj.models.sdof``), the F.3 linkage (its closure q_B = −q_A) and a rig built here: a
10 kg slide straight above a world site (an element between them has m_eff = 10 kg), with
optionally a 1 kg body on an x hinge at the slide's centre (inertia 2 kg·m² about the axis,
hinge stiffness k_θ: ω_j = √(k_θ/2)).  Every number the rules use is written here as the
module docstring and ``docs/engine.md`` ("Time step", "The large step") state it, never read
from the module.  Units: s, rad/s, 1/s, kg, N/m.
"""
import math
import re

import mujoco
import numpy as np
import pytest

import sms_mj
from sms_mj.engine import timestep
from sms_mj.engine.physics import SeatPhysics
from sms_mj.engine.rest import _cached_static
from sms_mj.errors import InputError
from sms_mj.models.base import HINGE, SLIDE, Element, SeatModel, inertial

W5 = 2 * math.pi * 5.0  # rad/s: √(k/m_seat) of the sdof seat at f_n = 5 Hz, tuning="seat"
RIG_MASS = 10.0  # kg: the rig's slide mass


def _sdof(fn_hz=5.0, zeta=0.1):
    model = sms_mj.load_model("sdof", fn_hz=fn_hz, zeta=zeta, tuning="seat")
    return model, SeatPhysics(model, model.compile())


def _rig(elements, *, hinge_k=None, limit=False):
    """The rig: slide "z" (10 kg) carrying site "b" 0.45 m straight above the world site "a";
    a world site "a2" 1 m beside "a" (an element a–a2 moves nothing: m_eff = inf); with
    ``hinge_k`` a child body (1 kg at the hinge axis, inertia 2 kg·m²) on hinge "rx" of that
    stiffness (N·m/rad); with ``limit`` the slide has a joint limit active at rest."""

    def build(spec, _):
        b = spec.worldbody.add_body(name="m", pos=[0, 0, 0.45])
        j = b.add_joint(name="z", type=SLIDE, axis=[0, 0, 1])
        if limit:  # ±0.1 m with a 1 m margin: both limit rows are active at q = 0
            j.limited = mujoco.mjtLimited.mjLIMITED_TRUE
            j.range = [-0.1, 0.1]
            j.margin = 1.0
        inertial(b, RIG_MASS)
        b.add_site(name="b")
        spec.worldbody.add_site(name="a")
        spec.worldbody.add_site(name="a2", pos=[1, 0, 0])
        if hinge_k is not None:
            r = b.add_body(name="r", pos=[0, 0, 0])
            r.add_joint(name="rx", type=HINGE, axis=[1, 0, 0], stiffness=hinge_k)
            inertial(r, 1.0, inertia=[2.0, 2.0, 2.0])

    model = SeatModel("rig", {}, build, list(elements), "b")
    return model, SeatPhysics(model, model.compile())


def _legacy(factor, name="leg"):
    """A legacy bottoming element a–b: k0 = 2e4 N/m, L0 = 0.5, L_min = 0.3, L_max = 0.6 m."""
    return Element(name, "legacy_bottoming", dict(k0=2e4, L0=0.5, L_min=0.3, L_max=0.6, factor=factor), "a", "b")


def _jump_bound(k0, L0, L_min, L_max, factor, me):
    """The jump rule by hand: the legacy law's force jumps by (f − 1)·k0·(L_max − L0) at L_max
    and (f − 1)·k0·(L0 − L_min) at L_min (its definition F = −k_eff (L − L0), k_eff = f·k0
    outside [L_min, L_max]); the larger ΔF at its distance ℓ from L0 bounds the step by
    √(2·1e-6·ℓ·m_eff/ΔF) and 2·1e-4·ℓ·√(k0·m_eff)/ΔF (module docstring, docs/engine.md
    "Force jumps": ε = 1e-6, ε_v = 1e-4)."""
    up, down = (factor - 1) * k0 * (L_max - L0), (factor - 1) * k0 * (L0 - L_min)
    dF, ell = (up, L_max - L0) if up >= down else (down, L0 - L_min)
    return math.sqrt(2 * 1e-6 * ell * me / dF), 2 * 1e-4 * ell * math.sqrt(k0 * me) / dF


# --- stiffest -------------------------------------------------------------------------------


def test_stiffest_is_the_spring_frequency_of_a_lightly_damped_seat():
    """ω_max = √(k/m_eff) = 2π·5 rad/s on the 5 Hz sdof seat (ζ = 0.1: its damper's rate
    c/m = 2ζω = 0.2ω is lower), named "spring"; m_eff = m_seat = 140 kg (the slide's mass,
    sdof DEFAULTS)."""
    model, ph = _sdof()
    meff = ph.effective_masses()
    assert meff == pytest.approx([140.0, 140.0], rel=1e-12)
    w, name, why = timestep.stiffest(model, meff)
    assert w == pytest.approx(W5, rel=1e-12) and name == "spring" and "140" in why


def test_stiffest_picks_the_damper_of_an_overdamped_seat():
    """ζ = 3: the damper's rate c/m_eff = 2ζ·2π f_n = 6·2π·5 = 188.5 1/s is above the
    spring's √(k/m_eff) = 31.4 rad/s, so it is the stiffest element."""
    model, ph = _sdof(zeta=3.0)
    w, name, _ = timestep.stiffest(model, ph.effective_masses())
    assert w == pytest.approx(6 * W5, rel=1e-12) and name == "damper"


def test_stiffest_skips_elements_without_a_finite_mass():
    """An element with m_eff = inf (or nan) is skipped: with the spring's mass inf the 5 Hz
    seat's stiffest is its damper, c/140 = 2·0.1·2π·5 1/s; with both skipped (0, None, "")."""
    model, _ = _sdof()
    w, name, _ = timestep.stiffest(model, np.array([np.inf, 140.0]))
    assert w == pytest.approx(0.2 * W5, rel=1e-12) and name == "damper"
    w, name, _ = timestep.stiffest(model, np.array([np.nan, 140.0]))
    assert w == pytest.approx(0.2 * W5, rel=1e-12) and name == "damper"
    assert timestep.stiffest(model, np.array([np.inf, np.inf])) == (0.0, None, "")


# --- jump_step ------------------------------------------------------------------------------


def test_jump_step_velocity_rule_after_an_element_without_jumps():
    """factor 2 on the rig (m_eff = 10 kg): ΔF = 1·2e4·0.2 = 4000 N at ℓ = 0.2 m (L0 − L_min);
    the velocity rule binds: 2·1e-4·0.2·√(2e4·10)/4000 = 4.47e-6 s (the position rule gives
    3.16e-5 s).  The damper listed first has no force jump and does not end the scan."""
    model, ph = _rig([Element("dmp", "damper", dict(c=50.0), "a", "b"), _legacy(2.0)])
    meff = ph.effective_masses()
    assert meff == pytest.approx([RIG_MASS, RIG_MASS], rel=1e-12)
    pos, vel = _jump_bound(2e4, 0.5, 0.3, 0.6, 2.0, RIG_MASS)
    assert vel < pos and vel == pytest.approx(2e-4 * 0.2 * math.sqrt(2e5) / 4000, rel=1e-12)
    assert timestep.jump_step(model, meff) == pytest.approx(vel, rel=1e-12)


def test_jump_step_position_rule_of_a_small_jump():
    """factor 1.005: ΔF = 0.005·2e4·0.2 = 20 N; the position rule binds:
    √(2·1e-6·0.2·10/20) = 4.47e-4 s (the velocity rule gives 8.94e-4 s)."""
    model, ph = _rig([Element("dmp", "damper", dict(c=50.0), "a", "b"), _legacy(1.005)])
    pos, vel = _jump_bound(2e4, 0.5, 0.3, 0.6, 1.005, RIG_MASS)
    assert pos < vel and pos == pytest.approx(math.sqrt(2e-6 * 0.2 * 10 / 20), rel=1e-9)
    assert timestep.jump_step(model, ph.effective_masses()) == pytest.approx(pos, rel=1e-12)


def test_jump_step_of_a_jump_below_one_newton():
    """factor 1 + 1e-6: ΔF = 4e-3 N, still a jump: √(2·1e-6·0.2·10/4e-3) = 31.6 ms."""
    f = 1.0 + 1e-6
    model, _ = _rig([_legacy(f)])
    pos, vel = _jump_bound(2e4, 0.5, 0.3, 0.6, f, RIG_MASS)
    assert timestep.jump_step(model, np.array([RIG_MASS])) == pytest.approx(min(pos, vel), rel=1e-12)
    assert min(pos, vel) == pytest.approx(math.sqrt(1e-3), rel=1e-5)


def test_jump_step_is_infinite_without_a_jump():
    """factor 1 (the law is linear: no jump), a law without jumps, or a jumping element of
    non-finite mass: no bound (inf)."""
    model, _ = _rig([_legacy(1.0)])
    assert timestep.jump_step(model, np.array([RIG_MASS])) == math.inf
    sdof, ph = _sdof()
    assert timestep.jump_step(sdof, ph.effective_masses()) == math.inf
    model, _ = _rig([Element("dmp", "damper", dict(c=50.0), "a", "b"), _legacy(2.0)])
    assert timestep.jump_step(model, np.array([RIG_MASS, np.inf])) == math.inf
    assert timestep.jump_step(model, np.array([RIG_MASS, np.nan])) == math.inf


def test_jump_step_of_the_f3_linkage():
    """linkage-f3 (F.4: k = 1500 N/m, L0 = 275, L_min = 1, L_max = 281 m, factor 2): ΔF =
    1500·274 = 4.11e5 N at ℓ = 274 m (the L_min side), on the spring's m_eff; choose's
    automatic step is this bound (0.3/ω_max and h_max = 1 ms are larger)."""
    model = sms_mj.load_model("linkage-f3")
    ph = SeatPhysics(model, model.compile())
    meff = ph.effective_masses()
    pos, vel = _jump_bound(1500.0, 275.0, 1.0, 281.0, 2.0, float(meff[0]))
    assert timestep.jump_step(model, meff) == pytest.approx(min(pos, vel), rel=1e-12)
    h, w, name = timestep.choose(model, ph)
    assert h == pytest.approx(min(pos, vel), rel=1e-12) and 0.3 / w > h and name == "spring"


# --- choose ---------------------------------------------------------------------------------


@pytest.mark.parametrize("integrator,bound", [("RK4", 2.5), ("euler", 1.8), ("EULER", 1.8), ("implicitfast", 1.8),
                                              ("implicit", 1.8)])
def test_choose_refuses_a_step_above_the_stability_bound(integrator, bound):
    """h·ω_max bounds (module docstring, ``STABLE``: RK4 2.5, Euler and the implicit ones
    1.8): on the 5 Hz seat (ω_max = 2π·5) a dt at 0.96 of the bound is kept as given, one at
    1.04 of it is refused."""
    model, ph = _sdof()
    ok = 0.96 * bound / W5
    assert timestep.choose(model, ph, dt=ok, integrator=integrator) == (ok, pytest.approx(W5, rel=1e-12), "spring")
    with pytest.raises(InputError, match="unstable"):
        timestep.choose(model, ph, dt=1.04 * bound / W5, integrator=integrator)


def test_choose_keeps_a_step_exactly_at_the_bound():
    """Only a step *above* the bound is refused (module docstring): h·ω_max == 2.5 exactly
    is kept."""
    model, ph = _sdof()
    w = timestep.choose(model, ph)[1]
    assert w == pytest.approx(W5, rel=1e-12)
    dt = 2.5 / w
    for _ in range(64):  # the float next to 2.5/w whose product with w rounds to 2.5 exactly
        if w * dt == 2.5:
            break
        dt = math.nextafter(dt, 0.0 if w * dt > 2.5 else 1.0)
    assert w * dt == 2.5
    assert timestep.choose(model, ph, dt=dt)[0] == dt


@pytest.mark.parametrize("fn,want", [(5.0, "0.0795"), (50.0, "0.00795"), (0.1, "3.97")])
def test_choose_suggests_a_stable_step(fn, want):
    """The refusal names a step that works: 2.5/ω rounded *down* to three significant digits
    (by hand: 2.5/(2π·5) = 0.0795774… → 0.0795; 2.5/(2π·50) = 0.00795774… → 0.00795;
    2.5/(2π·0.1) = 3.97887… → 3.97), itself accepted, and the accurate step min(h_max = 1 ms,
    0.3/ω) (1 ms for these seats but 0.3/(2π·50) = 0.955 ms at 50 Hz)."""
    model, ph = _sdof(fn_hz=fn)
    w = 2 * math.pi * fn
    with pytest.raises(InputError) as err:
        timestep.choose(model, ph, dt=3.0 / w)
    msg = str(err.value)
    got = re.search(r"use dt <= (\S+) s", msg).group(1)
    assert got == want and float(got) <= 2.5 / w
    assert timestep.choose(model, ph, dt=float(got))[0] == float(got)
    assert f"(accurate: {min(1e-3, 0.3 / w):.3g} s)" in msg
    assert f"h·ω_max = {3.0:.3g} > 2.5" in msg


@pytest.mark.parametrize("dt", [0.0, -1e-3, math.inf, math.nan])
def test_choose_refuses_a_step_out_of_range(dt):
    """dt must be finite and > 0 s."""
    model, ph = _sdof()
    with pytest.raises(InputError, match="out of range"):
        timestep.choose(model, ph, dt=dt)


def test_choose_automatic_step():
    """h_S = min(h_max, 0.3/ω_max, shortest/200, the jump bound) (module docstring,
    docs/engine.md "Time step"; h_max defaults to 1 ms in choose's signature): on the 5 Hz
    seat 0.3/(2π·5) = 9.55 ms with h_max = 1 s, 1 ms by default, 0.5/200 = 2.5 ms for a
    0.5 s feature; on a 0.1 Hz seat 0.3/(2π·0.1) = 0.477 s with h_max = 10 s."""
    model, ph = _sdof()
    assert timestep.choose(model, ph, h_max=1.0) == (pytest.approx(0.3 / W5, rel=1e-12),
                                                     pytest.approx(W5, rel=1e-12), "spring")
    assert timestep.choose(model, ph)[0] == 1e-3
    assert timestep.choose(model, ph, h_max=1.0, shortest=0.5)[0] == pytest.approx(0.5 / 200, rel=1e-12)
    assert timestep.choose(model, ph, h_max=1.0, shortest=0.1)[0] == pytest.approx(0.1 / 200, rel=1e-12)
    soft, ph_soft = _sdof(fn_hz=0.1)
    assert timestep.choose(soft, ph_soft, h_max=10.0)[0] == pytest.approx(0.3 / (2 * math.pi * 0.1), rel=1e-12)


def test_choose_with_nothing_stiff():
    """A rig whose only element moves no mass (m_eff = inf) has ω_max = 0: the step is h_max
    and any dt > 0 is kept."""
    model, ph = _rig([Element("fix", "linear_spring", dict(k=1e3, L0=1.0), "a", "a2")])
    assert ph.effective_masses()[0] == math.inf
    assert timestep.choose(model, ph, h_max=2e-3) == (2e-3, 0.0, None)
    assert timestep.choose(model, ph, dt=5.0) == (5.0, 0.0, None)


def test_choose_takes_the_hinges_where_they_are_stiffer():
    """The rig's spring k = 1100 N/m on 11 kg (slide + child): ω = 10 rad/s.  Hinge
    k_θ = 2e4 N·m/rad on 2 kg·m²: ω_j = 100 rad/s decides (named "rx", its refusal says
    so); k_θ = 0.5: ω_j = 0.5 rad/s and the spring decides."""
    spring = Element("s", "linear_spring", dict(k=1100.0, L0=0.5), "a", "b")
    model, ph = _rig([spring], hinge_k=2e4)
    assert ph.effective_masses() == pytest.approx([11.0], rel=1e-12)
    h, w, name = timestep.choose(model, ph, h_max=1.0)
    assert (w, name) == (pytest.approx(100.0, rel=1e-9), "rx") and h == pytest.approx(0.3 / 100.0, rel=1e-9)
    with pytest.raises(InputError, match="hinge stiffnesses"):
        timestep.choose(model, ph, dt=2.6 / 100.0)
    model, ph = _rig([spring], hinge_k=0.5)
    h, w, name = timestep.choose(model, ph, h_max=1.0)
    assert (w, name) == (pytest.approx(10.0, rel=1e-12), "s") and h == pytest.approx(0.03, rel=1e-12)


# --- joint_stiffest, equality_null_space ----------------------------------------------------


def test_joint_stiffest_of_a_hinge():
    """√(k_θ/I) of the rig's hinge (decoupled from the slide: the child's mass is on the
    hinge axis): k_θ = 0.5, I = 2 → 0.5 rad/s; k_θ = 2e4 → 100 rad/s; the slide's zero
    stiffness adds nothing; no stiff joint (the sdof seat, a hinge of zero stiffness):
    (0, None)."""
    for k, want in ((0.5, 0.5), (2e4, 100.0)):
        _, ph = _rig([_legacy(2.0)], hinge_k=k)
        w, name = timestep.joint_stiffest(ph.m, ph.d)
        assert w == pytest.approx(want, rel=1e-9) and name == "rx"
    _, ph = _rig([_legacy(2.0)], hinge_k=0.0)
    assert timestep.joint_stiffest(ph.m, ph.d) == (0.0, None)
    _, ph = _sdof()
    assert timestep.joint_stiffest(ph.m, ph.d) == (0.0, None)


def test_equality_null_space_of_the_f3_closure():
    """linkage-f3's closure q_B = −q_A (its module docstring) allows one motion,
    (1, −1)/√2 in (θ, hinge_B), orthonormal and along which the equality rows vanish; from a
    fresh MjData (no forward yet) as from a forwarded one."""
    model = sms_mj.load_model("linkage-f3")
    m = model.compile()
    for d in (mujoco.MjData(m), SeatPhysics(model, m).d):
        N = timestep.equality_null_space(m, d)
        assert N.shape == (2, 1)
        assert np.abs(N[:, 0]) == pytest.approx([1 / math.sqrt(2)] * 2, rel=1e-12) and N[0, 0] * N[1, 0] < 0
        assert N.T @ N == pytest.approx(np.eye(1), abs=1e-12)


def test_equality_null_space_ignores_other_constraints():
    """The rig's slide at an active joint limit has no closure: every motion is allowed (the
    identity), and the sdof seat's (no constraint at all) too."""
    _, ph = _rig([_legacy(2.0)], limit=True)
    mujoco.mj_forward(ph.m, ph.d)
    assert ph.d.nefc == 2 and np.all(ph.d.efc_type[:2] == mujoco.mjtConstraint.mjCNSTR_LIMIT_JOINT)
    assert timestep.equality_null_space(ph.m, ph.d).tolist() == [[1.0]]
    _, ph = _sdof()
    assert timestep.equality_null_space(ph.m, ph.d).tolist() == [[1.0]]


def _tied(build_eqs, *, jacobian=mujoco.mjtJacobian.mjJAC_DENSE, separate=False):
    """The slide "z" (10 kg) and a hinge "rx" (on a 1 kg body carried by the slide, or
    ``separate``: on its own body in the world), no joint stiffness; ``build_eqs(spec)`` adds
    the closures (MuJoCo joint equalities: name1 = a0 + a1·name2)."""

    def build(spec, _):
        b = spec.worldbody.add_body(name="m", pos=[0, 0, 0.45])
        b.add_joint(name="z", type=SLIDE, axis=[0, 0, 1])
        inertial(b, RIG_MASS)
        b.add_site(name="b")
        spec.worldbody.add_site(name="a")
        r = (spec.worldbody if separate else b).add_body(name="r", pos=[1, 0, 0] if separate else [0, 0, 0])
        r.add_joint(name="rx", type=HINGE, axis=[1, 0, 0])
        inertial(r, 1.0, inertia=[2.0, 2.0, 2.0])
        build_eqs(spec)
        spec.option.jacobian = jacobian

    model = SeatModel("tied", {}, build, [Element("s", "linear_spring", dict(k=1e3, L0=0.5), "a", "b")], "b")
    return model, SeatPhysics(model, model.compile())


def _joint_eq(spec, name, j1, j2, a1):
    e = spec.add_equality(name=name, type=mujoco.mjtEq.mjEQ_JOINT, name1=j1, name2=j2,
                          objtype=mujoco.mjtObj.mjOBJ_JOINT)
    e.data[0:5] = [0.0, a1, 0.0, 0.0, 0.0]


def test_equality_null_space_counts_a_repeated_closure_once():
    """The tie rx = 0.3·z stated twice (rx = 0.3·z and z = rx/0.3: two equality rows, parallel
    to rounding) allows one motion, (1, 0.3)/√1.09 in (z, rx)."""
    def eqs(spec):
        _joint_eq(spec, "tie", "rx", "z", 0.3)
        _joint_eq(spec, "tie_again", "z", "rx", 1 / 0.3)

    _, ph = _tied(eqs)
    N = timestep.equality_null_space(ph.m, ph.d)
    assert ph.d.nefc == 2 and N.shape == (2, 1)
    assert N[:, 0] * np.sign(N[0, 0]) == pytest.approx(np.array([1.0, 0.3]) / math.sqrt(1.09), rel=1e-12)


@pytest.mark.parametrize("jacobian", [mujoco.mjtJacobian.mjJAC_DENSE, mujoco.mjtJacobian.mjJAC_SPARSE])
def test_equality_null_space_with_a_dense_or_sparse_jacobian(jacobian):
    """A hinge on its own body locked by a closure (rx = 0) leaves the slide free: N = ±(1, 0)
    in (z, rx), with MuJoCo's dense and its sparse constraint Jacobian (there one nonzero)."""
    _, ph = _tied(lambda spec: _joint_eq(spec, "lock", "rx", "", 0.0), jacobian=jacobian, separate=True)
    N = timestep.equality_null_space(ph.m, ph.d)
    assert ph.d.nefc == 1 and N.shape == (2, 1)
    assert ph.d.efc_J.size == (2 if jacobian == mujoco.mjtJacobian.mjJAC_DENSE else 1)  # the premise: the storage
    assert np.abs(N[:, 0]).tolist() == [1.0, 0.0]


# --- rates, large_step, quiet_step ----------------------------------------------------------


def test_rates_of_the_sdof_seat():
    """(λ_d, ω_j, ω_rest, ω_lin) = (c/m, 0, √(k/m), 0) on the constrained mass 140 kg: ζ = 3
    gives λ_d = 6·2π·5 (the system's fastest root, ω(ζ + √(ζ² − 1)) = 5.83 ω, is slower);
    ζ = 0 has no damper (λ_d = 0); a spring of mass inf or nan is left out of ω_rest (0 with no
    other spring), a damper of mass inf out of the dampers' own rates (λ_d is then the
    system's root).  ω_rest is the law's central difference (rel 1e-8); the sdof has no
    occupant links (ω_lin = 0)."""
    model, ph = _sdof(zeta=3.0)
    meff = ph.effective_masses(constrained=True)
    assert meff == pytest.approx([140.0, 140.0], rel=1e-12)
    lam, wj, wr, wl = timestep.rates(model, ph, meff)
    assert lam == pytest.approx(6 * W5, rel=1e-12) and wj == 0.0 and wr == pytest.approx(W5, rel=1e-8) and wl == 0.0
    for bad in (np.inf, np.nan):
        lam, wj, wr, _ = timestep.rates(model, ph, np.array([bad, 140.0]))
        assert lam == pytest.approx(6 * W5, rel=1e-12) and wr == 0.0
    lam, wj, wr, _ = timestep.rates(model, ph, np.array([140.0, np.inf]))
    # the damper's own rate left out: the system's fastest root remains
    assert lam == pytest.approx(W5 * (3.0 + np.sqrt(8.0)), rel=1e-6) and wr == pytest.approx(W5, rel=1e-8)
    model, ph = _sdof(zeta=0.0)
    assert [e.law for e in model.elements] == ["linear_spring"]
    lam, wj, wr, _ = timestep.rates(model, ph, ph.effective_masses(constrained=True))
    assert lam == 0.0 and wr == pytest.approx(W5, rel=1e-8)


def test_overdamped_rate_closed_form():
    """The linearised system's fastest decay on an overdamped one-degree-of-freedom seat:
    ω(ζ + √(ζ² − 1)) (the larger root of s² + 2ζωs + ω² = 0), ζ = 3 and 1.5; an underdamped
    seat has no real root (0); the state is left as it was."""
    for zeta in (3.0, 1.5):
        model, ph = _sdof(zeta=zeta)
        q, v = ph.d.qpos.copy(), ph.d.qvel.copy()
        got = timestep.overdamped_rate(ph.m, ph.d)
        assert got == pytest.approx(W5 * (zeta + np.sqrt(zeta ** 2 - 1)), rel=1e-6)
        assert np.array_equal(ph.d.qpos, q) and np.array_equal(ph.d.qvel, v)
    model, ph = _sdof(zeta=0.3)
    assert timestep.overdamped_rate(ph.m, ph.d) == 0.0


def test_occupant_rates():
    """On seat A gas with the published occupant: two dampers on the light lower torso decay
    faster than either damper's c/m_c, and that rate bounds the large step (h_L·λ_d =
    DAMP_ACCURATE); the occupant's linear links are ω_lin, out of ω_rest."""
    model = sms_mj.load_model("seatA-gas", occupant="boileau-rakheja")
    ph = SeatPhysics(model, model.compile())
    ph.d.qpos[:] = _cached_static(model)
    meff = ph.effective_masses(constrained=True)
    own = max(el.params["c"] / me for el, me in zip(model.elements, meff) if not el.is_spring and np.isfinite(me))
    lam, _, wr, wl = timestep.rates(model, ph, meff)
    assert lam > 1.3 * own
    assert set(model.occupant["links"]) == {"occupant_neck", "occupant_thoracic", "occupant_lumbar"}
    k, me = next((el.max_stiffness(), m) for el, m in zip(model.elements, meff) if el.name == "occupant_neck")
    assert wl == pytest.approx(np.sqrt(k / me), rel=1e-12) and wl > wr
    h = timestep.large_step(model, ph, meff, h_small=1e-5)
    assert h == pytest.approx(timestep.DAMP_ACCURATE / lam, rel=1e-12)


def test_rates_of_a_stiff_hinge():
    """ω_j of the rig's hinge: √(0.5/2) = 0.5 rad/s."""
    model, ph = _rig([_legacy(2.0)], hinge_k=0.5)
    assert timestep.rates(model, ph, ph.effective_masses(constrained=True))[1] == pytest.approx(0.5, rel=1e-9)


def test_large_step_of_the_sdof_seat():
    """h_L = min(8 ms, 2.0/λ_d, 0.3/ω_j, 0.3/(1.4·ω_rest), feature/50) (module docstring,
    docs/engine.md "The large step"): on the 5 Hz seat (λ_d = 0.2·2π·5: 2/λ_d = 0.32 s)
    the rest state's spring decides, 0.3/(1.4·2π·5) = 6.82 ms, from its own rates; with
    rates_ given, those (all zero: 8 ms)."""
    model, ph = _sdof()
    meff = ph.effective_masses(constrained=True)
    assert timestep.large_step(model, ph, meff, h_small=1e-4) == pytest.approx(0.3 / (1.4 * W5), rel=1e-8)
    assert timestep.large_step(model, ph, meff, h_small=1e-4, rates_=(0.0, 0.0, 0.0)) == 8e-3


@pytest.mark.parametrize("rates,want", [
    ((500.0, 0.0, 0.0), 2.0 / 500.0),   # the damper rate: 4 ms
    ((0.0, 150.0, 0.0), 0.3 / 150.0),   # the hinges: 2 ms
    ((0.0, 0.0, 50.0), 0.3 / (1.4 * 50.0)),  # the rest state's springs: 4.29 ms
    ((100.0, 20.0, 4.0), 8e-3),  # every bound above 8 ms (20 ms, 15 ms, 53.6 ms)
    ((500.0, 150.0, 50.0), 0.3 / 150.0),  # the smallest of them
])
def test_large_step_bounds(rates, want):
    """Each bound of h_L by hand, at the default h_max = LARGE_MAX = 8 ms (module docstring)."""
    model, ph = _sdof()
    got = timestep.large_step(model, ph, np.array([140.0, 140.0]), h_small=1e-5, rates_=rates)
    assert got == pytest.approx(want, rel=1e-12)


@pytest.mark.parametrize("rates,want", [
    ((0.0, 0.0, 0.0), 3.0),
    ((1.0, 0.0, 0.0), 2.0),  # 2.0/1: λ_d·h_max = 3 > 2
    ((0.0, 0.2, 0.0), 1.5),  # 0.3/0.2: ω_j·h_max = 0.6 > 0.3
    ((0.0, 0.0, 0.1), 0.3 / 0.14),  # 1.4·0.1·3 = 0.42 > 0.3
    ((0.5, 0.05, 0.05), 3.0),  # each below its bound at h_max: 2/0.5 = 4, 0.3/0.05 = 6, 0.3/0.07 = 4.3 s
])
def test_large_step_bounds_at_a_long_h_max(rates, want):
    """The bounds at h_max = 3 s (above each constant): a rate is only a bound where it is
    below h_max, and a zero rate is no bound (no division by it)."""
    model, ph = _sdof()
    got = timestep.large_step(model, ph, np.array([140.0, 140.0]), h_small=1e-3, h_max=3.0, rates_=rates)
    assert got == pytest.approx(want, rel=1e-12)


def test_large_step_feature_and_gain():
    """The input's feature gives feature/50 (0.1 s → 2 ms); h_L is taken only where it is
    above 1.5·h_S (module docstring: LARGE_GAIN = 1.5): 2 ms against h_S = 1 ms is kept, against
    h_S = 1.6 ms (ratio 1.25) or 2 ms (ratio 1) it is None, and exactly at 1.5·h_S too."""
    model, ph = _sdof()
    meff = np.array([140.0, 140.0])
    zero = (0.0, 0.0, 0.0)
    assert timestep.large_step(model, ph, meff, h_small=1e-3, shortest=0.1, rates_=zero) == pytest.approx(2e-3,
                                                                                                         rel=1e-12)
    assert timestep.large_step(model, ph, meff, h_small=1.6e-3, shortest=0.1, rates_=zero) is None
    assert timestep.large_step(model, ph, meff, h_small=2e-3, shortest=0.1, rates_=zero) is None
    h_small = 4e-3
    assert 1.5 * h_small == 6e-3  # the premise: an exact tie
    assert timestep.large_step(model, ph, meff, h_small=h_small, h_max=6e-3, rates_=zero) is None
    assert timestep.large_step(model, ph, meff, h_small=h_small / 1.25, h_max=6e-3, rates_=zero) == 6e-3


@pytest.mark.parametrize("h_large,rates,want", [
    (4e-3, (0.0, 0.0, 0.0), 16e-3),  # QUIET_MAX = 16 ms = 4 ms·2²
    (3e-3, (0.0, 0.0, 0.0), 12e-3),  # 16/3 = 5.3: 3 ms·2²
    (4e-3, (0.0, 0.0, 0.3 / (1.4 * 11e-3)), 8e-3),  # a bound of 11 ms: 4 ms·2¹
    (8e-3, (0.0, 0.0, 0.3 / (1.4 * 11e-3)), 8e-3),  # 11 ms: 8 ms·2⁰
    (4e-3, (0.0, 0.0, 0.3 / (1.4 * 2e-3)), 4e-3),  # a bound below h_L: h_L itself
    (5e-3, (2.0 / 10e-3, 0.0, 0.0), 10e-3),  # 2.0/λ_d = 10 ms = 5 ms·2 exactly
])
def test_quiet_step_by_hand(h_large, rates, want):
    """h_Q = h_L·2^j, the largest not above min(16 ms, 2.0/λ_d, 0.3/ω_j, 0.3/(1.4·ω_rest)),
    and at least h_L (module docstring, quiet_step)."""
    model, ph = _sdof()
    got = timestep.quiet_step(model, ph, np.array([140.0, 140.0]), h_large=h_large, rates_=rates)
    assert got == pytest.approx(want, rel=1e-12)


def test_quiet_step_of_the_sdof_seat_from_its_own_rates():
    """Without rates_ the seat's own: 0.3/(1.4·2π·5) = 6.82 ms → 4 ms·2⁰ (and 16 ms where the
    rates given are all zero)."""
    model, ph = _sdof()
    meff = ph.effective_masses(constrained=True)
    assert timestep.quiet_step(model, ph, meff, h_large=4e-3) == pytest.approx(4e-3, rel=1e-12)
    assert timestep.quiet_step(model, ph, meff, h_large=3e-3) == pytest.approx(6e-3, rel=1e-12)
    assert timestep.quiet_step(model, ph, meff, h_large=4e-3, rates_=(0.0, 0.0, 0.0)) == pytest.approx(16e-3,
                                                                                                      rel=1e-12)


@pytest.mark.parametrize("fn", [23.40513868998461, 6.22671921329794])
def test_the_suggested_step_is_accepted_where_two_and_a_half_over_omega_is_a_short_decimal(fn):
    """At these frequencies 2.5/ω is, to a float step, a three-digit decimal (0.017 s and
    0.0639 s), and ω times that decimal rounds to 2.5000000000000004, above the bound: the
    refusal must then suggest the next lower three-digit step, which is accepted."""
    model, ph = _sdof(fn_hz=fn)
    w = 2 * math.pi * fn
    with pytest.raises(InputError) as err:
        timestep.choose(model, ph, dt=4.0 / w)
    got = float(re.search(r"use dt <= (\S+) s", str(err.value)).group(1))
    assert got <= 2.5 / w and got >= 0.99 * 2.5 / w
    assert timestep.choose(model, ph, dt=got)[0] == got
