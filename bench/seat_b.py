"""Seat B (clamped–clamped composite leaves, 24 rigid finite elements per leaf) under one
design pulse (5 g / 250 ms), the reference and the adaptive time-step path side by side in
this process.  Last line: speedup (reference wall time / adaptive) and worst_diff_pct (the
larger of the relative differences of the vertical seat peak and of the spring's extreme
lengths, in %)."""
from __future__ import annotations

import time

import sms_mj
from sms_mj.engine.simulate import simulate


def main():
    seat = sms_mj.load_model("seatB")
    deck = sms_mj.half_sine(peak_g=5, duration_ms=250)
    out = {}
    for mode in ("reference", "adaptive"):
        t0 = time.perf_counter()
        r = simulate(seat, deck, record_bodies=False, stepping=mode)
        out[mode] = (time.perf_counter() - t0, r)
        print(f"{mode}: {out[mode][0]:.1f} s, dt {r.dt:.3g} s, large step {r.dt_large}, steps {r.steps}, "
              f"peak {r.summary.peak_seat_accel_g:.4f} g, spring {r.summary.min_spring_length_m:.5f}–"
              f"{r.summary.max_spring_length_m:.5f} m")
    (ta, a), (tb, b) = out["reference"], out["adaptive"]
    diff = max(abs(b.summary.peak_seat_accel_g / a.summary.peak_seat_accel_g - 1),
               abs(b.summary.min_spring_length_m / a.summary.min_spring_length_m - 1),
               abs(b.summary.max_spring_length_m / a.summary.max_spring_length_m - 1))
    print(f"speedup={ta / tb:.2f} worst_diff_pct={100 * diff:.4f}")


if __name__ == "__main__":
    main()
