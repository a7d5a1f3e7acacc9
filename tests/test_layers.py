"""The package's layers (``docs/architecture.md``, "Layers"): every import in ``sms_mj``, at
module level or inside a function, goes down the table or stays within its unit; only the
imports under ``if TYPE_CHECKING:`` (annotations, never run) are exempt.

Independent of the code it checks: the source is parsed (``ast``), nothing is imported."""
import ast
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1] / "sms_mj"

# rank of each unit (a top-level module or subpackage of sms_mj): an import must reach a lower
# rank, its own unit, or a unit of its own group (the units that call each other by design);
# two units of one rank outside a group do not import each other
RANK = {
    "sms_mj": 0, "errors": 0, "_jit": 0, "_kernels": 0, "signal": 0, "records": 0,  # the base: numpy (numba where compiled)
    "elements": 1,  # the force laws
    # siblings, none imports another: MuJoCo (the deck, the native callback, stepping, results),
    # the occupant library, the injury metrics (on records), the sea states and pulses
    "engine": 2, "occupants": 2, "injury": 2, "waves": 2,
    "models": 3, "seats": 3,  # model descriptions and the seat library
    "recording": 4,  # rerun traces
    "studies": 5, "sweep": 5, "api": 5,  # workflows and the Python front door
    "cli": 6, "__main__": 7,
}
GROUPS = ({"models", "seats"}, {"studies", "sweep", "api"})
FEM_ALLOWED = {"seats", "models", "studies", "recording"}  # fem_reference: the structure files and the FEM runs
FEM_CLI = {"fem_reference.errors"}  # the CLI maps the FEM's error types to exit codes, and runs no FEM code
HEAVY_IN_ENGINE = ("scipy.signal", "scipy.stats", "matplotlib", "rerun", "dask", "pyarrow")


def _unit(path: Path) -> str:
    rel = path.relative_to(ROOT)
    return "sms_mj" if rel.parts == ("__init__.py",) else rel.parts[0].removesuffix(".py")


def _imports(tree: ast.AST):
    """(module name, line) of every import, leaving out the bodies of ``if TYPE_CHECKING:``."""
    skip = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING":
            skip |= {id(n) for b in node.body for n in ast.walk(b)}
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        if isinstance(node, ast.Import):
            yield from ((a.name, node.lineno) for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            if node.module == "sms_mj":  # from sms_mj import G, io, ...: each name may be a unit
                yield from ((f"sms_mj.{a.name}" if a.name in RANK else "sms_mj", node.lineno) for a in node.names)
            else:
                yield node.module, node.lineno


def _target(name: str) -> str | None:
    parts = name.split(".")
    if parts[0] != "sms_mj":
        return None
    return "sms_mj" if len(parts) == 1 else parts[1]


def _violations():
    out = []
    for path in sorted(ROOT.rglob("*.py")):
        unit = _unit(path)
        for name, line in _imports(ast.parse(path.read_text(), str(path))):
            where = f"{path.relative_to(ROOT.parent)}:{line} imports {name}"
            if name.split(".")[0] == "fem_reference":
                if unit == "cli" and name not in FEM_CLI:
                    out.append(f"{where}: the CLI runs no FEM code (call sms_mj.studies or the API)")
                elif unit not in FEM_ALLOWED | {"cli"}:
                    out.append(f"{where}: only {sorted(FEM_ALLOWED)} reach the FEM")
                continue
            if unit == "engine" and name.startswith(HEAVY_IN_ENGINE):
                out.append(f"{where}: the engine loads none of {HEAVY_IN_ENGINE}")
            t = _target(name)
            if t is None or t == unit:
                continue
            if t not in RANK:
                out.append(f"{where}: unit {t!r} is not in the layer table")
            elif RANK[t] >= RANK[unit] and not any({t, unit} <= g for g in GROUPS) and not (RANK[t] == RANK[unit] == 0):
                out.append(f"{where}: {unit} (layer {RANK[unit]}) may not import {t} (layer {RANK[t]})")
    return out


def test_every_unit_is_in_the_table():
    units = {_unit(p) for p in ROOT.rglob("*.py")}
    assert units <= set(RANK), sorted(units - set(RANK))


def test_imports_go_down_the_layers():
    assert _violations() == []


@pytest.mark.parametrize("code, unit, bad", [
    ("from sms_mj.injury.conventions import peak_signal", "engine", True),
    ("import sms_mj.sweep", "injury", True),
    ("from sms_mj import sweep", "waves", True),
    ("import fem_reference.assembly", "cli", True),
    ("from sms_mj.signal import lowpass", "engine", False),
    ("if TYPE_CHECKING:\n    from sms_mj.models.base import SeatModel", "engine", False),
    ("def f():\n    from sms_mj.api import simulate", "engine", True),
])
def test_the_checker_sees_a_planted_import(tmp_path, monkeypatch, code, unit, bad):
    """The checker itself: a planted upward import (at module level or in a function) is found,
    a downward or TYPE_CHECKING one is not."""
    pkg = tmp_path / "sms_mj"
    (pkg / unit).mkdir(parents=True)
    (pkg / unit / "planted.py").write_text(code + "\n")
    monkeypatch.setattr(sys.modules[__name__], "ROOT", pkg)
    assert bool(_violations()) is bad
