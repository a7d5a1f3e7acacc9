"""fem_reference is the independent check: it must not import mujoco or sms_mj."""
import ast
import subprocess
import sys
from pathlib import Path

import fem_reference

ROOT = Path(fem_reference.__file__).parent


def test_no_forbidden_imports_in_source():
    for path in ROOT.rglob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0:
                names = [node.module or ""]
            for n in names:
                assert n.split(".")[0] not in ("mujoco", "sms_mj"), f"{path.name} imports {n}"


def test_runs_with_mujoco_and_sms_mj_unimportable():
    code = ("import sys; sys.modules['mujoco'] = None; sys.modules['sms_mj'] = None\n"
            "from fem_reference import validation\n"
            "rows = validation.CASES['leaf-springs']()\n"
            "assert all(r['passed'] for r in rows)\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
