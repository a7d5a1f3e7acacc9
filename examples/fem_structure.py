"""A structure file in the reference FEM alone (no MuJoCo): the two-mass sdof seat of thesis
section 4.3.2 (``fem_reference/examples/sdof.toml``: 140 kg on k = 21.8 kN/m, c = 3.47 kN·s/m)
under its 4 g / 200 ms heave pulse, by HHT-α.

Run: ``python examples/fem_structure.py``.  The test checks the peak against its own
integration of the same equation of motion.
"""
from pathlib import Path

import numpy as np

from fem_reference import assembly, dynamic, structure
from fem_reference.excitation import deck_motion

s = structure.load(Path(__file__).resolve().parents[1] / "fem_reference" / "examples" / "sdof.toml")
d = s.settings["dynamic"]
r = dynamic.simulate(assembly.Model(s, dynamic=True), deck_motion(s.excitation), duration=d["duration"], dt=d["dt"],
                     method=d["method"], alpha=d["alpha"], rtol=d["rtol"], atol=d["atol"], start=d["start"],
                     lowpass_hz=d["lowpass_hz"])
seat = s.node_index("seat")
ay = r.qdd[:, 3 * seat + 1]
print(f"peak_seat_accel_g = {float(np.max(ay)) / 9.80665:.6f}")
print(f"time_of_peak_s = {float(r.t[int(np.argmax(ay))]):.4f}")
