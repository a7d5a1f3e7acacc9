"""Compiled code that numba can keep between processes: generated functions and the salt that
ties a cache entry to the sources it was compiled from.

numba caches a function (``cache=True``) in a file keyed on the stamp of the function's own
source file, its bytecode and the contents of its closure cells.  Two gaps follow, and this
module closes both:

* A function whose source is generated (``exec``) has no file and is compiled again in every
  process.  :func:`generated` writes the source to a file in :func:`cache_dir`, named by the
  hash of the source, of the identity of every global it is given and of :func:`salt`, and
  compiles it from there, so that the next process loads it.  Two functions with the same
  text but other globals (the same loop over two laws' kernels) get two files.
* A cached function that calls kernels from other files is loaded stale when only those
  files change (measured: ``docs/validation.md``, "numba caches").  :func:`salt` hashes the
  sources of the element laws and the deck (what the compiled callers reach) with the
  MuJoCo and numba versions; a caller that holds it in a closure cell (the native callback)
  or in its file's name (generated code) gets a new cache entry whenever any of them
  changes.

Not closed: when such a caller is compiled anew, numba links in each kernel from that
kernel's own cache, which is keyed on the kernel's file alone; a kernel that inlines a
helper from ``elements/_common.py`` is therefore still loaded stale after an edit of only
that helper, until its cache is deleted (``docs/validation.md``; ``tools/mutation.py`` gives
such mutants an empty cache).  Generated files pile up, one set per salt; the folder may be
deleted at any time.

Where the cache folder cannot be written, :func:`generated` compiles the source in memory,
for this process only.
"""
from __future__ import annotations

import functools
import hashlib
import importlib.util
import inspect
import os
import sys
import tempfile
import types
from collections.abc import Callable, Hashable, Mapping
from pathlib import Path
from typing import Any

from sms_mj import _kernels

_HERE = Path(__file__).resolve().parent
_SALTED = ("elements/*.py", "engine/deck.py", "_jit.py")  # the sources compiled callers reach


@functools.cache
def salt(*extra: Hashable) -> int:
    """A positive 60-bit integer hashing the sources the compiled callers reach (the element
    laws, the deck, this module), the MuJoCo and numba versions and ``extra`` (hashable, its
    ``repr`` taken)."""
    import mujoco
    import numba

    h = hashlib.sha256(f"{mujoco.__version__} {numba.__version__} {extra!r}".encode())
    for pattern in _SALTED:
        for p in sorted(_HERE.glob(pattern)):
            h.update(p.name.encode())
            h.update(p.read_bytes())
    return int(h.hexdigest()[:15], 16) | 1


def cache_dir() -> Path:
    """The folder of the generated sources: ``$NUMBA_CACHE_DIR/sms-mj-generated`` where
    numba's cache folder is set, else ``$XDG_CACHE_HOME/sms-mj/generated`` (default
    ``~/.cache``)."""
    from numba.core import config

    numba_dir = getattr(config, "CACHE_DIR", "")
    if numba_dir:
        return Path(numba_dir) / "sms-mj-generated"
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "sms-mj" / "generated"


def _identity(value: object) -> str:
    """What a global given to generated code is: a module's name; a compiled function's module,
    name and the hash of its source text (so that a function redefined under the same name,
    a module reloaded after an edit, is another identity; a generated function's module name
    holds the hash of its own text)."""
    if isinstance(value, types.ModuleType):
        return f"module {value.__name__}"
    py = getattr(value, "py_func", None)
    if py is None:
        raise TypeError(f"generated code takes compiled functions and modules as globals, not {type(value).__name__}")
    try:
        text = inspect.getsource(py)
    except (OSError, TypeError):  # no source file: its module name must then be unique
        text = ""
    return f"function {py.__module__}.{py.__qualname__} {hashlib.sha256(text.encode()).hexdigest()[:12]}"


