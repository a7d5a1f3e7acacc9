"""Registry of the ready-made models, built from parameters."""
from .base import Element, SeatModel
from .drop import build_drop
from .linkage_f3 import build_linkage_f3
from .sdof import build_sdof

MODELS = {"sdof": build_sdof, "drop": build_drop, "linkage-f3": build_linkage_f3}


def build(name, **params):
    """Build a registered model by name with parameter overrides (SI units)."""
    if name not in MODELS:
        raise ValueError(f"unknown model {name!r}: accepted {sorted(MODELS)}")
    return MODELS[name](**params)


__all__ = ["MODELS", "build", "Element", "SeatModel"]
