"""Shared helpers of the element laws: smoothstep polynomials and the vectoriser.

Every law is a scalar kernel (:func:`sms_mj._kernels.kernel`: plain Python that numba
compiles).  The same kernel is called by the native ``mjcb_passive`` callback
(``sms_mj.engine.native``, compiled), by the Python callback of a short run
(``sms_mj.engine.passive``, uncompiled) and, through :func:`vectorise`, by the public NumPy
API and the tests, so each force law exists exactly once.
"""
from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import SupportsFloat, cast

import numpy as np
from numpy.typing import ArrayLike

from sms_mj import _kernels
from sms_mj._kernels import kernel
from sms_mj.errors import InputError


@kernel(inline=True)
def smoothstep(x):
    """S(x) = 3x² − 2x³ on [0, 1]: S(0)=0, S(1)=1, S'(0)=S'(1)=0 (dimensionless)."""
    return x * x * (3.0 - 2.0 * x)


@kernel(inline=True)
def smoothstep_int1(x):
    """∫₀ˣ S = x³ − x⁴/2 (so the value at 1 is 1/2)."""
    return x * x * x * (1.0 - 0.5 * x)


@kernel(inline=True)
def smoothstep_int2(x):
    """∫₀ˣ∫₀ˢ S = x⁴/4 − x⁵/10 (value at 1 is 3/20)."""
    x4 = x * x * x * x
    return x4 * (0.25 - 0.1 * x)


#: what a law's NumPy function returns: a float for all-scalar input, else a float64 array
Value = float | np.ndarray


def vectorise(kernel: Callable[..., float], n_state: int, params: Sequence[str]) -> Callable[..., Value]:
    """Broadcast a scalar kernel ``kernel(*state, *params)`` over NumPy arrays.

    ``state`` are the first ``n_state`` positional arguments (length in m, rate in m/s);
    the parameters follow.  Returns a float64 array of the broadcast shape (a Python float
    for all-scalar input).  The compiled loops are made on the first call (a law that a run
    only meets through the native callback costs nothing here); a few samples in a process
    without numba are evaluated by the kernel in Python (:func:`sms_mj._kernels.fast`).
    """
    nargs = n_state + len(params)

    def wrapped(*args: ArrayLike) -> Value:
        # scalar parameters are passed as scalars (not broadcast to arrays of the state's size)
        scalar = all(np.ndim(p) == 0 for p in args[n_state:])
        n_arr = n_state if scalar else len(args)
        arrays = np.broadcast_arrays(*[np.asarray(a, dtype=np.float64) for a in args[:n_arr]])
        shape = arrays[0].shape
        flat = [np.ascontiguousarray(a).ravel() for a in arrays]
        out = np.empty(flat[0].size)
        # the arguments past n_arr are the parameters, scalars here (np.ndim(p) == 0)
        rest = [float(cast(SupportsFloat, p)) for p in args[n_arr:]]
        if _kernels.fast(kernel, out.size) is kernel:  # few samples, numba not loaded: Python
            columns = [a.tolist() for a in flat]
            out[:] = [kernel(*row, *rest) for row in zip(*columns)]
        else:
            (_make_loop(kernel, nargs, n_arrays=n_state) if scalar else _make_loop(kernel, nargs))(out, *flat, *rest)
        res = out.reshape(shape)
        return float(res) if res.ndim == 0 else res

    return wrapped


_LOOPS: dict = {}


def _make_loop(kernel, nargs, n_arrays=None):
    """A compiled loop out[i] = kernel(a0[i], …): the first ``n_arrays`` arguments (all,
    by default) indexed per sample, the others passed as scalars."""
    n_arrays = nargs if n_arrays is None else n_arrays
    key = (kernel, nargs, n_arrays)
    if key in _LOOPS:
        return _LOOPS[key]
    names = ", ".join(f"a{i}" for i in range(nargs))
    items = ", ".join(f"a{i}[i]" if i < n_arrays else f"a{i}" for i in range(nargs))
    src = (
        f"def loop(out, {names}):\n"
        f"    for i in range(out.size):\n"
        f"        out[i] = kernel({items})\n"
    )
    from sms_mj._jit import generated

    loop = generated("loop", src, {"kernel": kernel})
    _LOOPS[key] = loop
    return loop


def require(cond: bool | np.bool_, name: str, value: object, accepted: str) -> None:
    """Raise ``InputError`` naming the parameter, its value and the accepted range."""
    if not cond:
        raise InputError(f"{name}={value!r} is out of range: accepted {accepted}")


def require_finite(**kw: float) -> None:
    """Raise ``InputError`` naming the first parameter whose value is not a finite number."""
    for name, value in kw.items():
        if not np.isfinite(value):
            raise InputError(f"{name}={value!r} must be a finite number")
