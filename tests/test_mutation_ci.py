"""CI's fixed mutant sample (``tools/mutation-ci.toml``, run by ``.ci/run``) still names
mutants that exist, at least one in each module the mutation goal names, and each entry's
tests exist: an edit that removes a listed line fails here, before CI runs the mutants."""
import importlib.util
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SCORED = {"results", "adaptive", "timestep", "seastate", "gas_spring", "excitation", "occupant", "criteria"}


def _driver():
    spec = importlib.util.spec_from_file_location("mutation_driver", ROOT / "tools" / "mutation.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod  # its dataclasses look their module up there
    spec.loader.exec_module(mod)
    return mod


def test_every_listed_mutant_exists_and_every_scored_module_has_one():
    mu = _driver()
    entries = tomllib.loads((ROOT / "tools" / "mutation-ci.toml").read_text())["mutant"]
    chosen, tests, stale = mu.ci_sample(entries)
    assert not stale, stale
    assert SCORED <= set(chosen), SCORED - set(chosen)
    assert sum(len(v) for v in chosen.values()) == len(entries)
    for sel in (t for per in tests.values() for ts in per.values() for t in ts):
        assert (ROOT / sel.split("::")[0]).exists(), sel


def test_a_line_that_is_gone_is_reported_with_what_to_do():
    mu = _driver()
    _, _, stale = mu.ci_sample([{"module": "results", "operator": "NumberReplacer", "line": "x = 1  # not in the file"}])
    assert len(stale) == 1 and "no such mutant" in stale[0] and "tools/mutation.py list --module results" in stale[0]
