"""A rerun trace of one impact: the sdof seat under a 4 g / 200 ms pulse, recorded to
``logs/example-sdof.rrd`` (open it with ``rerun logs/example-sdof.rrd``).

Run: ``python examples/rerun_trace.py [PATH]``.  The test reads the recording back and checks
that it holds the simulated seat acceleration.
"""
import sys
from pathlib import Path

import sms_mj
from sms_mj.recording import tendon_points, write_recording

path = Path(sys.argv[1] if len(sys.argv) > 1 else "logs/example-sdof.rrd")
seat = sms_mj.load_model("sdof")
res = sms_mj.simulate(seat, sms_mj.half_sine(peak_g=4, duration_ms=200), duration=1.0)
write_recording(res, path, tendon_points=tendon_points(seat, res))
print(f"recording = {path}")
print(f"samples = {res.t.size}")
print(f"peak_seat_accel_g = {res.summary.peak_seat_accel_g:.6f}")
