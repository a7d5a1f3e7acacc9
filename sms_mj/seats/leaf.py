"""Seats B and C (table 5.1): parallel composite leaf springs plus a damper.

Seat B (section 5.2.3): two parallel leaves, each a 600 × 150 mm plate of the laminate
[(0/90)4(±45)2(0/90)4(±45)2(0/90)4]S of table 5.3, clamped to the deck post at one end and to
the seat frame at the other ("fixed parallel leaf spring"): the seat translates on a
guided double cantilever.  Seat C: the same principle with the leaves pinned to the seat
frame ("fixed/pinned"), stroke 200 mm.

Bending and axial stiffness from Classical Laminate Theory (:mod:`sms_mj.seats.clt`, eq. 5.1–5.9):
EI = D11 b, EA = A11 b with 64 plies of 0.115 mm (the reading that reproduces eq. 5.8).
Density 1900 kg/m³ (glass/epoxy; not in the thesis, our value).

Our choices (the thesis gives no seat-B geometry: "not accurately described in the previous
research"; seat C is only named in table 5.1):

* leaves horizontal and unloaded in the file, 0.10 m apart (h), roots at x = 0 (deck post,
  clamped: u, v, θ fixed), tips at x = 0.6 m;
* seat frame: a rigid vertical coupler between the tips (``[seat.mujoco] rigid``; the FEM solves it
  as a beam 10⁴ times stiffer than a leaf), the seat node S at its middle carrying seat
  (18 kg) and occupant; 1 kg at each tip;
* damper c = 800 N·s/m between a deck node 0.3 m below S and S;
* bottoming: a cubic stop on the same line, reached after the static sag plus the stroke
  (150 mm for B, 200 mm for C; the sag from the linear stiffness of the closed form: C.17
  for B, 2 × 3EI/L³ for C), rising to 1e6 N/m over 4 mm;
* seat C leaves: four plates stacked per leaf (EI, EA and mass × 4), so that the softer
  fixed/pinned support still carries the occupant within its stroke.

Each leaf is discretised into ``n`` elements (FEM: co-rotational beams; MuJoCo: the rigid
finite element method of :mod:`sms_mj.models.from_structure`, a hinge EI/ℓ at each element's
midpoint).

Seat B's MuJoCo hinge correction (``[seat.mujoco] hinge_factor``, MuJoCo only).  A guided leaf
under a tip force P carries the linear moment M(x) = P (L/2 − x).  The chain's hinges sit at
the element midpoints x_i = (i + ½) ℓ, ℓ = L/n, so its compliance is the midpoint rule of
∫ M²/EI dx:  Σ ℓ M(x_i)² / EI = P² L³ (1 − 1/n²) / (12 EI), against the exact P² L³ / (12 EI).
Hinges of stiffness (1 − 1/n²) EI/ℓ make the chain's bending compliance exact for that moment
(the leaf's small-deflection stiffness then is C.17's A → ∞ limit, 24 EI/L³, for any n; a test
checks it against the closed form).  Seat C's pinned leaves carry a cantilever moment
(midpoint-rule factor 1 − 1/(4n²), 0.4 % at n = 8); left uncorrected, it passes.

Seat B's axial give (``[seat.mujoco] axial_element`` / ``axial_k``, MuJoCo only).  Rigid segments do
not stretch, but the closed loop deck–leaf 1–frame–leaf 2–deck needs it: (a) the frame's
rotation stretches one leaf and shortens the other (the A h² term of C.17, 0.55 % of the
vertical stiffness), and (b) when both leaves pass their straight shape the weld's
horizontal row loses every joint that could serve it (a straight chain moves its tip only
vertically): the rigid loop is singular there.  Without the give, MuJoCo showed up to 600 g
of unfiltered horizontal seat acceleration after the leaves passed straight at 5 g / 250 ms,
where the FEM (beams with EA) shows 50 g of real leaf vibration.  One slide along the
middle segment of leaf 2 (where the guided leaf's chord and tangent coincide) with
k = EA / (2L), the series axial compliance 2L/EA of the two leaves around the loop, restores
both: then 54 g against the FEM's 50 g, and the small-deflection stiffness is the full C.17.
The two leaves' common stretch (the frame moving fore-aft on both leaves, ~150 Hz) is left
out.

Seat B's selective mass scaling (``[seat.mujoco] hinge_armature`` / ``axial_armature``, MuJoCo
only).  The short segments' hinge modes (up to 8e4 rad/s at n = 24) would set MuJoCo's step
(3.7e-6 s).  Each hinge of stiffness k_h = (1 − 1/n²) EI/ℓ gets a joint armature
a_h = k_h/ω_a² (kg·m², a rotary inertia on the hinge's relative rotation, without weight or
deck inertial load), the slide a_x = k_ax/ω_a² (kg), k_ax = EA/(2L).  The law:

* step bound: with the stiffnesses K = diag(k_j) and M = M_body + A, A = diag(a_j) on those
  joints, the Rayleigh quotient gives ω² = φᵀKφ/φᵀMφ ≤ φᵀKφ/φᵀAφ ≤ max k_j/a_j = ω_a² for
  every mode (also on the closures' null space): the step 0.3/ω_max is at least 0.3/ω_a;
* what it changes: to first order a mode of frequency ω gains the fraction
  ε = a_h Σθ_i²/(φᵀMφ) = (ω/ω_a)²·(its share of strain energy in the hinges) of modal mass,
  so its frequency falls by ≈ ε/2: modes well below ω_a keep theirs, those above are
  capped near ω_a;
* the seat's heave mode: a guided leaf's hinges under the linear moment turn by
  θ_i = M(x_i)/k_h = c (L/2 − x_i) (Σθ_i = 0: the tip does not turn), its tip moves
  δ = Σθ_i (L − x_i) = c S, S = Σ(L/2 − x_i)² = L²(n² − 1)/(12n), so Σθ_i² = δ²/S and the
  seat's effective mass gains m_a = 2 a_h/S = 24 a_h n/(L²(n² − 1))
  (both leaves; :func:`added_seat_mass`, 6.7 g at n = 24, 7e-5 of the 90 kg on the seat);
* the cutoff: ω_a = 3 ω_cc, ω_cc = 4.730² √(EI/(μL⁴)) = 454 rad/s the clamped–clamped leaf's
  first frequency (the leaves' own modes lie near it: 64–88 Hz): the first leaf modes gain
  at most (1/3)² ≈ 11 % of modal mass (≈ 5 % in frequency; linearised, the 64 Hz mode moves
  to 61 Hz), the seat mode 7e-5.  a_h = 2.41e-3 kg·m², a_x = 11.0 kg, ω_a = 1363 rad/s.
  The rule is set by the cross-check against the FEM (3 %, 2 mm, 5 ms; the leaves' own modes
  move the rebound's spring length): measured on 5 g / 250 ms, a_h alone at 3e-3 moved the
  rebound by 0.8 mm, at 1e-2 by 2.4 mm (past the 2 mm tolerance); at this rule all nine cases
  pass (worst 1.62 mm, 8 g / 100 ms).  The step is 2.2e-4 s, 59 times the bare chain's.

Status: seats B and C are in the library and pass the MuJoCo ⇄ FEM cross-check.  Seat B
runs with n = 24 elements per leaf in both solvers: at n = 16 (hinge correction on) the three
hardest pulses differed by 1.6–3.9 mm in the rebound's extreme spring length (tolerance
2 mm) at ~215 mm of leaf deflection, and both solvers were still converging there (the FEM's
rebound moved 1.2 mm from n = 16 to 32 and 0.3 mm from 32 to 64; MuJoCo's up to 1.7 mm from
16 to 24).  With the mass scaling the step no longer depends on n (it is 0.3/ω_a or more).
"""
from __future__ import annotations

