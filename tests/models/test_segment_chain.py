"""Leaf springs as rigid-segment chains (rigid finite element method) against eq. C.17.

Two parallel leaves clamped at the deck and to a rigid frame at the tips (seat B's layout),
a small load (linear regime) at the frame.  Eq. C.17 with M_P = 0:
v = P L³ (16 I + A h²) / (24 E I (A h² + 4 I)).  The MuJoCo chain is axially rigid, so its
limit is A → ∞: v = P L³ / (24 E I); the FEM's beams keep EA and match the full formula.
The chain's error must fall at second order in the element length."""
import math

import mujoco
import numpy as np
import pytest
from fem_reference import assembly, structure
from fem_reference.static import model_with_loads, solve

from sms_mj.models.from_structure import seat_from_structure
from sms_mj.seats import leaf
from sms_mj.engine.simulate import static_equilibrium

G_SMALL = 0.981  # m/s²: about 7 mm of deflection on 0.6 m leaves, linear to ~1e-4


def _doc(n, corrected=False):
    # uncorrected: the bare chain (hinges EI/ℓ, axially rigid); corrected: hinges (1 − 1/n²) EI/ℓ
    # and the loop's axial slide EA/(2L)
    doc = leaf.document("seatB", n=n, corrected=corrected, axial=corrected)
    doc["gravity"] = G_SMALL
    for e in doc["element"]:
        if e["name"].startswith("leaf"):
            e["rho"] *= 1e-2  # self-weight 3e-4 of the load: C.17 carries tip loads only
    return structure.parse(doc, f"seat B chain n={n}")


def _tip_load():
    return G_SMALL * (leaf.SEAT + leaf.OCCUPANT + 2 * leaf.TIP)


def _deflection(k):
    """Closed-form deflection (m) of the seat under the tip load on leaves of vertical
    stiffness k (N/m), with the seat file's stop element (a weak linear core k0 about L0 on
    the vertical line D–S, length d0 − v): k v = P − k0 (L0 − d0 + v)."""
    doc = leaf.document("seatB")
    stop = next(e for e in doc["element"] if e["name"] == "stops")
    y = {nd["name"]: nd["y"] for nd in doc["node"]}
    d0 = y["S"] - y["D"]
    return (_tip_load() - stop["k0"] * (stop["L0"] - d0)) / (k + stop["k0"])


def _mujoco_deflection(n, corrected=False):
    st = _doc(n, corrected)
    model = seat_from_structure(st, seat_node="S")
    q = static_equilibrium(model)
    m = model.compile()
    d = mujoco.MjData(m)
    d.qpos[:] = q
    mujoco.mj_forward(m, d)
    return 0.5 * leaf.SPACING - d.site_xpos[m.site("S").id][2]


def test_chain_converges_at_second_order_to_the_rigid_axial_limit_of_c17():
    EI, EA, _ = leaf.leaf_properties("seatB")
    exact = _tip_load() * leaf.LENGTH ** 3 / (24 * EI)
    v4, v8, v16 = (_mujoco_deflection(n) for n in (4, 8, 16))
    order = math.log2((v8 - v4) / (v16 - v8))  # observed order, independent of the limit
    assert 1.8 < order < 2.2, (v4, v8, v16, order)
    limit = v16 + (v16 - v8) / (2 ** order - 1)  # Richardson extrapolation
    assert limit == pytest.approx(exact, rel=2e-3)
    # the leading term is the one derived for midpoint hinges: the chain is 1/n² too stiff
    assert (exact - v8) / exact == pytest.approx(1 / 64, rel=0.15)


@pytest.mark.parametrize("n", [2, 4, 8])
def test_hinge_correction_makes_the_chain_exact_for_the_guided_moment(n):
    # hinges (1 − 1/n²) EI/ℓ: the midpoint-rule compliance equals ∫M²/EI for the linear moment;
    # with the loop's axial slide EA/(2L) the corrected chain meets the full C.17 (the A h² term
    # included) at any n (uncorrected: 1/n² + 0.55 % off)
    EI, EA, _ = leaf.leaf_properties("seatB")
    exact = _deflection(leaf.guided_stiffness(EI, EA))
    # left out of the closed form: the leaves' scaled self-weight (3e-4 of the load, acting at
    # about half the tip's effect) and the geometric non-linearity at 7 mm (~1e-4)
    assert _mujoco_deflection(n, corrected=True) == pytest.approx(exact, rel=5e-4)
    assert abs(_mujoco_deflection(n) / exact - 1) > 0.5 / n ** 2


def test_fem_beams_match_c17_with_axial_stiffness():
    EI, EA, _ = leaf.leaf_properties("seatB")
    v_c17 = _tip_load() / leaf.guided_stiffness(EI, EA)
    st = _doc(4)
    fm = assembly.Model(st)
    r = solve(model_with_loads(fm, P=np.zeros(fm.ndof)), control="load", steps=2)
    assert r.converged
    v = -r.q[3 * st.node_index("S") + 1]
    assert v == pytest.approx(v_c17, rel=2e-3)


@pytest.mark.parametrize("scaled", [False, True])
def test_rest_state_is_solved_at_the_runs_step(scaled):
    # MuJoCo clamps an equality's time constant to 2·dt and a closure's rest violation scales
    # with its square: a rest state solved at another step would kick the welded leaf tip
    # (23 g of horizontal seat acceleration at n = 16 before this was fixed).  At rest with
    # no deck motion the seat must stay at rest.
    from sms_mj.engine.simulate import simulate

    # bare chain: a step below the rest solve's 1e-4 s; mass-scaled (seat B's armature): above it
    model = seat_from_structure(structure.parse(leaf.document("seatB", n=16, scaled=scaled), "seat B"), seat_node="S")
    res = simulate(model, None, duration=0.02 if not scaled else 0.5, record_bodies=False)
    assert (res.dt > 1e-4) if scaled else (res.dt < 1e-4)  # the cases the fix is about
    assert np.max(np.abs(res.seat_acc)) < 1e-3 * 9.81
