"""Seats B and C (table 5.1): parallel composite leaf springs plus a damper.

Seat B (section 5.2.3): two parallel 600 × 150 mm leaves of the laminate of table 5.3, clamped to
the deck post and to the seat frame (a guided double cantilever); seat C: the leaves pinned to the
frame, stroke 200 mm.  EI = D11 b, EA = A11 b from Classical Laminate Theory (eq. 5.1–5.9,
:mod:`sms_mj.seats.clt`) with 64 plies of 0.115 mm; the guided pair's vertical stiffness (C.17)::

    k = 24 EI (EA h² + 4 EI) / (L³ (16 EI + EA h²))

MuJoCo (the rigid finite element method, a hinge EI/ℓ at each element's midpoint), seat B only::

    hinge_factor = 1 − 1/n²,   axial_k = EA/(2L),   a = k/ω_a², ω_a = 3 ω_cc,
    ω_cc = 4.730² √(EI/(μL⁴)),  added seat mass 24 a_h n/(L²(n² − 1))

Assumptions (our choices: the thesis gives no geometry): leaves horizontal, 0.10 m apart, roots
clamped at x = 0; a rigid frame between the tips with the seat node S (18 kg + occupant) at its
middle height (seat C: 50 mm forward of the tips, FRAME_OFFSET_C, so that its pinned bar
triangle is rigid), 1 kg at each tip; damper c = 800 N·s/m from a deck node 0.3 m below S; a cubic stop after
the static sag plus the stroke (150 / 200 mm), 1e6 N/m over 4 mm; seat C four plates per leaf.
Assumption: density 1900 kg/m³ (glass/epoxy, our value); n = 24 elements per leaf for seat B.
Departure (MuJoCo only): the hinge correction makes the chain's bending compliance exact.
Departure (MuJoCo only): an axial slide on leaf 2 gives the closed loop its axial give.
Departure (MuJoCo only): selective mass scaling (hinge and slide armature) sets the step.
Units: m, kg, N/m, N·s/m, N·m² (EI), N (EA), rad/s.  The derivations, the measurements and the
cross-check: docs/seats.md, "Seats B and C", and data/seatB-notes.md.
"""
from __future__ import annotations

import math
from typing import Any, Literal

from sms_mj.seats.clt import plate
from sms_mj.errors import InputError

LeafSeat = Literal["seatB", "seatC"]

LENGTH, WIDTH, SPACING = 0.6, 0.15, 0.10
# seat C: the seat node S stands this far forward of the tips' line (m), so that the pinned
# frame T1-S-T2 is a rigid bar triangle; on the tips' line its three bars are collinear and
# S can sway fore and aft at no first-order stiffness (a mechanism for bar elements)
FRAME_OFFSET_C = 0.05
RHO = 1900.0
STROKES = {"seatB": 0.150, "seatC": 0.200}
PLATES = {"seatB": 1, "seatC": 4}
N_DEFAULT, N_DEFAULT_B = 8, 24
SEAT, OCCUPANT, TIP = 18.0, 70.0, 1.0
STOP_ZONE = 0.004


def leaf_properties(name: LeafSeat = "seatB") -> tuple[float, float, float]:
    """(EI N·m², EA N, mass per length kg/m) of one leaf of seat B or C."""
    pl = plate()
    k = PLATES[name]
    return k * pl["EI_N_m2"], k * pl["EA_N"], k * RHO * WIDTH * pl["thickness_m"]


def guided_stiffness(EI: float, EA: float, L: float = LENGTH, h: float = SPACING) -> float:
    """Vertical stiffness (N/m) of two parallel clamped beams joined by a rigid link at their
    tips, from eq. C.17 with M_P = 0: v_P = P L³ (16 I + A h²) / (24 E I (A h² + 4 I))."""
    return 24 * EI * (EA * h * h + 4 * EI) / (L ** 3 * (16 * EI + EA * h * h))


