"""Mutation testing of the physics cores: sign, factor, off-by-one and comparison mutants.

Usage (from the repository root; not part of CI)::

    nice -n 15 python tools/mutate.py --module dri                 # one configured module
    nice -n 15 python tools/mutate.py --module all --sample 30     # every configured module
    python tools/mutate.py --module dri --list                     # the mutants, no test runs
    python tools/mutate.py --file sms_mj/x.py --tests tests/test_x.py   # any module

How it works
------------
* The working tree (tracked and untracked, non-ignored files: ``git ls-files -co
  --exclude-standard``) is copied to a temporary directory; mutants are written there only,
  never into the checkout, so a crash cannot leave a mutated file in git.  The copy is deleted
  at the end, also on Ctrl-C, SIGTERM or an exception; the mutated file is restored after each
  mutant in a ``finally``.
* Mutants are made from the module's AST and applied as source-span replacements (the rest
  of the file is byte-identical):

  - arithmetic ``+ ↔ −``, ``* ↔ /``, ``** → *`` (also in ``+=`` and friends);
  - sign: ``−x → x``;
  - factor: a float literal ``c → 1.1 c`` (``0.0 → 1.0``);
  - off-by-one: an integer literal ``n → n + 1``;
  - comparisons ``< ↔ <=``, ``> ↔ >=``, ``== ↔ !=``; boolean ``and ↔ or``.

  Not mutated: docstrings and strings, annotations, ``raise``/``assert`` statements and the
  input checks (calls of ``require*``, ``_check*``, ``InputError``): those are bad-input
  handling, covered by the message tests, not physics.
* Each mutant runs the module's targeted tests (``pytest -x``) in a fresh process with
  ``PYTHONPATH`` = the copy and its own ``NUMBA_CACHE_DIR``.  The element kernels are
  ``njit(cache=True)`` and numba keys a cache entry on the defining file's stamp only, so a
  kernel that inlines a mutated helper from another file is loaded stale from a shared cache
  (measured: a mutation of ``_common.smoothstep_int1`` did not change
  ``bottoming_spring.force_kernel`` with the cache of the unmutated run).  Each mutant's cache
  is therefore the baseline's warm cache without the mutated module's entries, or empty for
  ``_common.py``; every mutant is compiled from its mutated source, in the Python path and in
  the native ``mjcb_passive`` callback alike (a ``cfunc`` cached under a salt of the element
  and deck sources, ``sms_mj._jit.salt``, so a mutant of those gets its own entry, and a
  mutant of ``native.py`` loses the file's entries).
* killed: the tests fail (rc 1), error (rc 2, 3, 4) or run past ``--timeout`` s; survived:
  they pass.  The unmutated copy must pass first (the baseline), else the module is skipped.

Output: one line per mutant and a summary per module; ``--json PATH`` writes all results.
"""
from __future__ import annotations

import argparse
import ast
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict, dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

DUHAMEL = "tests/engine/test_sdof_duhamel.py::test_sdof_pointwise_history_matches_duhamel"
LAW_TESTS = ["tests/elements/test_laws.py", "tests/elements/test_law_zones.py",
             "tests/elements/test_legacy_bottoming.py", "tests/elements/test_native_dispatch.py",
             "tests/fem_reference/test_laws_cross.py"]
