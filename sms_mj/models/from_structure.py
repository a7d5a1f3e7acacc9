"""A MuJoCo seat model compiled from a structure file — the same file the FEM solves.

Mapping (FEM plane (x, y) → MuJoCo (x, z); a FEM rotation counter-clockwise = a hinge about
−y):

* deck nodes: the structure's nodes with u and v fixed; they belong to the deck (world) body;
* rigid links: every ``bar`` / ``bar-linear`` element (stiff members the FEM resolves
  elastically, MuJoCo treats as rigid).  A spanning tree is grown from the deck nodes: each
  link becomes a body hinged at its first reached node (child of the body that owns that
  node, or of the world); a link that closes a loop becomes a fixed-length tendon between the
  sites of its two nodes held by a tendon equality (the loop closure: a massless two-force
  member, with the constraint's effective mass that of the bodies it joins — a tiny closure
  body on a point constraint would make the constraint soft);
* spring, bottoming spring, legacy spring, gas spring and dampers: tendons between the sites
  of their two nodes, with the same laws (``sms_mj.elements``) in the native passive callback;
  the FEM's ``damper-linear`` becomes the exact damper (MuJoCo's tendon Jacobian carries the
  geometry);
* masses: each ``[[mass]]`` goes to the body that owns its node (bodies' inertias are those
  point masses about their centre); links without mass get 1e-6 of the structure's mass;
* loads: a ``[[load]]`` force is applied at the owning body's centre of mass, so its node must
  be that centre (true when the node carries the body's only point mass); moments are refused.

* rails: a node with exactly one of u, v fixed that no link touches is a carriage on a
  straight rail: a body on a slide joint along the free direction (seats D/E);
* element masses (the ``mass`` property of springs and dampers) are lumped half on each node,
  as the FEM lumps them.

* beams (leaf springs), the rigid finite element method: each ``beam`` / ``beam-linear`` /
  ``beam-corotational`` element of length ℓ concentrates its bending compliance in a hinge
  of stiffness EI/ℓ at its midpoint; the rigid pieces run from midpoint to midpoint, the
  first and last half-elements rigidly fixed to whatever carries the rotation at the
  element's end nodes (another beam, a clamped deck node with θ fixed, a frame beam).
  Masses are the FEM's lumped ones (ρAℓ/2 at each end node), plus each segment's rotary
  inertia ρAℓ·ℓ²/12 (which the lumped FEM mass lacks; it vanishes as ℓ²).  The guided-beam stiffness
  error is 1/n² for n elements (cantilever: −1/(4n²)); a test measures the order against
  eq. C.17.  ``[seat] hinge_factor`` scales every hinge (seat B: the correction that makes
  its chain's linear stiffness exact, :mod:`sms_mj.seats.leaf`); ``[seat] axial_element`` /
  ``axial_k`` give one segment an axial slide (a closed leaf loop's axial give).  Beams named in ``[seat] rigid`` get no hinge (welded); where a beam meets a bar
  it is pinned.  A beam that closes a loop closes at its end node with a weld (rotation
  continuous there) or a point constraint (pinned); it carries its half-mass at that node,
  as a massless closing body would make the constraint soft.

Restrictions (refused with a message naming the element or node): rotations fixed at nodes
away from the deck, loads off the centre of mass, moment loads.
"""
from __future__ import annotations

import math

import mujoco
import numpy as np

from ..errors import InputError
from ..native import NUSER_TENDON
from .base import CAPSULE, HINGE, SLIDE, SPHERE, Element, SeatModel, inertial, visual_geom

LAWS = {"spring": "linear_spring", "spring-bottoming": "bottoming_spring", "spring-legacy": "legacy_bottoming",
        "gas-spring": "gas_spring", "damper": "damper", "damper-linear": "damper"}
