"""The gas spring's series coil in extension, against the FEM's separately written law, and
its largest tangent stiffness (the time-step rule's input) against the closed form of the
adiabatic gas law.  Units: SI (Pa, m², m, N, N/m)."""
import numpy as np

from fem_reference.elements import gas_spring as fem_gas
from sms_mj.elements import gas_spring as gs
from tests.elements.test_gas_bumper import STRUT, arr


def test_series_coil_agrees_with_the_fem_in_extension():
    """A series coil (k = 2e6 N/m, 50 mm) on the strut, pulled from mid-stroke to 30 mm past
    the top of the stroke, where the extension stop pulls back (negative force): the series
    split (the force both springs carry) equals the FEM's own solution of the same series
    law (``fem_reference.elements.gas_spring.force_law``, written separately) to 1e-9."""
    p = dict(STRUT, k_series=2e6, L_series=0.05)
    L = p["L_series"] + p["L_pr"] + np.linspace(0.5 * p["stroke"], p["stroke"] + 0.03, 401)
    F = gs.gas_spring_force(L, **p)
    F_fem, _ = fem_gas.force_law(L, arr(p, len(L)))
    assert np.sum(F < 0) > 50 and np.sum(F > 0) > 50  # both sides of the extension stop are met
    np.testing.assert_allclose(F, F_fem, rtol=1e-9, atol=1e-6)


def _gas_tangent(p0, A0, s, gamma, L_dead, frac=0.1):
    """|dF/dL| of the adiabatic gas law F = p0 A0 (l_top/l)^γ (gauge charge p0 at the top
    column l_top = s + L_dead, no ambient pressure, no sag), at the column l = frac·s + L_dead:
    γ p0 A0 l_top^γ / l^(γ+1)."""
    l_top, l = s + L_dead, frac * s + L_dead
    return gamma * p0 * A0 * l_top ** gamma / l ** (gamma + 1)


def test_max_stiffness_is_the_gas_tangent_at_a_tenth_of_the_stroke():
    """With a soft extension stop (1 N/m) the largest stiffness is the gas's at 10 % of the
    stroke remaining (the documented working-range bound), with and without dead volume;
    a series coil softer than that caps it; a stiffer extension stop replaces it."""
    for L_dead in (0.0, 0.01):
        p = dict(STRUT, k_stop=1.0, L_dead=L_dead)
        expected = _gas_tangent(p["p0"], p["A0"], p["stroke"], p["gamma"], L_dead)
        assert abs(gs.max_stiffness(*gs.params_tuple(**p)) - expected) <= 1e-12 * expected
    k_gas = _gas_tangent(STRUT["p0"], STRUT["A0"], STRUT["stroke"], STRUT["gamma"], 0.0)
    capped = dict(STRUT, k_stop=1.0, k_series=0.5 * k_gas, L_series=0.05)
    assert gs.max_stiffness(*gs.params_tuple(**capped)) == 0.5 * k_gas
    stiff_stop = dict(STRUT, k_stop=3.0 * k_gas)
    assert gs.max_stiffness(*gs.params_tuple(**stiff_stop)) == 3.0 * k_gas