def generated(name: str, src: str, namespace: Mapping[str, Any]) -> Callable[..., Any]:
    """``njit`` of function ``name`` defined by ``src`` with globals ``namespace`` (compiled
    functions, kernels (:mod:`sms_mj._kernels`, given compiled) and modules only), cached
    between processes (see the module docstring).  In a process that has not loaded numba
    (:func:`sms_mj._kernels.numba_loaded`) the function is defined in Python over the
    uncompiled kernels instead: the same text, for the short runs that do not load numba."""
    if not _kernels.numba_loaded():
        ns = {**namespace, "__name__": f"_sms_mj_python_{name}"}
        exec(compile(src, f"<generated {name}>", "exec"), ns)  # noqa: S102 - generated source
        return ns[name]
    from numba import njit

    namespace = {k: _kernels.dispatcher(v) for k, v in namespace.items()}
    head = "".join(f"# {k}: {_identity(v)}\n" for k, v in sorted(namespace.items()))
    text = f"# generated by sms_mj._jit.generated; salt {salt()}\n{head}{src}"
    key = hashlib.sha256(text.encode()).hexdigest()[:20]
    modname = f"_sms_mj_generated_{name}_{key}"
    if modname in sys.modules:
        return getattr(sys.modules[modname], name)
    try:
        folder = cache_dir()
    except (RuntimeError, KeyError):  # no home folder to be found
        folder = None
    path = None if folder is None else _written(folder / f"{modname}.py", text)
    if path is None:  # no writable cache folder: compiled in memory, in this process only
        ns = {**namespace, "__name__": modname}  # its identity, should generated code call it
        exec(compile(src, f"<generated {name}>", "exec"), ns)  # noqa: S102 - generated source
        return njit(ns[name])
    spec = importlib.util.spec_from_file_location(modname, path)
    if spec is None or spec.loader is None:
        raise ImportError(f"generated module {modname} cannot be loaded from {path}")
    module = importlib.util.module_from_spec(spec)
    module.__dict__.update(namespace)
    spec.loader.exec_module(module)
    module.__dict__[name] = njit(cache=True)(module.__dict__[name])
    sys.modules[modname] = module
    return module.__dict__[name]


def _written(path: Path, text: str) -> Path | None:
    """``path`` holding ``text``: left as it is where it already does (its stamp keys numba's
    cache), else written atomically; None where the folder cannot be written."""
    try:
        if path.is_file() and path.read_text() == text:
            return path
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.stem, suffix=".tmp")
    except OSError:
        return None
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.chmod(tmp, 0o644)  # mkstemp's 0600 would hide it from the others of a shared folder
        os.replace(tmp, path)
        return path
    except OSError:
        Path(tmp).unlink(missing_ok=True)
        return None


def cache_files() -> list[Path]:
    """Every file of numba's on-disk cache that holds this package's compiled code, and the
    generated sources: the index (``*.nbi``) and data (``*.nbc``) files next to the package's
    sources (``__pycache__``, numba's default) or under ``$NUMBA_CACHE_DIR`` (mirroring the
    sources' absolute folders), and everything in :func:`cache_dir`."""
    from numba.core import config

    folders = [p for p in _HERE.rglob("*") if p.is_dir() and p.name != "__pycache__"] + [_HERE]
    try:
        gen = cache_dir()
    except (RuntimeError, KeyError):
        gen = None
    roots = [d / "__pycache__" for d in folders]
    numba_dir = getattr(config, "CACHE_DIR", "")
    if numba_dir:
        roots += [Path(numba_dir) / str(d.resolve()).lstrip(os.sep) for d in folders]
        if gen is not None:
            roots.append(Path(numba_dir) / str(gen.resolve()).lstrip(os.sep))
    found = {f for r in roots if r.is_dir() for pat in ("*.nbi", "*.nbc") for f in r.glob(pat)}
    if gen is not None and gen.is_dir():
        found |= {f for f in gen.rglob("*") if f.is_file()}
    return sorted(found)


def clear_disk_cache() -> int:
    """Delete :func:`cache_files`; the next process compiles again.  Returns how many files
    were deleted (a file another process deleted first is not counted)."""
    n = 0
    for f in cache_files():
        try:
            f.unlink()
            n += 1
        except FileNotFoundError:
            pass
    return n