SWEEP = "tests/sweep/test_sweep.py::"
# module key → (file, targeted test selection: pytest arguments)
MODULES = {
    # the element laws: their closed-form tests, the native dispatch, the FEM's separately
    # written laws, then a MuJoCo run through the native callback
    "linear_spring": ("sms_mj/elements/linear_spring.py", [*LAW_TESTS, DUHAMEL]),
    "damper": ("sms_mj/elements/damper.py", [*LAW_TESTS, DUHAMEL]),
    "bottoming_spring": ("sms_mj/elements/bottoming_spring.py", LAW_TESTS),
    "legacy_bottoming": ("sms_mj/elements/legacy_bottoming.py", LAW_TESTS),
    "gas_spring": ("sms_mj/elements/gas_spring.py", LAW_TESTS),
    "elements_common": ("sms_mj/elements/_common.py", LAW_TESTS),
    "deck": ("sms_mj/engine/deck.py", ["tests/engine/test_deck.py"]),
    "dri": ("sms_mj/injury/dri.py", ["tests/injury/test_sdof_dri.py"]),
    "weighting": ("sms_mj/injury/weighting.py", ["tests/injury/test_weighting.py", "tests/injury/test_iso2631_1.py"]),
    "iso2631_5": ("sms_mj/injury/iso2631_5.py", ["tests/injury/test_iso2631_5.py"]),
    "seastate": ("sms_mj/waves/seastate.py", ["tests/waves/test_seastate.py", "tests/waves/test_seastate_law.py"]),
    "sweep_windows": ("sms_mj/sweep/run.py", ["tests/sweep/test_windowing.py",
                                             SWEEP + "test_windowed_simulation_equals_continuous",
                                             SWEEP + "test_windows_merge_close_impacts",
                                             SWEEP + "test_windows_are_extended_until_settled_and_flagged_when_not"]),
    "fem_bar": ("fem_reference/elements/bar.py", ["tests/fem_reference/test_elements.py",
                                                  "tests/fem_reference/test_mass_and_bdf.py",
                                                  "tests/fem_reference/test_validation.py::test_case_passes[von-mises]"]),
    "fem_beam_corotational": ("fem_reference/elements/beam_corotational.py",
                              ["tests/fem_reference/test_elements.py", "tests/fem_reference/test_mass_and_bdf.py",
                               "tests/fem_reference/test_validation.py::test_case_passes[cantilever]",
                               "tests/fem_reference/test_validation.py::test_case_passes[diamond]"]),
    "fem_laws": ("fem_reference/elements/bottoming_spring.py", ["tests/fem_reference/test_laws_cross.py",
                                                               "tests/fem_reference/test_elements.py"]),
}
# module key → the functions or methods left out: drawing code (plot extents, marker
# positions), which computes no reported quantity
PRESENTATION = {"seastate": ("write_exceedance_plot",)}
# module key → the functions mutated (the rest of the file is left alone)
FUNCTIONS = {"sweep_windows": ("_windows", "settled", "window_samples", "write_samples", "merge_window", "impact_spans",
                              "bottoming_events", "run_parts", "simulate_part", "_simulate_part", "part_of",
                              "record_length", "finish_run", "_finish_run")}

SKIP_CALLS = ("require", "require_finite", "InputError", "ValueError", "TypeError")


@dataclass(frozen=True)
class Mutant:
    """One mutation: replace [start, end) (character offsets into the source) by ``text``."""
    index: int
    line: int
    start: int
    end: int
    text: str
    description: str


@dataclass(frozen=True)
class Outcome:
    module: str
    index: int
    line: int
    description: str
    status: str  # "killed", "survived", "timeout"
    seconds: float


def _offsets(source):
    """Character offset of each line start (1-based line numbers → index)."""
    starts, pos = [0, 0], 0
    for ln in source.splitlines(keepends=True):
        pos += len(ln)
        starts.append(pos)
    return starts


def _span(node, source, starts):
    """(start, end) character offsets of ``node`` (ast offsets are UTF-8 bytes)."""
    def char(line, col):
        text = source[starts[line]:starts[line + 1]]
        return starts[line] + len(text.encode("utf-8")[:col].decode("utf-8", errors="ignore"))
    return char(node.lineno, node.col_offset), char(node.end_lineno, node.end_col_offset)


def _seg(node, source, starts):
    a, b = _span(node, source, starts)
    return source[a:b]


def _skipped_regions(tree, source, starts):
    """Spans not to mutate: raise/assert statements, input-check calls, annotations,
    docstrings and f-strings."""
    out = []
    for node in ast.walk(tree):
        if isinstance(node, (ast.Raise, ast.Assert, ast.JoinedStr)):
            out.append(_span(node, source, starts))
        elif isinstance(node, ast.Call):
            f = node.func
            name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else ""
            if name.startswith("_check") or name in SKIP_CALLS:
                out.append(_span(node, source, starts))
        elif isinstance(node, (ast.arg, ast.AnnAssign)) and getattr(node, "annotation", None) is not None:
            out.append(_span(node.annotation, source, starts))
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            if node.returns is not None:
                out.append(_span(node.returns, source, starts))
            if node.name.startswith("_check") or node.name in ("validate", "main", "register", "run_cli"):
                out.append(_span(node, source, starts))
    return out


_BINOP = {ast.Add: (ast.Sub, "-"), ast.Sub: (ast.Add, "+"), ast.Mult: (ast.Div, "/"), ast.Div: (ast.Mult, "*"),
          ast.Pow: (ast.Mult, "*")}
_CMP = {ast.Lt: "<=", ast.LtE: "<", ast.Gt: ">=", ast.GtE: ">", ast.Eq: "!=", ast.NotEq: "=="}
_SYM = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/", ast.Pow: "**"}


