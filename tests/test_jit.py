"""Compiled code kept between processes (sms_mj._jit): generated functions in files named by
their text, their globals and the source salt; the native callback under that salt."""
import json
import os
import shutil
import subprocess
import sys

import numpy as np
from sms_mj import _jit
from sms_mj.elements import linear_spring

SRC = ("def loop(out, L, V, a, b):\n"
       "    for i in range(out.size):\n"
       "        out[i] = kernel(L[i], V[i], a, b)\n")


def _other_kernel(scale=1.0):
    """A compiled two-parameter function under another law's name (any compiled function
    with a ``py_func`` is an identity); ``scale`` ≠ 1 gives another body under that name."""
    from numba import njit

    from sms_mj.elements import legacy_bottoming

    if scale == 1.0:
        @njit
        def kernel_b(L, V, c, d):
            return c * V + d * L
    else:
        @njit
        def kernel_b(L, V, c, d):
            return 2.0 * (c * V + d * L)

    kernel_b.py_func.__module__ = legacy_bottoming.__name__
    return kernel_b


def test_same_text_with_other_globals_is_another_function(tmp_path, monkeypatch):
    """One loop's text over two kernels: two functions, each the loop of its own kernel; and
    a kernel redefined under the same name (a module reloaded after an edit) is another."""
    monkeypatch.setattr(_jit, "cache_dir", lambda: tmp_path)
    L, V = np.linspace(0.1, 0.3, 5), np.full(5, 0.2)
    other = _other_kernel()
    outs = []
    for kernel, (a, b) in [(linear_spring.force_kernel, (2000.0, 0.25)), (other, (3.0, 0.5))]:
        f = _jit.generated("loop", SRC, {"kernel": kernel})
        out = np.empty(5)
        f(out, L, V, a, b)
        outs.append(out)
        assert np.array_equal(out, [kernel(x, v, a, b) for x, v in zip(L, V)])
    assert not np.array_equal(outs[0], outs[1])
    assert _jit.generated("loop", SRC, {"kernel": linear_spring.force_kernel}) is not \
        _jit.generated("loop", SRC, {"kernel": other})
    edited = _other_kernel(scale=2.0)  # the same module and name, another body
    f = _jit.generated("loop", SRC, {"kernel": edited})
    out = np.empty(5)
    f(out, L, V, 3.0, 0.5)
    assert np.array_equal(out, 2.0 * outs[1])
    assert len(list(tmp_path.glob("*.py"))) == 3


def test_the_callback_is_keyed_on_the_struct_offsets():
    """The native callback's closure cell (part of numba's cache key) is the salt of the
    measured struct offsets, so that another MuJoCo layout compiles it afresh."""
    from sms_mj.engine import native

    cell = native._callback._pyfunc.__closure__[0].cell_contents
    assert cell == _jit.salt(tuple(sorted(native.OFFSETS.items())))
    assert cell != _jit.salt(tuple(sorted({**native.OFFSETS, "d_time": native.OFFSETS["d_time"] + 8}.items())))


def test_salt_follows_every_salted_source_and_the_extra(tmp_path, monkeypatch):
    pkg = tmp_path / "sms_mj"
    shutil.copytree(_jit._HERE / "elements", pkg / "elements", ignore=shutil.ignore_patterns("__pycache__"))
    (pkg / "engine").mkdir()
    shutil.copy(_jit._HERE / "engine" / "deck.py", pkg / "engine" / "deck.py")
    shutil.copy(_jit._HERE / "_jit.py", pkg / "_jit.py")
    monkeypatch.setattr(_jit, "_HERE", pkg)
    _jit.salt.cache_clear()
    try:
        base = _jit.salt()
        assert base == _jit.salt() and base % 2 == 1 and 0 < base < 2 ** 60
        assert _jit.salt(("x", 1)) != _jit.salt(("x", 2)) != base
        for f in (pkg / "elements" / "_common.py", pkg / "elements" / "gas_spring.py", pkg / "engine" / "deck.py"):
            text = f.read_text()
            f.write_text(text + "\n# edited\n")
            _jit.salt.cache_clear()
            assert _jit.salt() != base, f.name
            f.write_text(text)
            _jit.salt.cache_clear()
            assert _jit.salt() == base
    finally:
        _jit.salt.cache_clear()


def test_unwritable_cache_folder_compiles_in_memory(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setattr(_jit, "cache_dir", lambda: blocker / "sub")
    src = SRC.replace("V[i], a, b)", "V[i], a, b) + 0.0 * a")  # a text no other test has compiled
    f = _jit.generated("loop", src, {"kernel": linear_spring.force_kernel})
    out = np.empty(3)
    f(out, np.array([0.2, 0.25, 0.3]), np.zeros(3), 1000.0, 0.25)
    assert np.allclose(out, [linear_spring.force_kernel(x, 0.0, 1000.0, 0.25) for x in (0.2, 0.25, 0.3)])
    assert list(tmp_path.iterdir()) == [blocker]


PROBE = r"""
import json, sys
import numpy as np
from sms_mj import _jit
from sms_mj.elements import linear_spring
from sms_mj.engine import native
f = _jit.generated("loop", sys.argv[1], {"kernel": linear_spring.force_kernel})
L = np.linspace(0.2, 0.3, 7)
out = np.empty(L.size)
f(out, L, np.zeros(L.size), 1500.0, 0.25)
other = native._make_callback(_jit.salt("another salt", sys.argv[2]))
print(json.dumps({"loop_hits": sum(f.stats.cache_hits.values()), "callback_hits": native._callback.cache_hits,
                  "other_hits": other.cache_hits, "out": out.tolist(),
                  "files": sorted(p.name for p in _jit.cache_dir().glob("*.py"))}))
"""


def test_a_new_process_loads_the_generated_code_and_the_callback_from_the_cache(tmp_path):
    """In a fresh numba cache folder: the first process compiles; the second loads the
    generated loop and the callback (cache hits) with the same values and writes no new
    file, and a callback under a salt not seen before is compiled anew (no hit: the salt is
    in numba's key)."""
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "numba")}
    runs = [json.loads(subprocess.run([sys.executable, "-c", PROBE, SRC, str(k)], env=env, capture_output=True,
                                      text=True, check=True).stdout) for k in range(2)]
    assert runs[0]["loop_hits"] == 0 and runs[0]["callback_hits"] == 0
    assert runs[1]["loop_hits"] >= 1 and runs[1]["callback_hits"] == 1 and runs[1]["other_hits"] == 0
    assert runs[0]["out"] == runs[1]["out"] and runs[0]["files"] == runs[1]["files"] != []
