"""The structure-file tables that put a published occupant on a seat
(:func:`sms_mj.occupants.fragment`): how every mass, stiffness and damping scales with the
seated mass, and where the segments start when the seat node is off the rails' line.
Expected values are ratios and the geometric rule of the function's docstring, computed
here.  Units: SI."""
import pytest

from sms_mj import G
from sms_mj.occupants import PUBLISHED, fragment, node

MODEL = next(iter(PUBLISHED.values()))
NUMBERS = ("k", "c", "k_stop")


def _frag(mass_kg, **kw):
    kw = dict(seat_node="seat", seat_xy=(0.0, 1.0), mass_kg=mass_kg, equipment_kg=0.0, belted=False,
              gravity=G) | kw
    return fragment(MODEL, **kw)


def test_every_mass_stiffness_and_damping_scales_with_the_seated_mass():
    """Masses, stiffnesses, damping and the tissue stop all scale by the same factor (the
    library's rule without a source-given one), so the values at 50 kg and 125 kg differ by
    125/50 = 2.5 exactly, element by element; the values themselves are finite and positive."""
    lo, hi = _frag(50.0), _frag(125.0)
    for a, b in zip(lo["mass"], hi["mass"]):
        assert b["m"] == pytest.approx(2.5 * a["m"], rel=1e-12)
    checked = 0
    for a, b in zip(lo["element"], hi["element"]):
        assert a["name"] == b["name"]
        for key in NUMBERS:
            if key in a:
                assert a[key] > 0 and b[key] == pytest.approx(2.5 * a[key], rel=1e-12), (a["name"], key)
                checked += 1
    assert checked >= len(MODEL.links) + 1  # every link's k and c, and the contact's tissue stop


def test_default_equipment_is_none():
    """``scaled(m)`` carries no equipment: the same masses and links as ``scaled(m, 0.0)``."""
    assert MODEL.scaled(80.0) == MODEL.scaled(80.0, 0.0)


def test_a_seat_node_off_the_rails_lifts_the_segments_to_keep_the_contact_pressed():
    """The segments sit on the rails' x; their height over the seat node is the model's
    display height plus a lift max(0, Δx²/δ_s − h_pelvis) (δ_s the contact's static
    compression, Δx the node's offset from the rail): none for a small offset (Δx²/δ_s =
    h/4), and 3.5h for a large one (Δx²/δ_s = 4.5h), where the pelvis sits 4.5h over the
    node."""
    m = 80.0
    masses, links = MODEL.scaled(m, 0.0)
    d_s = MODEL.static_compressions(masses, links, G)[MODEL.contact.name]
    h = MODEL.heights[MODEL.pelvis]
    for dx, lift in ((0.5 * (h * d_s) ** 0.5, 0.0), ((4.5 * h * d_s) ** 0.5, 3.5 * h)):
        f = _frag(m, rail_x=dx)
        at = {n["name"]: (n["x"], n["y"]) for n in f["node"]}
        for seg, hs in MODEL.heights.items():
            if seg not in MODEL.segments:
                continue
            x, y = at[node(seg)]
            assert x == dx
            assert y - 1.0 == pytest.approx(hs + lift, rel=1e-12, abs=1e-15), (seg, dx)


