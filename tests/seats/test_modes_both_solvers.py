"""Every library seat's modes about its unloaded rest, MuJoCo's linearisation against the
reference FEM's eigen-analysis (two solvers written apart from one structure file).

- The suspension's own mode (the lowest) agrees to 0.5 %, the tolerance the occupant's
  modes meet against an independent eigen-analysis (docs/occupant.md).
- Where both solvers have a second mode (the leaf seats), it agrees to 10 %: twice the 5 %
  by which seat B's selective mass scaling, a MuJoCo-only departure, lowers the leaves' own
  modes (docs/validation.md).
A structural mechanism that one solver resolves and the other does not fails either check:
seat C's frame, with its three bars collinear, gave the FEM a 2.03 Hz sway mode and a first
mode of 1.764 Hz against MuJoCo's 1.874 Hz.  Both take the rest a dynamic run starts from
(the FEM's :func:`fem_reference.static.rest`): seat A coil's load-controlled path from the
unloaded state met a limit point, and ``sms-mj modes --seat seatA-coil`` exited 2.
"""
import pytest

from sms_mj import seats
from sms_mj.engine.modes import linearised_modes
from sms_mj.models import seat_model
from sms_mj.studies.cross import fem_frequencies


@pytest.mark.parametrize("name", sorted(seats.SEATS))
def test_modes_agree_between_the_solvers(name):
    st = seats.load(name)
    fem = fem_frequencies(st, count=3)
    mj = linearised_modes(seat_model(st))["undamped_hz"]
    if fem[0] < 1e-6:  # a free mechanism at rest (the identified coil seat): both see it
        assert mj[0] < 1e-3
        return
    assert mj[0] == pytest.approx(fem[0], rel=5e-3)
    if len(mj) > 1 and len(fem) > 1 and fem[1] < 1e3:  # a second mode of the structure, not a stiff link's
        assert mj[1] == pytest.approx(fem[1], rel=0.10)