LINKS = ("bar", "bar-linear")
BEAMS = ("beam", "beam-linear", "beam-corotational")
LAW_KEYS = {
    "linear_spring": ("k", "L0"),
    "bottoming_spring": ("k0", "L0", "L_min", "L_max", "delta_min", "delta_max", "k_min", "k_max"),
    "legacy_bottoming": ("k0", "L0", "L_min", "L_max", "factor"),
    "gas_spring": ("p0", "A0", "stroke", "gamma", "delta", "k_stop", "L_pr", "L_br", "delta_stop", "k_series", "L_series"),
    "damper": ("c",),
}


def seat_from_structure(s, *, seat_node, name=None):
    """SeatModel for structure ``s`` (:class:`fem_reference.structure.Structure`); the seat
    acceleration is measured at node ``seat_node``."""
    where = s.path
    nodes = s.node_names
    if seat_node not in nodes:
        raise InputError(f"{where}: seat node {seat_node!r} is not a node ({', '.join(nodes)})")
    deck = {i for i in range(len(nodes)) if s.fixed[i, 0] and s.fixed[i, 1]}
    if not deck:
        raise InputError(f"{where}: no deck node (a node with u and v fixed)")
    X = s.X
    rigid = set((s.seat or {}).get("rigid", []))
    hinge_factor = float((s.seat or {}).get("hinge_factor", 1.0))
    axial = ((s.seat or {}).get("axial_element"), float((s.seat or {}).get("axial_k", 0.0)))
    if axial[0] is not None and axial[0] in rigid:
        raise InputError(f"{where}: [seat] axial_element {axial[0]!r} is a rigid beam")
    members, tendons = [], []  # members: dict(name, a, b, kind 'bar'|'beam', m, half)
    for g in s.groups:
        for k, nm in enumerate(g.names):
            a, b = (int(x) for x in g.nodes[k])
            ell = float(np.linalg.norm(X[b] - X[a]))
            rho = float(g.params.get("rho", np.zeros(len(g.names)))[k])
            if g.type in LINKS or g.type in BEAMS:
                beam = g.type in BEAMS
                half = (0.0 if (not beam or nm in rigid) else
                        ell / (2.0 * hinge_factor * float(g.params["E"][k] * g.params["I"][k])))
                members.append({"name": nm, "a": a, "b": b, "beam": beam, "m": rho * float(g.params["A"][k]) * ell,
                                "half": half, "ell": ell})
            elif g.type in LAWS:
                law = LAWS[g.type]
                p = {key: float(g.params[key][k]) for key in LAW_KEYS[law]}
                tendons.append(Element(nm, law, p, nodes[a], nodes[b]))
            else:
                raise InputError(f"{where}: element {nm!r} of type {g.type!r} has no MuJoCo counterpart yet "
                                 f"(links: {', '.join(LINKS + BEAMS)}; tendons: {', '.join(LAWS)})")
    unknown = rigid - {mb["name"] for mb in members if mb["beam"]}
    if unknown:
        raise InputError(f"{where}: [seat] rigid names {sorted(unknown)[0]!r}, which is not a beam element")
    for i in range(len(nodes)):
        if s.fixed[i, 2] and i not in deck and any(i in (mb["a"], mb["b"]) for mb in members):
            raise InputError(f"{where}: node {nodes[i]!r} fixes its rotation away from the deck; the compiler "
                             "clamps rotations only at deck nodes")
    if np.any(s.loads[:, 2] != 0):
        raise InputError(f"{where}: moment loads are not supported by the MuJoCo compiler yet")
    mass_at = {}
    for j, m in zip(s.masses["node"], s.masses["m"]):
        mass_at[int(j)] = mass_at.get(int(j), 0.0) + float(m)
    for g in s.groups:
        if "mass" in g.params and g.type in LAWS:
            for k in range(len(g.names)):
                for j in g.nodes[k]:
                    mass_at[int(j)] = mass_at.get(int(j), 0.0) + 0.5 * float(g.params["mass"][k])
    total_mass = float(sum(mass_at.values()) + sum(mb["m"] for mb in members)) or 1.0

    # beams' lumped masses (the FEM's): ρAℓ/2 at each end node
    for mb in members:
        if mb["beam"] and mb["m"] > 0:
            for j in (mb["a"], mb["b"]):
                mass_at[j] = mass_at.get(j, 0.0) + 0.5 * mb["m"]

    # spanning tree from the deck nodes
    owner = {i: None for i in deck}  # node → owning body name (None: world)
    # node → (body that carries the rotation there,); None: pinned (a bar or a free support)
    rot = {i: ((None,) if s.fixed[i, 2] else None) for i in deck}
    bodies, closures = [], []  # bodies: dict(name, origin (2,), tip (2,), end node|None, parent, stiffness)
    mass_body = {}  # node → body that carries its point masses
    pending = list(members)

    def attach(mb, start, end, *, closing=False):
        nm = mb["name"]
        if not mb["beam"]:
            bodies.append({"name": nm, "origin": X[start], "tip": X[end], "end": end, "parent": owner[start],
                           "stiffness": 0.0})
            owner[end] = nm
            mass_body.setdefault(end, nm)
            rot.setdefault(end, None)
            return
        mid = 0.5 * (X[start] + X[end])
        k_mid = None if mb["half"] == 0.0 else 0.5 / mb["half"]  # EI/ℓ at the element's midpoint
        if rot.get(start) is not None:
            parent = rot[start][0]  # the first half of the element is part of that body
        else:
            bodies.append({"name": f"{nm}_a", "origin": X[start], "tip": mid, "end": None, "parent": owner[start],
                           "stiffness": 0.0})
            parent = f"{nm}_a"
            rot[start] = (parent,)
        # the segment's own rotary inertia (ρAℓ·ℓ²/12): the lumped node masses have none, and a body
        # pinned at its one massive node would have no inertia against its hinge spring
        bodies.append({"name": nm, "origin": mid, "tip": X[end], "end": None if closing else end, "parent": parent,
                       "stiffness": k_mid, "j_rot": mb["m"] * mb["ell"] ** 2 / 12.0})
        if not closing:
            owner[end] = nm
            mass_body.setdefault(end, nm)
            rot.setdefault(end, (nm,))

    while pending:
        progress = False
        for mb in list(pending):
            a, b = mb["a"], mb["b"]
            if a in owner and b in owner:
                if not mb["beam"]:
                    if mb["m"] > 0:
                        raise InputError(f"{where}: link {mb['name']!r} closes a loop and has mass; give it rho = 0 "
                                         "and put its mass on its nodes ([[mass]])")
                    closures.append(("tendon", mb["name"], a, b))
                else:
                    attach(mb, a, b, closing=True)  # the closing beam is a body too; it closes at b
                    # the point masses at b ride on the closing body (same motion: welded or pinned
                    # there); MuJoCo's soft constraints give a light closing body a soft closure
                    if mass_at.get(b, 0.0) <= 0.0:
                        raise InputError(f"{where}: beam {mb['name']!r} closes a loop at node {nodes[b]!r}, which "
                                         "needs a mass (a [[mass]] or the beam's rho)")
                    mass_body[b] = mb["name"]
                    kind = "weld" if rot.get(b) is not None else "connect"
                    closures.append((kind, mb["name"], a, b))
                pending.remove(mb)
                progress = True
            elif a in owner or b in owner:
                start, end = (a, b) if a in owner else (b, a)
                attach(mb, start, end)
                pending.remove(mb)
                progress = True
        if not progress:
            raise InputError(f"{where}: links {', '.join(p['name'] for p in pending)} are not connected to the deck")
    in_link = {j for mb in members for j in (mb["a"], mb["b"])}
    slides = []
    for i in range(len(nodes)):
        if i in deck or i in in_link or s.fixed[i, :2].sum() != 1:
            continue
        axis = [0.0, 0.0, 1.0] if s.fixed[i, 0] else [1.0, 0.0, 0.0]
        slides.append((i, axis))
        owner[i] = f"rail_{nodes[i]}"
        mass_body[i] = owner[i]
    loads = {}
    for j in np.flatnonzero(np.any(s.loads[:, :2] != 0, axis=1)):
        body = mass_body.get(int(j))
        if body is None:
            raise InputError(f"{where}: load on deck node {nodes[j]!r} has no effect")
        own = [n for n, o in mass_body.items() if o == body and n in mass_at]
        if own != [int(j)]:
            raise InputError(f"{where}: load at node {nodes[j]!r} is not at the centre of mass of link {body!r} "
                             "(the compiler applies loads at the body's centre of mass)")
        loads[body] = (float(s.loads[j, 0]), 0.0, float(s.loads[j, 1]))
    scale = float(np.max(np.abs(X))) or 1.0

    def body_inertial(body, pts, j_rot=0.0):
        """Point masses [(kg, position rel. to the body origin)] plus a rotary inertia j_rot."""
        mt = sum(m for m, _ in pts)
        if mt <= 0:
            inertial(body, 1e-6 * total_mass, inertia=[max(j_rot, 1e-12)] * 3)
            return
        com = sum(m * p for m, p in pts) / mt
        iyy = sum(m * float(np.sum((p - com) ** 2)) for m, p in pts) + j_rot
        inertial(body, mt, pos=[com[0], 0.0, com[1]], inertia=[max(iyy, 1e-6 * mt)] * 3)

    def build(spec, model):
        world = spec.worldbody
        made = {None: world}
        origin = {None: np.zeros(2)}
        for i in deck:
            world.add_site(name=nodes[i], pos=[X[i, 0], 0.0, X[i, 1]])
        for bd in bodies:
            nm, par = bd["name"], bd["parent"]
            pb = made[par]
            o = bd["origin"]
            rel = o - origin[par]
            body = pb.add_body(name=nm, pos=[rel[0], 0.0, rel[1]])
            if bd["stiffness"] is not None:
                body.add_joint(name=f"hinge_{nm}", type=HINGE, axis=[0, -1, 0], stiffness=float(bd["stiffness"]))
            d = bd["tip"] - o
            if nm == axial[0]:  # the loop's axial give, along the segment (it turns with the hinge)
                u = d / np.linalg.norm(d)
                body.add_joint(name=f"axial_{nm}", type=SLIDE, axis=[u[0], 0.0, u[1]], stiffness=axial[1])
            pts = [(mass_at[j], X[j] - o) for j, bb in mass_body.items() if bb == nm and mass_at.get(j, 0.0) > 0]
            body_inertial(body, pts, bd.get("j_rot", 0.0))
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
            other = rot[b][0] if kind == "weld" else owner[b]
            o_b = X[b] - origin[nm]
            typ = mujoco.mjtEq.mjEQ_CONNECT if kind == "connect" else mujoco.mjtEq.mjEQ_WELD
            eq = spec.add_equality(name=f"closure_{nm}", type=typ, name1=nm,
                                   name2=other if other is not None else "world", objtype=mujoco.mjtObj.mjOBJ_BODY)
            eq.data[:] = 0.0  # weld: relative pose from the reference configuration (qpos0)
            if kind == "connect":
                eq.data[0:3] = [o_b[0], 0.0, o_b[1]]
            else:
                eq.data[10] = 1.0  # torquescale

    hinge_bodies = [bd for bd in bodies if bd["stiffness"] is not None]
    if hinge_bodies:
        angle_joint = f"hinge_{hinge_bodies[0]['name']}"
        d0 = hinge_bodies[0]["tip"] - hinge_bodies[0]["origin"]
        angle_offset = math.atan2(d0[1], d0[0])
    else:
        angle_joint, angle_offset = None, 0.0
    if not bodies and not slides:
        raise InputError(f"{where}: nothing moves (no link and no rail carriage)")
    return SeatModel(name or s.name, {"structure": s.path}, build, tendons, seat_node, loads=loads, gravity=s.gravity,
                     main_spring=(s.seat or {}).get("spring"),
                     angle_joint=angle_joint, angle_offset=angle_offset,
                     description=f"compiled from {s.path}")
