"""Kernels written once, in the subset of Python that numba compiles, and compiled when needed.

A function marked :func:`kernel` stays a plain Python function in its module until its
compiled form is asked for (:func:`dispatcher`, :func:`compile_module`, or
:func:`fast` over enough work).  Then every marked function that the module's namespace
holds, its own and those it imported, is replaced there by its numba dispatcher
(``njit(cache=True)``, ``inline="always"`` where marked so), so that a compiled caller
resolves compiled callees.  A short run in a process that has not loaded numba calls the
same functions uncompiled and never imports numba: each law and each deck formula still
exists exactly once, compiled or not.

:func:`fast` is the one rule that chooses: the compiled form once numba is loaded in the
process (it is then cheap), or where the work asks for more than :data:`LIGHT_WORK` inner
iterations (Python would then cost more than loading numba's cached code, about 1 s of CPU).
"""
from __future__ import annotations

import sys
import threading
from collections.abc import Callable
from types import FunctionType, ModuleType
from typing import Any, TypeVar, overload

F = TypeVar("F", bound=Callable[..., Any])

#: inner iterations (samples × sections, steps × elements, …) that Python runs in about the
#: time numba takes to load its cached code (≈ 1 µs an iteration against ≈ 1 s)
LIGHT_WORK = 200_000

_MARK = "__sms_kernel__"
_DISPATCHERS: dict[Callable[..., Any], Any] = {}
_DONE: set[str] = set()
_LOCK = threading.RLock()  # a module is compiled whole before another thread may call into it


@overload
def kernel(fn: F, /) -> F: ...
@overload
def kernel(*, inline: bool = False) -> Callable[[F], F]: ...
def kernel(fn: Callable[..., Any] | None = None, /, *, inline: bool = False) -> Any:
    """Mark ``fn`` as a kernel (returned unchanged): compiled by ``njit(cache=True)``, with
    ``inline="always"`` where ``inline``, once its module is compiled."""
    def mark(f: F) -> F:
        setattr(f, _MARK, {"cache": True, **({"inline": "always"} if inline else {})})
        return f

    return mark(fn) if fn is not None else mark


def is_kernel(obj: object) -> bool:
    """Whether ``obj`` is a marked, uncompiled kernel (a dispatcher is not)."""
    return isinstance(obj, FunctionType) and _MARK in obj.__dict__


def numba_loaded() -> bool:
    """Whether this process has imported numba (its cost is then paid)."""
    return "numba" in sys.modules


def dispatcher(fn: Callable[..., Any]) -> Any:
    """The numba dispatcher of kernel ``fn`` (made once; its module compiled, see
    :func:`compile_module`); anything that is not a marked kernel is returned as it is."""
    if not is_kernel(fn):
        return fn
    with _LOCK:
        disp = _DISPATCHERS.get(fn)
        if disp is None:
            from numba import njit

            disp = _DISPATCHERS[fn] = njit(**getattr(fn, _MARK))(fn)
        compile_module(sys.modules[fn.__module__])
    return disp


def compile_module(module: ModuleType) -> None:
    """Replace every marked kernel that ``module``'s namespace holds by its dispatcher
    (idempotent), and so on through the modules those kernels come from."""
    with _LOCK:
        if module.__name__ in _DONE:
            return
        _DONE.add(module.__name__)  # first: the kernels below may come back to this module
        swap = {name: dispatcher(obj) for name, obj in list(vars(module).items()) if is_kernel(obj)}
        vars(module).update(swap)  # one update: no caller sees the module half compiled


def fast(fn: Callable[..., Any], work: float) -> Callable[..., Any]:
    """``fn`` compiled where numba is loaded or ``work`` (inner iterations) exceeds
    :data:`LIGHT_WORK`, else ``fn`` itself (its module's current binding where compiled)."""
    if is_kernel(fn) and (numba_loaded() or work > LIGHT_WORK):
        return dispatcher(fn)
    return fn
