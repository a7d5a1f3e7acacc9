"""Write the registered models' MJCF (default parameters) to ``mjcf_models/<name>/``.

``python -m sms_mj.export`` regenerates ``<name>.xml`` and ``scene.xml``; a test checks that the
committed files equal what the builders produce, so the XML never drifts from the code.
"""
from __future__ import annotations

import sys
from pathlib import Path

from .models import MODELS, build

SCENE = """<mujoco model="{name} scene">
  <include file="{file}"/>
  <visual><headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3"/></visual>
  <worldbody>
    <light pos="0 -5 5" dir="0 1 -1"/>
    <geom name="floor" type="plane" size="0 0 0.05" pos="0 0 -0.05" rgba="0.8 0.8 0.8 1" contype="0" conaffinity="0"/>
  </worldbody>
</mujoco>
"""


def folder(name):
    return name.replace("-", "_")


def model_xml(name):
    return build(name).to_xml()


def scene_xml(name):
    return SCENE.format(name=name, file=f"{folder(name)}.xml")


def main(root="mjcf_models"):
    for name in MODELS:
        d = Path(root) / folder(name)
        d.mkdir(parents=True, exist_ok=True)
        (d / f"{folder(name)}.xml").write_text(model_xml(name))
        (d / "scene.xml").write_text(scene_xml(name))


if __name__ == "__main__":
    main(*sys.argv[1:])