def mutants(source, functions=None, presentation=()):
    """All mutants of ``source`` (list of Mutant), in source order; only inside the top-level
    ``functions`` (names) when given, never inside the functions or methods named in
    ``presentation``."""
    tree = ast.parse(source)
    starts = _offsets(source)
    skip = _skipped_regions(tree, source, starts)
    skip.extend(_span(n, source, starts) for n in ast.walk(tree)
                if isinstance(n, ast.FunctionDef) and n.name in presentation)
    if functions:
        keep = [_span(n, source, starts) for n in tree.body
                if isinstance(n, (ast.FunctionDef, ast.ClassDef)) and n.name in functions]
        skip.extend([(0, keep[0][0])] + [(a[1], b[0]) for a, b in zip(keep[:-1], keep[1:])] + [(keep[-1][1], len(source))])
    found = []

    def inside_skip(a, b):
        return any(s <= a and b <= e for s, e in skip)

    def add(node, text, desc):
        a, b = _span(node, source, starts)
        if not inside_skip(a, b):
            found.append((a, b, text, desc, node.lineno))

    for node in ast.walk(tree):
        if isinstance(node, ast.BinOp) and type(node.op) in _BINOP:
            _, sym = _BINOP[type(node.op)]
            left, right = _seg(node.left, source, starts), _seg(node.right, source, starts)
            add(node, f"(({left}) {sym} ({right}))", f"{_SYM[type(node.op)]} → {sym}")
        elif isinstance(node, ast.AugAssign) and type(node.op) in _BINOP:
            _, sym = _BINOP[type(node.op)]
            add(node, f"{_seg(node.target, source, starts)} {sym}= {_seg(node.value, source, starts)}",
                f"{_SYM[type(node.op)]}= → {sym}=")
        elif isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            add(node, f"({_seg(node.operand, source, starts)})", "sign: −x → x")
        elif isinstance(node, ast.Compare) and len(node.ops) == 1 and type(node.ops[0]) in _CMP:
            sym = _CMP[type(node.ops[0])]
            left, right = _seg(node.left, source, starts), _seg(node.comparators[0], source, starts)
            add(node, f"(({left}) {sym} ({right}))", f"comparison → {sym}")
        elif isinstance(node, ast.BoolOp):
            sym = "or" if isinstance(node.op, ast.And) else "and"
            add(node, "(" + f" {sym} ".join(f"({_seg(v, source, starts)})" for v in node.values) + ")",
                f"boolean → {sym}")
        elif isinstance(node, ast.Constant) and type(node.value) in (int, float):
            v = node.value
            if isinstance(v, int):
                add(node, repr(v + 1), f"off-by-one: {v} → {v + 1}")
            else:
                nv = 1.0 if v == 0.0 else v * 1.1
                add(node, repr(nv), f"factor: {v!r} → {nv!r}")
    found.sort()
    return [Mutant(i, ln, a, b, t, d) for i, (a, b, t, d, ln) in enumerate(found)]


def apply(source, m):
    out = source[:m.start] + m.text + source[m.end:]
    ast.parse(out)  # a mutant is always valid Python
    return out


def copy_tree(dest):
    """Copy the working tree's tracked and untracked, non-ignored files into ``dest``."""
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=ROOT, check=True,
                           capture_output=True).stdout.decode().split("\0")
    for f in filter(None, files):
        src = ROOT / f
        if src.is_file():
            (dest / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / f)


