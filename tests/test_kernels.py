"""sms_mj._kernels: kernels stay plain Python until compiled, then their modules call the
compiled callees; the rule that picks one or the other."""
import subprocess
import sys

import numpy as np

from sms_mj import _kernels
from sms_mj.elements import bottoming_spring, gas_spring, linear_spring


def test_compiled_module_holds_dispatchers():
    """Once compiled, a law's module binds its kernels and the helpers it imported to numba
    dispatchers, and those give the plain functions' values."""
    _kernels.compile_module(bottoming_spring)
    disp = bottoming_spring.force_kernel
    assert hasattr(disp, "py_func") and not _kernels.is_kernel(disp)
    assert hasattr(bottoming_spring.smoothstep, "py_func")  # imported from _common, compiled too
    plain = disp.py_func
    assert _kernels.is_kernel(plain) and _kernels.dispatcher(plain) is disp
    args = (0.1, 0.3, 2e4, 0.25, 0.05, 0.4, 0.1, 0.1, 2e3, 2e5, 0.0)
    assert disp(*args) == plain(*args)
    assert _kernels.fast(plain, 1) is disp  # numba is loaded here: compiled whatever the work


def test_vectorised_law_same_in_python_and_compiled():
    """The NumPy API of a law evaluates it in Python for a few samples in a process without
    numba, and the values equal the compiled ones."""
    L = np.linspace(0.25, 0.4, 7)
    code = ("import sys, json, numpy as np; from sms_mj.elements import gas_spring as g; "
            f"L = np.linspace(0.25, 0.4, 7); print(json.dumps(g._force(L, 0.2, *{gas_spring_params()!r}).tolist())); "
            "print('numba' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split("\n")
    import json
    fresh = np.array(json.loads(out[0]))
    assert out[1] == "False"
    here = gas_spring._force(L, 0.2, *gas_spring_params())
    np.testing.assert_allclose(fresh, here, rtol=1e-13, atol=0)
    assert np.all(np.isfinite(here)) and np.ptp(here) > 0


def gas_spring_params():
    import sms_mj

    seat = sms_mj.load_model("seatA-gas")
    el = next(e for e in seat.elements if e.module is gas_spring)
    return tuple(float(x) for x in el.param_tuple())


def test_fast_rule_without_numba():
    """In a fresh process the rule keeps small work in Python and compiles large work."""
    code = ("import sys; from sms_mj import _kernels; from sms_mj.elements import linear_spring as ls; "
            "a = _kernels.fast(ls.force_kernel, 10) is ls.force_kernel; print(a, 'numba' in sys.modules); "
            "b = _kernels.fast(ls.force_kernel, 10 * _kernels.LIGHT_WORK); print(hasattr(b, 'py_func'), 'numba' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["True", "False", "True", "True"]
    assert linear_spring.force_kernel(0.5, 0.0, 1e3, 0.25) == -250.0
