"""The validation suite (fem_reference.validation): every row of every case passes.  The
references are closed forms, tables and separately written integrators (see the module)."""
import pytest

from fem_reference import validation


@pytest.mark.parametrize("case", list(validation.CASES))
def test_case_passes(case):
    rows = validation.CASES[case]()
    assert rows
    failed = [r for r in rows if not r["passed"]]
    assert not failed, failed
    for r in rows:
        assert set(r) == {"name", "quantity", "reference", "value", "rel_error", "tolerance", "passed"}


def test_references_are_independent_checks():
    """The closed forms used as references reproduce the thesis' printed numbers."""
    # eq. C.5–C.10 → table C.1/C.2 analytic column
    for h, (p_an, _) in validation.TABLE_C1.items():
        assert validation.von_mises_exact(h, strain="engineering")[0] == pytest.approx(p_an, rel=5e-3)
    # eq. C.17 → table C.4 (truncated to 3 digits in the thesis)
    u, v, th = validation.leaf_exact(0.6, 200e9, 0.0012, 6.4e-9, 0.12, Py=-3000.0)
    assert v == pytest.approx(-0.0211, rel=5e-3) and th == pytest.approx(-3.12e-4, rel=5e-3)
    # Bisshopp–Drucker at PL²/EI = 1, 2: tip deflection 0.3017, 0.4935 (their table)
    assert validation.cantilever_exact(1.0)[2] == pytest.approx(0.3017, abs=1e-4)
    assert validation.cantilever_exact(2.0)[2] == pytest.approx(0.4935, abs=1e-4)