import math

from sms_mj.seats.clt import plate
from sms_mj.errors import InputError

LENGTH, WIDTH, SPACING = 0.6, 0.15, 0.10
RHO = 1900.0
STROKES = {"seatB": 0.150, "seatC": 0.200}
PLATES = {"seatB": 1, "seatC": 4}
N_DEFAULT, N_DEFAULT_B = 8, 24
SEAT, OCCUPANT, TIP = 18.0, 70.0, 1.0
STOP_ZONE = 0.004


def leaf_properties(name="seatB"):
    """(EI N·m², EA N, mass per length kg/m) of one leaf of seat B or C."""
    pl = plate()
    k = PLATES[name]
    return k * pl["EI_N_m2"], k * pl["EA_N"], k * RHO * WIDTH * pl["thickness_m"]


def guided_stiffness(EI, EA, L=LENGTH, h=SPACING):
    """Vertical stiffness (N/m) of two parallel clamped beams joined by a rigid link at their
    tips, from eq. C.17 with M_P = 0: v_P = P L³ (16 I + A h²) / (24 E I (A h² + 4 I))."""
    return 24 * EI * (EA * h * h + 4 * EI) / (L ** 3 * (16 * EI + EA * h * h))


CUTOFF = 3.0  # ω_a / ω_cc: the mass-scaling cutoff over the clamped–clamped leaf's first frequency


