"""Seat B (clamped–clamped composite leaves, 24 rigid finite elements per leaf) under one
design pulse (5 g / 250 ms), "today" and "new" side by side in this process.

* today: seat B without the selective mass scaling (``[seat.mujoco] hinge_armature`` and
  ``axial_armature`` removed from the library file), on the reference path: the fixed step
  0.3/ω_max of the bare hinge modes;
* new: the library seat B (hinge and slide armature, :mod:`sms_mj.seats.leaf`) with the
  default stepping of ``simulate``.

Both runs include their rest-state solve and post-processing; the element laws' JIT is
compiled before either is timed.  Printed per run: wall time, step, steps, steps/s and the
estimated cost of a 120 s sea run at that step and rate.  Last line: speedup (today's wall
time / new) and worst_diff_pct (the largest relative difference, new against today, of
the vertical seat peak and of the main spring's extreme lengths, in %).
"""
from __future__ import annotations

import time

import sms_mj
from fem_reference import structure
from sms_mj import seats
from sms_mj.engine.simulate import simulate
from sms_mj.models import seat_model
from sms_mj.seats import leaf

SEA_S = 120.0


def main():
    deck = sms_mj.half_sine(peak_g=5, duration_ms=250)
    doc = leaf.document("seatB")
    for k in ("hinge_armature", "axial_armature"):
        doc["seat"]["mujoco"].pop(k, None)
    today = seat_model(structure.parse(doc, "seatB without mass scaling"))
    new = seat_model(seats.load("seatB"))
    simulate(new, deck, duration=0.01, record_bodies=False, start="reference")  # JIT of the laws
    out = {}
    for label, model, mode in (("today", today, "reference"), ("new", new, "adaptive")):
        t0 = time.perf_counter()
        r = simulate(model, deck, record_bodies=False, stepping=mode)
        wall = time.perf_counter() - t0
        n = r.steps["small"] + r.steps["large"]
        h_mean = r.t[-1] / n
        sea = SEA_S / h_mean / (n / wall)
        out[label] = (wall, r)
        print(f"{label}: {wall:.2f} s, {r.stepping}, dt {r.dt:.3g} s, large step {r.dt_large}, steps {r.steps}, "
              f"{n / wall:.0f} steps/s, 120 s sea run ≈ {sea / 60:.3g} min; peak {r.summary.peak_seat_accel_g:.4f} g, "
              f"spring {r.summary.min_spring_length_m:.5f}–{r.summary.max_spring_length_m:.5f} m")
    (ta, a), (tb, b) = out["today"], out["new"]
    diff = max(abs(b.summary.peak_seat_accel_g / a.summary.peak_seat_accel_g - 1),
               abs(b.summary.min_spring_length_m / a.summary.min_spring_length_m - 1),
               abs(b.summary.max_spring_length_m / a.summary.max_spring_length_m - 1))
    print(f"speedup={ta / tb:.2f} worst_diff_pct={100 * diff:.4f}")


if __name__ == "__main__":
    main()
