"""Occupant library: the person on the seat, one model per module.

``OCCUPANTS`` names every model: ``rigid`` (a point mass welded to the pan) and the
published lumped seated-human models (:class:`~sms_mj.occupants._base.OccupantModel`).
:func:`fragment_for` gives the structure-file tables that put a model on a seat (both
solvers read them); ``DEFAULT`` is the published model that ``case-study`` prints beside the
rigid one, ``bench/sweep_throughput.py`` measures and the sweeps take where they name no
occupant (``sms_mj.sweep.spec.SWEEP_OCCUPANT``).
"""
from __future__ import annotations

from typing import Any, Literal, get_args

from sms_mj.errors import InputError
from sms_mj.occupants import boileau_rakheja, rigid
from sms_mj.occupants._base import OccupantModel, fragment, node

#: the occupant names: ``rigid``, then every published model (the keys of ``PUBLISHED``)
OccupantName = Literal["rigid", "boileau-rakheja"]
PUBLISHED: dict[str, OccupantModel] = {boileau_rakheja.MODEL.name: boileau_rakheja.MODEL}
OCCUPANTS: tuple[OccupantName, ...] = get_args(OccupantName)
assert OCCUPANTS == ("rigid", *PUBLISHED), "OccupantName must name rigid and the published models"
DEFAULT = boileau_rakheja.MODEL.name

__all__ = ["OCCUPANTS", "PUBLISHED", "DEFAULT", "OccupantModel", "OccupantName", "get", "check", "describe",
           "fragment", "node"]


def check(name: str, *, equipment_kg: float | None = None, belted: bool | None = None) -> None:
    """InputError for an unknown occupant, negative or oversized equipment, or a belt on an
    occupant that cannot wear one, naming the parameter and what is accepted."""
    import math

    if not isinstance(name, str) or name not in OCCUPANTS:
        raise InputError(f"occupant {name!r} is unknown: accepted {', '.join(OCCUPANTS)}")
    if equipment_kg is not None:
        if isinstance(equipment_kg, bool) or not isinstance(equipment_kg, (int, float)) or not math.isfinite(equipment_kg) \
                or not 0.0 <= equipment_kg <= 60.0:
            raise InputError(f"equipment_kg {equipment_kg!r}: must be a number 0–60 kg")
    if belted and name == "rigid":
        raise InputError("belted: the rigid occupant is welded to the pan and cannot be belted; "
                         f"use a segmented occupant ({', '.join(PUBLISHED)})")
    if belted and PUBLISHED[name].belt is None:
        raise InputError(f"belted: occupant {name!r} has no belt; accepted with "
                         f"{', '.join(n for n, m in PUBLISHED.items() if m.belt is not None)}")


def get(name: OccupantName) -> OccupantModel:
    """The published model ``name`` (InputError for ``rigid`` or an unknown name)."""
    check(name)
    if name not in PUBLISHED:
        raise InputError(f"occupant {name!r} has no segments: accepted {', '.join(PUBLISHED)}")
    return PUBLISHED[name]


def describe(name: OccupantName) -> dict[str, Any]:
    """{name, segments, source} of an occupant (``sms-mj occupant --list``)."""
    check(name)
    if name == "rigid":
        return {"name": "rigid", "segments": list(rigid.SEGMENTS), "source": rigid.SOURCE, "title": rigid.TITLE}
    m = PUBLISHED[name]
    return {"name": m.name, "segments": list(m.segments), "source": m.source, "title": m.title,
            "identified_kg": m.identified_kg}
