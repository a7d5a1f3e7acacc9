"""The Boileau & Rakheja model's numbers against the parameter table that
``docs/occupant.md`` publishes (transcribed there from Liang & Chiang's 2006 review), read
from the document: a typo in either the code or the document, of any size, fails here.
This checks the transcription, not the source: both come from the same review."""
import re
from pathlib import Path

from sms_mj.occupants import PUBLISHED

DOC = Path(__file__).resolve().parents[2] / "docs" / "occupant.md"
# the first word of the document's "link below it" → the model's link name; its segments
LINKS = {"neck": "neck", "thoracic": "thoracic", "lumbar": "lumbar", "seat": "contact"}
SEGMENTS = {"head–neck": "head", "upper torso": "upper_torso", "lower torso": "lower_torso",
            "thighs–pelvis": "pelvis"}


def _rows():
    out = []
    for line in DOC.read_text().splitlines():
        m = re.match(r"\|\s*([^|(]+?)\s*(?:,[^|(]*)?\(m\d\)\s*\|\s*([\d.]+)\s*\|\s*([^|,(]+?)[\s,(][^|]*\|\s*([\d ]+)\s*\|"
                     r"\s*([\d ]+)\s*\|", line)
        if m:
            seg, kg, link, k, c = m.groups()
            out.append((seg.strip(), float(kg), link.strip(), float(k.replace(" ", "")), float(c.replace(" ", ""))))
    return out


def test_the_model_is_the_documented_table():
    model = PUBLISHED["boileau-rakheja"]
    rows = _rows()
    assert len(rows) == 4
    links = {lk.name: lk for lk in model.links}
    for seg, kg, link, k, c in rows:
        name = next(v for w, v in LINKS.items() if link.startswith(w))
        assert model.segments[SEGMENTS[seg]] == kg, seg
        assert (links[name].k, links[name].c) == (k, c), name
    assert abs(sum(model.segments.values()) - model.identified_kg) < 1e-9 and model.identified_kg == 55.2
