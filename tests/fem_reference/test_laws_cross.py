"""The FEM's force laws and the MuJoCo elements' laws are written separately from the same
definitions (chapter 2); they must agree, or a MuJoCo ⇄ FEM disagreement would mean nothing."""
import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from fem_reference.elements import bottoming_spring, gas_spring, legacy_spring
from sms_mj.elements.bottoming_spring import bottoming_spring_force
from sms_mj.elements.gas_spring import gas_spring_force
from sms_mj.elements.legacy_bottoming import legacy_bottoming_force


def arr(p, n):
    return {k: np.full(n, float(v)) for k, v in p.items()}


@given(k0=st.floats(100, 1e5), kb=st.floats(1e3, 1e6), dmin=st.floats(0.05, 0.95), dmax=st.floats(0.05, 0.95))
def test_bottoming_spring_agrees(k0, kb, dmin, dmax):
    p = dict(k0=k0, L0=0.3, L_min=0.2, L_max=0.35, delta_min=dmin, delta_max=dmax, k_min=kb, k_max=1.5 * kb)
    L = np.linspace(0.15, 0.4, 801)
    F_fem, _ = bottoming_spring.force_law(L, arr(p, len(L)))
    np.testing.assert_allclose(F_fem, bottoming_spring_force(L, **p), rtol=1e-10, atol=1e-9 * kb)


@given(k0=st.floats(100, 1e5), factor=st.floats(1.0, 5.0))
def test_legacy_spring_agrees(k0, factor):
    p = dict(k0=k0, L0=275.0, L_min=1.0, L_max=281.0, factor=factor)
    L = np.linspace(0.5, 290.0, 999)
    F_fem = legacy_spring.force_law(L, arr(p, len(L)))[0]
    np.testing.assert_allclose(F_fem, legacy_bottoming_force(L, **p), rtol=1e-12, atol=1e-9)


@given(p0=st.floats(1e4, 2e6), gamma=st.floats(1.05, 1.67), frac=st.floats(0.01, 0.9),
       series=st.sampled_from([0.0, 2e4, 2e5]))
def test_gas_spring_agrees(p0, gamma, frac, series):
    delta = frac * 3 / (2 * gamma + 3)
    p = dict(p0=p0, A0=2e-3, stroke=0.1, gamma=gamma, delta=delta, k_stop=1e6, L_pr=0.15, L_br=0.05,
             delta_stop=0.02, k_series=series, L_series=0.05 if series else 0.0)
    L = np.linspace(0.21 + p["L_series"], 0.31 + p["L_series"], 601)
    F_fem = gas_spring.force_law(L, arr(p, len(L)))[0]
    np.testing.assert_allclose(F_fem, gas_spring_force(L, **p), rtol=1e-9, atol=1e-9 * p0 * 2e-3)