CUTOFF = 3.0  # ω_a / ω_cc: the mass-scaling cutoff over the clamped–clamped leaf's first frequency


def clamped_frequency(EI: float, mu: float, L: float = LENGTH) -> float:
    """First natural frequency (rad/s) of a clamped–clamped uniform beam: (4.7300)² √(EI/(μL⁴))."""
    return 4.730040744862704 ** 2 * math.sqrt(EI / (mu * L ** 4))


def armature(n: int, name: LeafSeat = "seatB") -> tuple[float, float, float]:
    """Seat B's selective mass scaling (module docstring): (hinge armature kg·m², slide
    armature kg, cutoff ω_a rad/s) for ``n`` elements per leaf: a = k/ω_a² on each hinge
    (k = (1 − 1/n²) EI/ℓ) and on the axial slide (k = EA/(2L)), ω_a = CUTOFF·ω_cc."""
    EI, EA, mu = leaf_properties(name)
    w_a = CUTOFF * clamped_frequency(EI, mu)
    return float(hinge_factor(n) * EI * n / LENGTH / w_a ** 2), float(EA / (2 * LENGTH) / w_a ** 2), float(w_a)


def added_seat_mass(a: float, n: int, L: float = LENGTH) -> float:
    """Effective mass (kg) that hinge armature ``a`` adds to the seat's vertical motion on two
    guided leaves of ``n`` midpoint hinges: 24 a n / (L² (n² − 1)) (module docstring)."""
    return 24.0 * a * n / (L * L * (n * n - 1))


def hinge_factor(n: int) -> float:
    """Seat B's hinge correction 1 − 1/n² for ``n`` elements per guided leaf (module docstring)."""
    return 1.0 - 1.0 / n ** 2