def clamped_frequency(EI, mu, L=LENGTH):
    """First natural frequency (rad/s) of a clamped–clamped uniform beam: (4.7300)² √(EI/(μL⁴))."""
    return 4.730040744862704 ** 2 * math.sqrt(EI / (mu * L ** 4))


def armature(n, name="seatB"):
    """Seat B's selective mass scaling (module docstring): (hinge armature kg·m², slide
    armature kg, cutoff ω_a rad/s) for ``n`` elements per leaf: a = k/ω_a² on each hinge
    (k = (1 − 1/n²) EI/ℓ) and on the axial slide (k = EA/(2L)), ω_a = CUTOFF·ω_cc."""
    EI, EA, mu = leaf_properties(name)
    w_a = CUTOFF * clamped_frequency(EI, mu)
    return float(hinge_factor(n) * EI * n / LENGTH / w_a ** 2), float(EA / (2 * LENGTH) / w_a ** 2), float(w_a)


def added_seat_mass(a, n, L=LENGTH):
    """Effective mass (kg) that hinge armature ``a`` adds to the seat's vertical motion on two
    guided leaves of ``n`` midpoint hinges: 24 a n / (L² (n² − 1)) (module docstring)."""
    return 24.0 * a * n / (L * L * (n * n - 1))


def hinge_factor(n):
    """Seat B's hinge correction 1 − 1/n² for ``n`` elements per guided leaf (module docstring)."""
    return 1.0 - 1.0 / n ** 2


def document(name="seatB", *, n=None, occupant_kg=OCCUPANT, corrected=True, axial=True, scaled=True):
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
    nodes.append({"name": "S", "x": LENGTH, "y": 0.5 * SPACING})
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
    nodes.append({"name": "D", "x": LENGTH, "y": 0.5 * SPACING - d0, "fix": ["u", "v"]})
    elements += [{"name": "damper", "type": "damper", "nodes": ["D", "S"], "c": 800.0},
                 {"name": "stops", "type": "spring-bottoming", "nodes": ["D", "S"], "k0": 1.0, "L0": l0,
                  "L_min": lmin, "L_max": lmax, "delta_min": STOP_ZONE / (l0 - lmin),
                  "delta_max": STOP_ZONE / (lmax - l0), "k_min": 1.0e6, "k_max": 1.0e6}]
    seat_extra = {"hinge_factor": hinge_factor(n)} if (name == "seatB" and corrected) else {}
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


def header(name):
    return (f"{name}: generated by `python -m sms_mj.seats.export` from sms_mj/seats/leaf.py; a test checks this\n"
            "file equals the generator's output.  Laminate from table 5.3 / eq. 5.8; geometry our choice.")