def test_free_lengths_are_the_rest_distances_plus_the_static_compressions():
    """Each spring link's free length L0 is its rest distance (the segments' heights over
    each other) plus its static compression under gravity (the linear network K x = −m g,
    solved here with numpy), so every segment starts at rest; the contact's is that plus
    half the contact's onset."""
    import numpy as np

    m = 80.0
    masses, links = MODEL.scaled(m, 0.0)
    names = list(MODEL.segments)
    K = np.zeros((len(names), len(names)))
    for lk, k, _c in links:
        for a, b in ((lk.upper, lk.lower), (lk.lower, lk.upper)):
            if a in names:
                K[names.index(a), names.index(a)] += k
                if b in names:
                    K[names.index(a), names.index(b)] -= k
    x = np.linalg.solve(K, -G * np.array([masses[n] for n in names]))
    pos = dict(zip(names, x))
    f = _frag(m)
    y = {n["name"]: n["y"] for n in f["node"]}
    y_of = {**{seg: y[node(seg)] for seg in names}, "seat": 1.0}
    by_name = {e["name"]: e for e in f["element"]}
    for lk, _k, _c in links:
        comp = pos.get(lk.lower, 0.0) - pos[lk.upper]  # shortening of the link, m
        rest = y_of[lk.upper] - y_of[lk.lower if lk.lower in names else "seat"]
        el = by_name[f"occupant_{lk.name}"]
        extra = 0.5 * MODEL.onset_m if lk.contact else 0.0
        assert comp > 0
        assert el["L0"] == pytest.approx(rest + comp + extra, rel=1e-12), lk.name


def test_a_contact_pressed_in_less_than_half_its_onset_is_refused():
    """A contact pressed in less than half its 1 mm onset at rest (under a weak gravity) would
    not rest on the linear part of its law, and the fragment is refused (InputError naming
    the contact)."""
    from sms_mj.errors import InputError

    with pytest.raises(InputError, match="contact"):
        _frag(80.0, gravity=1e-3)
    # the bound is half the onset, 0.5 mm: the compression is linear in gravity, so a gravity
    # that presses the contact in 0.4 mm is refused and one that presses it in 0.75 mm is not
    masses, links = MODEL.scaled(80.0, 0.0)
    d_g = MODEL.static_compressions(masses, links, G)[MODEL.contact.name] / G  # m per m/s²
    with pytest.raises(InputError, match="contact"):
        _frag(80.0, gravity=0.4e-3 / d_g)
    assert _frag(80.0, gravity=0.75e-3 / d_g)["element"]


def test_the_belt_is_slack_by_its_stated_slack_at_rest():
    """The lap belt runs from the seat node to its segment; its free length is that
    segment's rest height over the node plus the stated slack (``belt_data.LAP_BELT``: 10 mm),
    so at rest it carries nothing and tightens after 10 mm of lift.  Without ``belted`` there
    is no belt element."""
    from sms_mj.occupants.belt_data import LAP_BELT

    assert MODEL.belt is not None
    f = _frag(80.0, seat_xy=(0.0, 0.4), belted=True)  # a node below the segment height: y − y0 ≠ y mod y0
    y = {n["name"]: n["y"] for n in f["node"]}
    belt = [e for e in f["element"] if e["name"] == "occupant_belt"]
    assert len(belt) == 1 and belt[0]["nodes"] == ["seat", node(MODEL.belt.segment)]
    assert belt[0]["side"] == "tension"
    assert belt[0]["L0"] == pytest.approx(y[node(MODEL.belt.segment)] - 0.4 + LAP_BELT["slack"], rel=1e-12)
    assert not [e for e in _frag(80.0)["element"] if e["name"] == "occupant_belt"]


def test_the_contact_law_parameters_follow_the_rest_compression():
    """The contact's reference penetration is its rest compression plus half the 1 mm onset,
    the tissue stop starts ``tissue_m`` (20 mm) of compression further and is scaled with the
    mass (k_stop = 1e6 N/m at the identified mass), and the law starts at the onset."""
    m = 80.0
    masses, links = MODEL.scaled(m, 0.0)
    comp = MODEL.static_compressions(masses, links, G)[MODEL.contact.name]
    el = [e for e in _frag(m)["element"] if e["type"] == "contact"][0]
    d_ref = comp + 0.5e-3
    assert el["delta_ref"] == pytest.approx(d_ref, rel=1e-12)
    assert el["delta_stop"] == pytest.approx(d_ref + 0.02, rel=1e-12)
    assert el["k_stop"] == pytest.approx(1.0e6 * m / MODEL.identified_kg, rel=1e-12)
    assert el["delta_on"] == 1e-3 and el["side"] == "compression"
