"""The MjSpec builder of a structure's body tree: bodies, hinges, slides, sites, inertias,
visual geoms and the loop-closure equalities (see :mod:`sms_mj.models.from_structure`)."""
from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from sms_mj.elements import NUSER_TENDON
from sms_mj.models.base import CAPSULE, HINGE, SLIDE, SPHERE, SeatModel, inertial, visual_geom

if TYPE_CHECKING:
    from fem_reference.structure import Structure
    from sms_mj.models.from_structure.members import Members
    from sms_mj.models.from_structure.tree import Closure, Tree


def builder(s: Structure, mb_info: Members, tree: Tree, seat_node: str) -> Callable[[Any, SeatModel], None]:
    """``build(spec, model)`` that adds the tree of structure ``s`` to an MjSpec."""
    nodes, X = s.node_names, s.X
    deck, mass_at, total_mass, axial = mb_info.deck, mb_info.mass_at, mb_info.total_mass, mb_info.axial
    hinge_armature, axial_armature = mb_info.armature
    bodies, closures, owner, rot, mass_body, slides = (tree.bodies, tree.closures, tree.owner, tree.rot,
                                                      tree.mass_body, tree.slides)
    scale = float(np.max(np.abs(X))) or 1.0

    def build(spec: mujoco.MjSpec, model: SeatModel) -> None:
        world = spec.worldbody
        made: dict[str | None, Any] = {None: world}  # body name (None: the world) → its MjsBody
        origin: dict[str | None, np.ndarray] = {None: np.zeros(2)}
        for i in deck:
            world.add_site(name=nodes[i], pos=[X[i, 0], 0.0, X[i, 1]])
        for bd in bodies:
            nm, par = bd["name"], bd["parent"]
            pb = made[par]
            o = bd["origin"]
            rel = o - origin[par]
            body = pb.add_body(name=nm, pos=[rel[0], 0.0, rel[1]])
            if bd["stiffness"] is not None:
                # the armature goes on the beam hinges (stiffness > 0) only, not on the pins
                arm = hinge_armature if bd["stiffness"] > 0 else 0.0
                body.add_joint(name=f"hinge_{nm}", type=HINGE, axis=[0, -1, 0], stiffness=float(bd["stiffness"]),
                               armature=arm)
            d = bd["tip"] - o
            if nm == axial[0]:  # the loop's axial give, along the segment (it turns with the hinge)
                u = d / np.linalg.norm(d)
                body.add_joint(name=f"axial_{nm}", type=SLIDE, axis=[u[0], 0.0, u[1]], stiffness=axial[1],
                               armature=axial_armature)
            pts = [(mass_at[j], X[j] - o) for j, bb in mass_body.items() if bb == nm and mass_at.get(j, 0.0) > 0]
            _body_inertial(body, pts, bd.get("j_rot", 0.0), total_mass)
            visual_geom(body, CAPSULE, [0.004 * scale], fromto=[0, 0, 0, d[0], 0, d[1]])
            end = bd["end"]
            if end is not None and owner.get(end) == nm:
                body.add_site(name=nodes[end], pos=[d[0], 0.0, d[1]])
                if nodes[end] == seat_node:
                    visual_geom(body, SPHERE, [0.01 * scale], pos=[d[0], 0, d[1]], rgba=(0.8, 0.3, 0.3, 1))
            body.add_site(name=f"{nm}_end", pos=[d[0], 0.0, d[1]])
            made[nm] = body
            origin[nm] = o
        for i, axis in slides:
            body = world.add_body(name=f"rail_{nodes[i]}", pos=[X[i, 0], 0.0, X[i, 1]])
            body.add_joint(name=f"slide_{nodes[i]}", type=SLIDE, axis=axis)
            inertial(body, max(mass_at.get(i, 0.0), 1e-6 * total_mass))
            body.add_site(name=nodes[i], pos=[0.0, 0.0, 0.0])
            visual_geom(body, SPHERE, [0.02 * scale], pos=[0, 0, 0], rgba=(0.8, 0.3, 0.3, 1))
        _add_closures(spec, closures, nodes, X, owner, rot, origin)

    return build


def _body_inertial(body: mujoco.MjsBody, pts: list[tuple[float, np.ndarray]], j_rot: float,
                   total_mass: float) -> None:
    """Point masses [(kg, position rel. to the body origin)] plus a rotary inertia j_rot; a body
    without mass gets 1e-6 of the structure's ``total_mass``."""
    mt = sum(m for m, _ in pts)
    if mt <= 0:
        inertial(body, 1e-6 * total_mass, inertia=[max(j_rot, 1e-12)] * 3)
        return
    com = np.asarray(sum(m * p for m, p in pts)) / mt
    iyy = sum(m * float(np.sum((p - com) ** 2)) for m, p in pts) + j_rot
    inertial(body, mt, pos=[com[0], 0.0, com[1]], inertia=[max(iyy, 1e-6 * mt)] * 3)


def _add_closures(spec: mujoco.MjSpec, closures: list[Closure], nodes: list[str], X: np.ndarray,
                  owner: dict[int, str | None], rot: dict[int, tuple[str | None] | None],
                  origin: dict[str | None, np.ndarray]) -> None:
    """The loop-closure equalities: a link's fixed-length tendon, a closing beam's weld or point
    constraint (``origin``: each body's origin in the plane, m)."""
    for kind, nm, a, b in closures:
        if kind == "tendon":
            t = spec.add_tendon(name=f"link_{nm}")
            t.wrap_site(nodes[a])
            t.wrap_site(nodes[b])
            t.userdata = [0.0] * NUSER_TENDON  # law 0: no passive force, a pure constraint
            eq = spec.add_equality(name=f"closure_{nm}", type=mujoco.mjtEq.mjEQ_TENDON, name1=f"link_{nm}",
                                   objtype=mujoco.mjtObj.mjOBJ_TENDON)
            eq.data[0:5] = [0.0, 0.0, 0.0, 0.0, 0.0]  # length stays at its reference (the link's length)
            continue
        if kind == "weld":
            carrier = rot[b]
            assert carrier is not None  # a weld closes where a body carries the rotation (tree.grow)
            other = carrier[0]
        else:
            other = owner[b]
        o_b = X[b] - origin[nm]
        typ = mujoco.mjtEq.mjEQ_CONNECT if kind == "connect" else mujoco.mjtEq.mjEQ_WELD
        eq = spec.add_equality(name=f"closure_{nm}", type=typ, name1=nm,
                               name2=other if other is not None else "world", objtype=mujoco.mjtObj.mjOBJ_BODY)
        eq.data[:] = 0.0  # weld: relative pose from the reference configuration (qpos0)
        if kind == "connect":
            eq.data[0:3] = [o_b[0], 0.0, o_b[1]]
        else:
            eq.data[10] = 1.0  # torquescale