def run_tests(copy, tests, *, timeout, k=None, cache=None):
    """rc of pytest (-x) in ``copy`` with the numba cache dir ``cache`` (a fresh one when None,
    removed afterwards); None on timeout."""
    own = cache is None
    if own:
        cache = tempfile.mkdtemp(prefix="numba-cache-")
    env = {**os.environ, "PYTHONPATH": str(copy), "NUMBA_CACHE_DIR": str(cache), "PYTHONDONTWRITEBYTECODE": "1"}
    cmd = [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", "-p", "no:randomly", *tests]
    if k:
        cmd += ["-k", k]
    proc = subprocess.Popen(cmd, cwd=copy, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        return None
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        if own:
            shutil.rmtree(cache, ignore_errors=True)


def mutant_cache(warm, path):
    """A numba cache dir for one mutant of ``path``: a copy of the baseline's warm cache without
    the mutated module's entries, or an empty one when ``path`` is the shared helper module
    (``_common``: its ``inline="always"`` helpers are compiled into the other modules' cached
    kernels, whose cache entries are keyed on their own files only)."""
    fresh = Path(tempfile.mkdtemp(prefix="numba-cache-"))
    stem = Path(path).stem
    if stem != "_common":
        for f in Path(warm).rglob("*"):
            if f.is_file() and not f.name.startswith(stem + "."):
                dest = fresh / f.relative_to(warm)
                dest.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(f, dest)
    return fresh


def run_module(key, path, tests, copy, *, sample, seed, timeout, k=None, only=None):
    """Outcomes (list) for one module; [] when the baseline fails."""
    target = copy / path
    original = target.read_text()
    ms = mutants(original, FUNCTIONS.get(key), PRESENTATION.get(key, ()))
    if only is not None:
        ms = [m for m in ms if m.index in only]
    elif sample and len(ms) > sample:
        ms = sorted(random.Random(seed).sample(ms, sample), key=lambda m: m.index)
    warm = Path(tempfile.mkdtemp(prefix="numba-warm-"))
    try:
        return _run_mutants(key, path, tests, copy, ms, original, target, warm, timeout=timeout, k=k)
    finally:
        shutil.rmtree(warm, ignore_errors=True)


def _run_mutants(key, path, tests, copy, ms, original, target, warm, *, timeout, k):
    run_tests(copy, tests, timeout=timeout * 10, k=k, cache=warm)  # compiles and fills the cache
    t0 = time.time()
    cache = mutant_cache(warm, path)
    try:
        rc = run_tests(copy, tests, timeout=timeout * 3, k=k, cache=cache)
    finally:
        shutil.rmtree(cache, ignore_errors=True)
    base = time.time() - t0
    print(f"[{key}] {path}: {len(mutants(original, FUNCTIONS.get(key), PRESENTATION.get(key, ())))} mutants, running {len(ms)}; baseline rc={rc} ({base:.1f} s)",
          flush=True)
    if rc != 0:
        print(f"[{key}] baseline does not pass; skipped", flush=True)
        return []
    out = []
    for m in ms:
        t0 = time.time()
        cache = mutant_cache(warm, path)
        try:
            target.write_text(apply(original, m))
            rc = run_tests(copy, tests, timeout=max(timeout, 3 * base), k=k, cache=cache)
        finally:
            target.write_text(original)
            shutil.rmtree(cache, ignore_errors=True)
        status = "timeout" if rc is None else "survived" if rc == 0 else "killed"
        o = Outcome(key, m.index, m.line, f"{m.description}: {original[m.start:m.end]!r} → {m.text!r}", status,
                    round(time.time() - t0, 1))
        out.append(o)
        print(f"  #{m.index:<4d} line {m.line:<4d} {status:8s} {o.seconds:6.1f} s  {o.description[:150]}", flush=True)
    killed = sum(o.status != "survived" for o in out)
    print(f"[{key}] killed {killed}/{len(out)}" + (f" ({100 * killed / len(out):.0f} %)" if out else ""), flush=True)
    return out


def _terminate(signum, frame):
    raise KeyboardInterrupt


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--module", action="append", help=f"configured module key, or 'all': {', '.join(MODULES)}")
    ap.add_argument("--file", help="any module file (with --tests)")
    ap.add_argument("--tests", nargs="+", help="pytest arguments for --file (or to override a module's selection)")
    ap.add_argument("-k", help="pytest -k expression")
    ap.add_argument("--sample", type=int, default=0, help="run a random sample of this many mutants per module")
    ap.add_argument("--seed", type=int, default=17)
    ap.add_argument("--only", type=int, nargs="+", help="run only these mutant indices")
    ap.add_argument("--timeout", type=float, default=120.0, help="seconds per mutant (at least 3× the baseline)")
    ap.add_argument("--list", action="store_true", help="list the mutants and exit")
    ap.add_argument("--json", help="write all outcomes to this file")
    a = ap.parse_args(argv)

    jobs = []
    if a.file:
        if not a.tests:
            ap.error("--file needs --tests")
        jobs.append((Path(a.file).stem, a.file, a.tests))
    for key in a.module or []:
        for kk in (MODULES if key == "all" else [key]):
            if kk not in MODULES:
                ap.error(f"--module {kk!r}: not one of {', '.join(MODULES)}")
            path, tests = MODULES[kk]
            jobs.append((kk, path, a.tests or tests))
    if not jobs:
        ap.error("give --module or --file")
    if a.list:
        for key, path, _ in jobs:
            src = (ROOT / path).read_text()
            for m in mutants(src, FUNCTIONS.get(key), PRESENTATION.get(key, ())):
                print(f"{key} #{m.index} line {m.line}: {m.description}: {src[m.start:m.end]!r} → {m.text!r}")
        return 0

    signal.signal(signal.SIGTERM, _terminate)
    results = []
    with tempfile.TemporaryDirectory(prefix="mutate-") as tmp:
        copy = Path(tmp)
        copy_tree(copy)
        try:
            for key, path, tests in jobs:
                results += run_module(key, path, tests, copy, sample=a.sample, seed=a.seed, timeout=a.timeout,
                                      k=a.k, only=set(a.only) if a.only else None)
        except KeyboardInterrupt:
            print("interrupted; the copy is removed, the checkout was never changed", file=sys.stderr)
            return 130
        finally:
            if a.json:
                Path(a.json).write_text(json.dumps([asdict(o) for o in results], indent=1, ensure_ascii=False))
    for key in dict.fromkeys(o.module for o in results):
        rows = [o for o in results if o.module == key]
        killed = sum(o.status != "survived" for o in rows)
        print(f"{key:18s} {killed:4d}/{len(rows):<4d} killed ({100 * killed / len(rows):.0f} %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