def document(name: LeafSeat = "seatB", *, n: int | None = None, occupant_kg: float = OCCUPANT, corrected: bool = True,
             axial: bool = True, scaled: bool = True) -> dict[str, Any]:
    """Structure document (dict) of seat B or C with ``n`` elements per leaf (default: 24 for
    seat B, 8 for seat C).  corrected: seat B's hinge correction; axial: its axial slide;
    scaled: its selective mass scaling (hinge and slide armature) (module docstring)."""
    if n is None:
        n = N_DEFAULT_B if name == "seatB" else N_DEFAULT
    if name not in STROKES:
        raise InputError(f"leaf seat must be one of {sorted(STROKES)} (got {name!r})")
    if not (isinstance(n, int) and 1 <= n <= 200):
        raise InputError(f"{name}: n = {n!r} elements per leaf is outside the accepted range 1–200")
    EI, EA, mu = leaf_properties(name)
    E = 20e9
    beam = {"type": "beam-corotational", "E": E, "A": EA / E, "I": EI / E, "rho": mu / (EA / E)}
    stiff = {"type": "beam-corotational", "E": E, "A": 1e4 * EA / E, "I": 1e4 * EI / E}
    nodes = [{"name": "R1", "x": 0.0, "y": 0.0, "fix": ["u", "v", "theta"]},
             {"name": "R2", "x": 0.0, "y": SPACING, "fix": ["u", "v", "theta"]}]
    els = []
    for leaf, y in ((1, 0.0), (2, SPACING)):
        prev = f"R{leaf}"
        for k in range(1, n + 1):
            nm = f"T{leaf}" if k == n else f"L{leaf}_{k}"
            nodes.append({"name": nm, "x": LENGTH * k / n, "y": y})
            els.append((leaf, {"name": f"leaf{leaf}_{k}", "nodes": [prev, nm]} | beam))
            prev = nm
    x_s = LENGTH + (FRAME_OFFSET_C if name == "seatC" else 0.0)
    nodes.append({"name": "S", "x": x_s, "y": 0.5 * SPACING})
    # order: leaf 1, the frame, leaf 2 (its last element closes the loop at T2)
    elements = [e for lf, e in els if lf == 1]
    if name == "seatB":
        elements += [{"name": "frame1", "nodes": ["T1", "S"]} | stiff, {"name": "frame2", "nodes": ["S", "T2"]} | stiff]
        k_lin = guided_stiffness(EI, EA)
        rigid = ["frame1", "frame2"]
    else:
        # pinned tips: the frame is a rigid bar triangle T1-S-T2, the leaves end in pins
        elements += [{"name": "frame1", "nodes": ["T1", "S"], "type": "bar", "E": E, "A": 1e4 * EA / E},
                     {"name": "frame2", "nodes": ["S", "T2"], "type": "bar", "E": E, "A": 1e4 * EA / E},
                     {"name": "frame3", "nodes": ["T1", "T2"], "type": "bar", "E": E, "A": 1e4 * EA / E}]
        k_lin = 2 * 3 * EI / LENGTH ** 3
        rigid = []
    elements += [e for lf, e in els if lf == 2]
    W = 9.81 * (SEAT + occupant_kg + 2 * TIP)
    drop = W / k_lin + STROKES[name]
    d0 = 0.3
    lmin, lmax = d0 - drop - STOP_ZONE, d0 + 0.5
    l0 = 0.5 * (lmin + lmax)
    nodes.append({"name": "D", "x": x_s, "y": 0.5 * SPACING - d0, "fix": ["u", "v"]})
    elements += [{"name": "damper", "type": "damper", "nodes": ["D", "S"], "c": 800.0},
                 {"name": "stops", "type": "spring-bottoming", "nodes": ["D", "S"], "k0": 1.0, "L0": l0,
                  "L_min": lmin, "L_max": lmax, "delta_min": STOP_ZONE / (l0 - lmin),
                  "delta_max": STOP_ZONE / (lmax - l0), "k_min": 1.0e6, "k_max": 1.0e6}]
    seat_extra: dict[str, float | str] = {"hinge_factor": hinge_factor(n)} if (name == "seatB" and corrected) else {}
    if name == "seatB" and axial:
        seat_extra |= {"axial_element": f"leaf2_{max(1, (n + 1) // 2)}", "axial_k": EA / (2 * LENGTH)}
    if name == "seatB" and scaled:
        a_h, a_x, _ = armature(n, name)
        seat_extra |= {"hinge_armature": a_h} | ({"axial_armature": a_x} if axial else {})
    title = ("Seat B: fixed parallel composite leaf springs and damper (section 5.2.3)" if name == "seatB" else
             "Seat C: fixed/pinned parallel composite leaf springs and damper (table 5.1)")
    return {
        "schema": "sms-mj-structure/1",
        "name": name,
        "description": title,
        "gravity": 9.81,
        "node": nodes,
        "element": elements,
        "mass": [{"node": "S", "m": SEAT}, {"node": "T1", "m": TIP}, {"node": "T2", "m": TIP}],
        "dynamic": {"duration": 3.0, "dt": 5.0e-4, "method": "hht", "start": "static", "lowpass_hz": 10.0},
        "modes": {"count": 3},
        "output": {"nodes": ["S", "T1"]},
        "seat": {"seat_node": "S", "spring": "stops", "occupant_node": "S", "occupant_kg": float(occupant_kg),
                 "title": title,
                 "source": "thesis section 5.2.3, table 5.3, eq. 5.1-5.9 (laminate); geometry our choice, "
                           "see sms_mj/seats/leaf.py",
                 "mujoco": {"rigid": rigid, **seat_extra}},
    }


def header(name: LeafSeat) -> str:
    """The comment lines on top of the seat's structure file."""
    return (f"{name}: generated by `python -m sms_mj.seats.export` from sms_mj/seats/leaf.py; a test checks this\n"
            "file equals the generator's output.  Laminate from table 5.3 / eq. 5.8; geometry our choice.")
