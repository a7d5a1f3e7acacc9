"""A MuJoCo seat model compiled from a structure file — the same file the FEM solves.

Mapping (FEM plane (x, y) → MuJoCo (x, z); a FEM rotation counter-clockwise = a hinge about −y):

* deck nodes (u and v fixed): sites on the world body;
* rigid links (``bar``, ``bar-linear``): a spanning tree from the deck nodes, each link a body
  hinged at its first reached node; a link that closes a loop is a fixed-length tendon held by a
  tendon equality (a massless two-force member);
* springs, bottoming, legacy and gas springs, contacts, dampers: tendons between their nodes'
  sites with the same laws (:mod:`sms_mj.elements`) in the native passive callback;
* rails: a node with exactly one of u, v fixed that no link touches: a body on a slide joint;
* beams (leaf springs), the rigid finite element method: each element's bending compliance in a
  hinge EI/ℓ at its midpoint, rigid pieces from midpoint to midpoint (guided-beam stiffness error
  1/n², cantilever −1/(4n²), against eq. C.17); ``[seat.mujoco]`` ``rigid``, ``hinge_factor``,
  ``axial_element``/``axial_k`` weld, scale and give one segment an axial slide;
* masses: each ``[[mass]]`` on the body that owns its node, element masses half on each node,
  beams' ρAℓ/2 at each end plus each segment's ρAℓ·ℓ²/12; massless links 1e-6 of the total;
* loads: at the owning body's centre of mass, which must be the load's node.

Assumptions: links rigid (the FEM resolves them elastically); loop closures are constraints.
Departure: the FEM's ``damper-linear`` becomes the exact damper (the tendon Jacobian carries the
geometry).
Refused (InputError naming the element or node): rotations fixed away from the deck, loads off
the centre of mass, moment loads.  Units: SI.  Details and reasons: docs/models.md, "Structure
compiler".
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

from sms_mj.errors import InputError
from sms_mj.models.base import SeatModel
from sms_mj.models.from_structure.build import builder
from sms_mj.models.from_structure.members import BEAMS, LAW_KEYS, LAWS, LINKS, read_members
from sms_mj.models.from_structure.tree import grow

if TYPE_CHECKING:
    from fem_reference.structure import Structure

__all__ = ["seat_from_structure", "LAWS", "LINKS", "BEAMS", "LAW_KEYS"]


def seat_from_structure(s: Structure, *, seat_node: str | None = None, name: str | None = None) -> SeatModel:
    """SeatModel for structure ``s`` (:class:`fem_reference.structure.Structure`); the seat
    acceleration is measured at node ``seat_node`` (default: the file's ``[seat] seat_node``)."""
    where = s.path
    if seat_node is None:
        seat_node = (s.seat or {}).get("seat_node")
        if seat_node is None:
            raise InputError(f"{where}: no seat node (a [seat] table with seat_node = \"...\")")
    mb_info = read_members(s, seat_node)
    tree = grow(s, mb_info)
    bodies, slides = tree.bodies, tree.slides
    build = builder(s, mb_info, tree, seat_node)
    hinge_bodies = [bd for bd in bodies if bd["stiffness"] is not None]
    if hinge_bodies:
        angle_joint = f"hinge_{hinge_bodies[0]['name']}"
        d0 = hinge_bodies[0]["tip"] - hinge_bodies[0]["origin"]
        angle_offset = math.atan2(d0[1], d0[0])
    else:
        angle_joint, angle_offset = None, 0.0
    if not bodies and not slides:
        raise InputError(f"{where}: nothing moves (no link and no rail carriage)")
    return SeatModel(name or s.name, {"structure": s.path}, build, mb_info.tendons, seat_node, loads=tree.loads, gravity=s.gravity,
                     main_spring=(s.seat or {}).get("spring"),
                     angle_joint=angle_joint, angle_offset=angle_offset,
                     description=f"compiled from {s.path}", structure=s, occupant=occupant_roles(s))


def occupant_roles(s: Structure) -> dict[str, Any] | None:
    """The occupant of structure ``s`` for the run's outputs (:attr:`SeatModel.occupant`), or
    None without one: a segmented occupant's pelvis and head sites, contact, belt and lumbar
    elements (named by :func:`sms_mj.occupants.fragment`), and its linear links' springs
    (``links``: the large step's LINEAR_HOT, :mod:`sms_mj.engine.timestep`); a rigid one's are
    the seat's."""
    seat: dict[str, Any] = s.seat or {}
    kg = float(seat.get("occupant_kg") or 0.0) + float(seat.get("equipment_kg") or 0.0)
    if kg <= 0:
        return None
    if not seat.get("occupant_nodes"):
        return {"name": "rigid", "mass_kg": kg, "pelvis": None, "head": None, "contact": None, "belt": None,
                "lumbar": [], "links": []}
    from sms_mj import occupants

    name = seat.get("occupant")
    model = occupants.PUBLISHED.get(name) if name is not None else None
    if model is None:
        raise InputError(f"{s.path}, [seat] occupant: {name!r} is not a segmented occupant of this release; "
                         f"accepted {', '.join(occupants.PUBLISHED)}")
    names = {nm for g in s.groups for nm in g.names}
    lumbar = [nm for nm in (f"occupant_{model.lumbar}", f"occupant_{model.lumbar}_damper") if nm in names]
    head = occupants.node(model.head)
    roles: dict[str, Any] = {"name": model.name, "mass_kg": kg, "pelvis": occupants.node(model.pelvis),
             "head": head if head in s.node_names else None, "contact": f"occupant_{model.contact.name}",
             "belt": "occupant_belt" if "occupant_belt" in names else None, "lumbar": lumbar,
             "links": [nm for lk in model.links if not lk.contact and (nm := f"occupant_{lk.name}") in names]}
    # the pelvis and its contact are what every output reads; a file without a head or a
    # lumbar link reports those as null
    missing = [x for x in (roles["pelvis"],) if x not in s.node_names]
    missing += [x for x in (roles["contact"],) if x not in names]
    if missing:
        raise InputError(f"{s.path}, [seat] occupant {name!r}: the file lacks {', '.join(missing)}, which that "
                         "model's occupant has (write it with sms_mj.occupants.fragment)")
    return roles
