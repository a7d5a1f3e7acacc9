"""Classical Laminate Theory (eq. 5.1–5.9): closed forms for isotropic plates and the thesis'
eq. 5.8 for the seat B layup."""
import json

import numpy as np
import pytest

from sms_mj.seats import clt
from sms_mj.cli import main


def test_isotropic_plate_closed_form():
    """One isotropic material in any number of plies at any angles: A = E t/(1 − ν²)·[..],
    D = E t³/(12(1 − ν²))·[..], B = 0 (plate theory)."""
    E, nu, t = 70e9, 0.3, 0.002
    G = E / (2 * (1 + nu))
    A, B, D = clt.abd([0, 37, -60, 90, 15], t / 5, E1=E, E2=E, G12=G, nu12=nu)
    c = E / (1 - nu ** 2)
    ref = np.array([[1, nu, 0], [nu, 1, 0], [0, 0, (1 - nu) / 2]]) * c
    np.testing.assert_allclose(A, ref * t, rtol=1e-12, atol=1e-6 * c * t)
    np.testing.assert_allclose(D, ref * t ** 3 / 12, rtol=1e-10, atol=1e-9 * c * t ** 3)
    assert np.abs(B).max() < 1e-9 * c * t ** 2


def test_eq_5_8_reproduced_and_layup_properties():
    p = clt.plate()
    np.testing.assert_allclose(p["A"], clt.EQ_5_8["A"], rtol=3e-3, atol=1e-3 * 1.637e8)
    np.testing.assert_allclose(p["D"], clt.EQ_5_8["D"], rtol=2e-3, atol=1e-3)
    assert np.abs(p["B"]).max() < 1e-6  # symmetric layup
    assert abs(p["A"][0, 2]) < 1e-6 and abs(p["A"][1, 2]) < 1e-6  # balanced layup
    assert p["plies"] == 64 and p["thickness_m"] == pytest.approx(7.36e-3)
    assert p["EI_N_m2"] == pytest.approx(747.667 * 0.15, rel=2e-3)  # eq. 5.9


def test_thickness_study_explains_the_contradiction():
    rows = {r["ply_thickness_mm"]: r for r in clt.thickness_study()}
    assert abs(rows[0.115]["D11_vs_eq_5_8"]) < 1e-3
    assert rows[0.23]["D11_vs_eq_5_8"] == pytest.approx(7.0, rel=1e-3)  # (14.72/7.36)³ − 1
    assert rows[7.23 / 64]["D11_vs_eq_5_8"] < -0.04


def test_clt_cli(capsys):
    assert main(["clt", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert {"A", "B", "D"} <= set(d) and len(d["D"]) == 3
    assert main(["clt", "--ply-thickness-mm", "-1"]) == 2
    assert "--ply-thickness-mm" in capsys.readouterr().err
