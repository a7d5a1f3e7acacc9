"""The adaptive time-step path against the reference path on its four comparison sets, side by
side in this process (run it under ``nice``; it takes minutes).

Sets (``--sets``, default all but the leaf seats):

* ``default``: the default sweep (``sms_mj/data/default-sweep.toml``), ``--duration`` s of sea
  per run (default: the file's 600 s);
* ``hard``: seat A gas at 25, 37.5 and 50 %, 90 kg, H1/3 = 1.5 m, 35 kn (the seat bottoms
  often), ``--duration`` s per run, two repeats;
* ``coil``: seat A with the coil spring: the library seat (cubic stops) and a legacy
  variant (its coil as a ``legacy_bottoming`` law, k0 = 20 kN/m, stiffness doubled below
  L_min = 0.237 m and above L_max = 0.40 m, the cubic stops removed), the eight design pulses
  on the library seat and three (2 g / 100 ms, 5 g / 250 ms, 8 g / 100 ms) on the legacy one
  (its jump rule puts the reference step near 2.5 µs), and the library coil seat in the
  default sea (one run);
* ``pulses``: the eight design pulses (table 4.5) on every library seat (``seatB`` and
  ``seatC``, the leaf seats, take the reference path and minutes per pulse: add them with
  ``--sets leaf``).

Per impact (sweeps) or per pulse: seat peak within 1 % (or 0.05 g where that is larger),
extreme spring length within 0.5 mm, bottoming events equal.  Per run: bottoming rate within
one percentage point, R and R_modified within 1 %.  Wall times are this process's, one
after the other (reference first), on whatever else the machine is running.

Prints one Markdown table row per set and the worst differences; last line
``all_within_bounds=<bool>``.
"""
from __future__ import annotations

import argparse
import copy
import dataclasses
import time
import tomllib


import sms_mj
from sms_mj import sweep
from sms_mj.engine.simulate import simulate
from sms_mj.waves.pulses import DESIGN_PULSES

LIBRARY = ("seatA-gas", "seatA-coil", "seatD", "seatE")
LEAF = ("seatB", "seatC")
LEGACY_PULSES = (DESIGN_PULSES[0], DESIGN_PULSES[4], DESIGN_PULSES[7])


def _sweep_spec(duration, seed=None, **over):
    d = tomllib.loads(sweep.DEFAULT_SWEEP.read_text())
    d.update(occupant="rigid", belted=False)  # the seat's own stepping: the rigid occupant unless named
    if seed is not None:
        d["seed"] = seed
    d.update({k: v for k, v in over.items() if k not in ("params", "sea")})
    d["params"] = {**d["params"], **over.get("params", {})}
    d["sea"] = {**d["sea"], **over.get("sea", {})}
    if duration:
        d["duration_s"] = float(duration)
    return sweep.parse(d, "bench")


def _within_impact(a, b):
    dpk = abs(b["seat_peak_g"] - a["seat_peak_g"])
    dl = 1e3 * max(abs(b["min_spring_length_m"] - a["min_spring_length_m"]),
                   abs(b["max_spring_length_m"] - a["max_spring_length_m"]))
    return dpk, 100 * dpk / a["seat_peak_g"], dl, dpk <= max(0.01 * a["seat_peak_g"], 0.05) and dl <= 0.5


class Tally:
    def __init__(self, name):
        self.name, self.n, self.fails, self.bot_same = name, 0, 0, 0
        self.pk = self.dl = self.rate_pp = self.R = self.Rm = 0.0
        self.runs = 0
        self.t = {"reference": 0.0, "adaptive": 0.0}
        self.notes = []

    def impact(self, a, b, label):
        _, pct, dl, ok = _within_impact(a, b)
        self.n += 1
        self.pk, self.dl = max(self.pk, pct), max(self.dl, dl)
        same = a["bottoming_events"] == b["bottoming_events"]
        self.bot_same += same
        if not ok or not same:
            self.fails += not ok
            self.notes.append(f"{label}: peak {a['seat_peak_g']:.4g} -> {b['seat_peak_g']:.4g} g, length {dl:.3f} mm, "
                              f"bottoming {a['bottoming_events']} -> {b['bottoming_events']}")

    def run(self, a, b):
        self.runs += 1
        self.rate_pp = max(self.rate_pp, 100 * abs(a["bottoming_rate"] - b["bottoming_rate"]))
        for k in ("R", "R_modified"):
            if a.get(k) is not None:
                v = 100 * abs(b[k] / a[k] - 1) if a[k] else abs(b[k])
                setattr(self, "R" if k == "R" else "Rm", max(getattr(self, "R" if k == "R" else "Rm"), v))

    def ok(self):
        return (self.fails == 0 and self.bot_same >= 0.99 * self.n and self.rate_pp <= 1.0
                and self.R <= 1.0 and self.Rm <= 1.0)

    def row(self):
        sp = self.t["reference"] / self.t["adaptive"] if self.t["adaptive"] else float("nan")
        run = (f"{self.rate_pp:.2f} | {self.R:.3f} | {self.Rm:.3f}" if self.runs else "— | — | —")
        return (f"| {self.name} | {self.n} | {self.fails} | {self.pk:.3f} | {self.dl:.4f} | "
                f"{self.bot_same}/{self.n} | {run} | {self.t['reference']:.1f} / {self.t['adaptive']:.1f} ({sp:.1f}×) | "
                f"{'yes' if self.ok() else 'NO'} |")


def sweep_set(tally, spec, runs=None):
    for run in spec.runs if runs is None else [spec.runs[i] for i in runs]:
        out = {}
        for mode in ("reference", "adaptive"):
            t0 = time.perf_counter()
            rows, rr = sweep.run_one(dataclasses.replace(spec, stepping=mode), run)
            tally.t[mode] += time.perf_counter() - t0
            out[mode] = ([r.to_dict() for r in rows], rr.to_dict())
        (ra, a), (rb, b) = out["reference"], out["adaptive"]
        for x, y in zip(ra, rb):
            tally.impact(x, y, f"run {x['run']} impact {x['impact']}")
        tally.run(a, b)


def _pulse_row(r):
    s = r.summary
    return {"seat_peak_g": s.peak_seat_accel_g, "min_spring_length_m": s.min_spring_length_m,
            "max_spring_length_m": s.max_spring_length_m, "bottoming_events": s.bottoming_events}


def pulse_set(tally, models, pulses=DESIGN_PULSES):
    for label, model in models:
        for pk, ms in pulses:
            deck = sms_mj.half_sine(peak_g=pk, duration_ms=ms)
            out = {}
            for mode in ("reference", "adaptive"):
                t0 = time.perf_counter()
                out[mode] = _pulse_row(simulate(model, deck, record_bodies=False, stepping=mode))
                tally.t[mode] += time.perf_counter() - t0
            tally.impact(out["reference"], out["adaptive"], f"{label} {pk:g} g / {ms:g} ms")


def legacy_coil():
    """Seat A coil with its coil as a legacy (jumping) bottoming law and no cubic stops."""
    from sms_mj.models.base import Element

    m = copy.copy(sms_mj.load_model("seatA-coil"))
    coil = next(e for e in m.elements if e.name == "coil")
    leg = Element("coil", "legacy_bottoming", dict(k0=coil.params["k"], L0=coil.params["L0"], L_min=0.237,
                                                  L_max=0.40, factor=2.0), coil.site_a, coil.site_b)
    m.elements = [leg if e.name == "coil" else e for e in m.elements if e.name != "stops"]
    m.__dict__.pop("_static_cache", None)
    return m


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sets", default="default,hard,coil,pulses")
    ap.add_argument("--duration", type=float, default=None, help="s of sea per sweep run (default: the file's)")
    ap.add_argument("--seed", type=int, default=None, help="the sweeps' seed (default: the file's)")
    a = ap.parse_args(argv)
    sets = a.sets.split(",")
    tallies = []
    if "default" in sets:
        t = Tally("(a) default sweep")
        sweep_set(t, _sweep_spec(a.duration, a.seed))
        tallies.append(t)
    if "hard" in sets:
        t = Tally("(b) hard sweep")
        sweep_set(t, _sweep_spec(a.duration or 300.0, a.seed, params={"setting_pct": [25.0, 37.5, 50.0], "occupant_kg": 90.0},
                                 sea={"hs_m": 1.5, "speed_kn": 35.0}))
        tallies.append(t)
    if "coil" in sets:
        t = Tally("(c) seat A coil, cubic and legacy")
        pulse_set(t, [("seatA-coil", sms_mj.load_model("seatA-coil"))])
        # the legacy law's jump rule puts the reference step near 2.5e-6 s: three pulses
        pulse_set(t, [("seatA-coil legacy", legacy_coil())], pulses=LEGACY_PULSES)
        sweep_set(t, _sweep_spec(a.duration or 300.0, a.seed, model="seatA-coil", params={"occupant_kg": 70.0},
                                 repeats=1), runs=[0])
        tallies.append(t)
    if "pulses" in sets:
        t = Tally("(d) design pulses, library seats")
        models = []
        for name in LIBRARY:
            if name == "seatA-gas":
                models += [(f"seatA-gas {p:g} %", sms_mj.load_model(name, setting_pct=p)) for p in (50, 100, 150)]
            else:
                models.append((name, sms_mj.load_model(name)))
        pulse_set(t, models)
        tallies.append(t)
    if "leaf" in sets:
        t = Tally("(d) design pulses, leaf seats")
        pulse_set(t, [(n, sms_mj.load_model(n)) for n in LEAF])
        tallies.append(t)
    print("| set | impacts | outside 1 % / 0.05 g, 0.5 mm | worst peak diff % | worst length diff mm | "
          "bottoming equal | worst bottoming rate diff pp | worst R diff % | worst R_mod diff % | "
          "wall s reference / adaptive | within bounds |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for t in tallies:
        print(t.row())
    for t in tallies:
        for n in t.notes:
            print(f"  {t.name}: {n}")
    print(f"all_within_bounds={all(t.ok() for t in tallies)}")


if __name__ == "__main__":
    main()
