"""Command line: ``sms-mj <subcommand> [--json] [--out DIR]``.

Exit code 2 with one message on stderr for bad input or a simulation that blew up; files are
written to temporary names and renamed, so a failed run leaves nothing behind.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

from . import G, __version__
from .errors import InputError, InstabilityError


def _common(p):
    p.add_argument("--json", action="store_true", help="print one JSON object on stdout, nothing else")
    p.add_argument("--out", type=Path, help="directory for output files")


def _model_args(p):
    p.add_argument("--model", default="sdof", help="registered model: sdof, drop, linkage-f3 (default sdof)")
    p.add_argument("--fn-hz", type=float, help="sdof: natural frequency, Hz (default 2)")
    p.add_argument("--zeta", type=float, help="sdof: damping ratio (default 1)")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="any model parameter (SI units), repeatable")
    p.add_argument("--seat", help="a library seat (sms-mj seats) or a seat structure TOML (with a [seat] table)")
    p.add_argument("--setting", type=float, help="with --seat: spring setting, %% of the occupant's weight (0–200)")
    p.add_argument("--occupant-kg", type=float, help="with --seat: occupant mass on the seat, kg (30–200)")


def _load_seat(a):
    """The --seat structure with --setting/--occupant-kg applied (one structure for both solvers)."""
    from . import seats

    return seats.load(a.seat, setting_pct=a.setting, occupant_kg=a.occupant_kg)


def _build_model(a, *, extra=None):
    from .models import MODELS, build

    if getattr(a, "seat", None) is not None:
        from .models.from_structure import seat_from_structure

        if a.param or a.fn_hz is not None or a.zeta is not None:
            raise InputError("--seat takes its parameters from the file; --param/--fn-hz/--zeta do not apply")
        st = _load_seat(a)
        return seat_from_structure(st, seat_node=st.seat["seat_node"])
    if getattr(a, "setting", None) is not None or getattr(a, "occupant_kg", None) is not None:
        raise InputError("--setting and --occupant-kg need --seat (a seat with a [seat] table)")

    if a.model not in MODELS:
        raise InputError(f"--model {a.model!r} is unknown: accepted {', '.join(sorted(MODELS))}")
    params = {}
    for item in a.param:
        if "=" not in item:
            raise InputError(f"--param {item!r}: expected NAME=VALUE")
        k, v = item.split("=", 1)
        try:
            params[k.strip()] = float(v)
        except ValueError:
            params[k.strip()] = v.strip()
    if a.model == "sdof":
        params.setdefault("fn_hz", a.fn_hz)
        params.setdefault("zeta", a.zeta)
    elif a.fn_hz is not None or a.zeta is not None:
        raise InputError(f"--fn-hz/--zeta apply to the sdof model only; use --param for {a.model}")
    params.update(extra or {})
    try:
        return build(a.model, **params)
    except ValueError as e:
        raise InputError(f"model {a.model}: {e}") from None


PULSE_CHANNELS = {"heave": "az", "surge": "ax", "pitch": "pitch_acc"}


def _check_pulse(a):
    """--peak-g and --duration-ms must be finite and positive."""
    for name, v in (("--peak-g", a.peak_g), ("--duration-ms", a.duration_ms)):
        if not (np.isfinite(v) and v > 0):
            raise InputError(f"{name} {v!r} is out of range: accepted > 0")


def _deck(a, model):
    from .deck import HalfSine, DeckExcitation, drop_test_deck
    from .io import read_record

    if a.record is not None and a.pulse is not None:
        raise InputError("give either --pulse or --record, not both")
    if a.record is not None:
        return read_record(a.record, units=a.units)
    pulse = a.pulse
    if pulse is None and model.name in ("sdof", "drop"):
        pulse = "half-sine"
    if pulse is None:
        return DeckExcitation()
    if pulse != "half-sine":
        raise InputError(f"--pulse {pulse!r}: accepted half-sine")
    _check_pulse(a)
    hs = HalfSine(a.peak_g * G, a.duration_ms / 1000.0)
    if a.drop:
        return drop_test_deck(hs)
    ch = PULSE_CHANNELS[a.channel]
    if ch == "pitch_acc":
        hs = HalfSine(a.peak_g, a.duration_ms / 1000.0)  # rad/s² for pitch
    return DeckExcitation(**{ch: hs})


def _emit(a, obj, text):
    if a.json:
        sys.stdout.write(json.dumps(obj, default=_default) + "\n")
    else:
        sys.stdout.write(text + "\n")


def _default(o):
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    raise TypeError(type(o))


def cmd_simulate(a):
    from .io import write_csv, write_json
    from .simulate import simulate

    if a.solver == "fem":
        return _simulate_fem(a)
    model = _build_model(a)
    deck = _deck(a, model)
    if a.duration is not None:
        duration = a.duration
    elif model.name == "linkage-f3":
        duration = 5.0
    else:
        duration = deck.duration + 2.0
    res = simulate(model, deck, duration=duration, dt=a.dt, integrator=a.integrator,
                   lowpass_hz=a.lowpass_hz)
    s = dict(res.summary)
    s["model"] = model.name
    if getattr(a, "seat", None) is not None:
        s["peak_seat_accel_horizontal_g"] = s["peak_seat_accel_x_g"]
    if a.metrics:
        s["metrics"] = _simulation_metrics(a, res)
    if a.out:
        cols = [res.t, res.deck["ax"], res.deck["az"], res.deck["pitch_acc"], res.seat_acc[:, 0], res.seat_acc[:, 2]]
        header = ["t", "deck_ax", "deck_az", "deck_pitch_acc", "seat_ax", "seat_az"]
        for i, n in enumerate(res.element_names):
            cols += [res.lengths[:, i], res.rates[:, i], res.forces[:, i]]
            header += [f"{n}_length", f"{n}_rate", f"{n}_force"]
        if res.angle is not None:
            cols.append(res.angle)
            header.append("theta")
        write_csv(a.out / "timeseries.csv", header, cols)
        write_json(a.out / "summary.json", s)
    if a.rerun is not None:
        from .recording import write_recording

        path = Path("logs") / f"{model.name}.rrd" if a.rerun == "" else Path(a.rerun)
        write_recording(res, path, tendon_points=_tendon_points(model, res))
        s["recording"] = str(path)
    text = (f"{model.name}: peak seat acceleration {s['peak_seat_accel_g']:.3f} g at {s['time_of_peak_s']:.3f} s, "
            f"TF {s['transmissibility'] if s['transmissibility'] is None else round(s['transmissibility'], 4)}, "
            f"spring length {s['min_spring_length_m']:.4g}–{s['max_spring_length_m']:.4g} m, "
            f"{s['bottoming_events']} bottoming events, dt {s['dt_s']:.3g} s")
    if "theta_start_deg" in s:
        text += f", θ {s['theta_start_deg']:.3f}° → {s['theta_end_deg']:.3f}°"
    _emit(a, s, text)


def _simulate_fem(a):
    """`simulate --seat FILE --solver fem`: the same file and deck input in the reference FEM.

    The FEM works in the inertial frame; the seat acceleration is rotated into deck axes
    (R(θ_d)ᵀ a) so that its keys mean what the MuJoCo run's keys mean."""
    from fem_reference.excitation import Channel, read_deck_csv

    from .cross import fem_seat_run

    if a.seat is None:
        raise InputError("--solver fem needs --seat FILE.toml (the FEM runs structure files)")
    if a.drop:
        raise InputError("--solver fem: the drop-test mode is not available in the FEM yet")
    s = _load_seat(a)
    if a.record is not None:
        chans = read_deck_csv(a.record, a.units)
        t_end = max(float(c.t[-1]) for c in chans.values())
    else:
        _check_pulse(a)
        name = PULSE_CHANNELS[a.channel]
        peak = a.peak_g * (G if name != "pitch_acc" else 1.0)
        chans = {name: Channel("half-sine", peak=peak, duration=a.duration_ms / 1000, start=0.0)}
        t_end = a.duration_ms / 1000
    duration = a.duration if a.duration is not None else t_end + 2.0
    dt = a.dt or 5e-4
    r, motion = fem_seat_run(s, chans, duration=duration, dt=dt, lowpass_hz=a.lowpass_hz)
    j = s.node_index(s.seat["seat_node"])
    th = motion.origin(r.t)[3]
    c, sn = np.cos(th), np.sin(th)
    ax_i, ay_i = r.qdd[:, 3 * j], r.qdd[:, 3 * j + 1]
    ax, ay = c * ax_i + sn * ay_i, -sn * ax_i + c * ay_i
    deck_z = chans["az"](r.t)[0] if "az" in chans else np.zeros_like(r.t)
    k = int(np.argmax(ay))
    dpk = float(deck_z.max())
    out = {"solver": "fem", "structure": s.name, "peak_seat_accel_g": float(ay[k] / G), "time_of_peak_s": float(r.t[k]),
           "peak_seat_accel_horizontal_g": float(np.max(np.abs(ax)) / G), "peak_deck_accel_g": dpk / G,
           "transmissibility": float(ay[k] / dpk) if dpk > 0 else None, "dt_s": dt}
    if s.seat.get("spring"):
        L = r.lengths[s.seat["spring"]]
        out.update(min_spring_length_m=float(L.min()), max_spring_length_m=float(L.max()))
    _emit(a, out, f"{s.name} (FEM): peak seat acceleration {out['peak_seat_accel_g']:.3f} g at "
                  f"{out['time_of_peak_s']:.3f} s, horizontal {out['peak_seat_accel_horizontal_g']:.3f} g")


def _simulation_metrics(a, res):
    from .injury.records import SeatRecord
    from .injury.report import seat_metrics
    from .injury.shock import find_impacts

    exposure = _exposure(a)
    rec = SeatRecord(res.t, {"ax": res.seat_acc[:, 0], "az": res.seat_acc[:, 2]}, label="simulated seat")
    windows = find_impacts(rec.get("az"), rec.fs)
    deck_az = res.deck["az"]
    m, _ = seat_metrics(rec, exposure, iso2631_5=a.iso2631_5, windows=windows, deck_peak=float(deck_az.max()),
                        deck_impact_peaks=[float(deck_az[i0:i1].max()) for i0, i1 in windows])
    return m


def _tendon_points(model, res):
    """End points of every element over time, shape (n, n_elements, 2, 3), m."""
    import mujoco

    m = model.compile()
    d = mujoco.MjData(m)
    out = np.zeros((res.t.size, len(model.elements), 2, 3))
    ids = [(m.site(e.site_a).id, m.site(e.site_b).id) for e in model.elements]
    for k in range(res.t.size):
        d.qpos[:] = res.qpos[k]
        mujoco.mj_kinematics(m, d)
        for i, (sa, sb) in enumerate(ids):
            out[k, i, 0] = d.site_xpos[sa]
            out[k, i, 1] = d.site_xpos[sb]
    return out


def cmd_static(a):
    from .simulate import static_equilibrium

    model = _build_model(a)
    loads = dict(model.loads)
    if a.load_n is not None:
        if not np.isfinite(a.load_n):
            raise InputError(f"--load-n {a.load_n!r} must be finite")
        if not loads:
            raise InputError(f"--load-n: model {model.name} has no load point")
        body = next(iter(loads))
        loads = {body: (0.0, 0.0, a.load_n)}
    q = static_equilibrium(model, with_loads=True, extra_load=loads)
    out = dict(model=model.name, qpos=list(map(float, q)), loads_n={k: list(v) for k, v in loads.items()})
    if model.angle_joint is not None:
        j = model.compile().joint(model.angle_joint)
        out["theta_deg"] = math.degrees(q[j.qposadr[0]] + model.angle_offset)
    if a.out:
        from .io import write_json

        write_json(a.out / "static.json", out)
    _emit(a, out, f"{model.name}: static equilibrium " + (f"θ = {out['theta_deg']:.4f}°" if "theta_deg" in out else f"qpos = {out['qpos']}"))


def cmd_transmissibility(a):
    from .io import atomic_write, write_csv, write_json
    from .transmissibility import plot, transmissibility_curves

    _check_pulse(a)
    if not (2 <= a.points <= 2000):
        raise InputError(f"--points {a.points} is out of range: accepted 2..2000")
    c = transmissibility_curves(peak_g=a.peak_g, duration_ms=a.duration_ms, n_fn=a.points)
    if a.out:
        write_json(a.out / "transmissibility.json", c)
        header = ["fn_hz", "R"] + [f"tf_zeta_{z:g}" for z in c["zeta"]]
        write_csv(a.out / "transmissibility.csv", header, [c["fn_hz"], c["R"][0], *c["tf"]])
        atomic_write(a.out / "transmissibility.png", lambda p: plot(c, p))
    text = "\n".join(f"zeta {z:g}: max TF {max(tf):.3f}" for z, tf in zip(c["zeta"], c["tf"]))
    _emit(a, c, text)


def cmd_modes(a):
    from .analysis import natural_frequencies

    model = _build_model(a)
    nf = natural_frequencies(model)
    out = dict(model=model.name, **nf)
    text = (f"{model.name}: linearised {['%.4g' % f for f in nf['linearised_hz'][:3]]} Hz, "
            f"FFT {['%.4g' % f for f in nf['fft_hz'][:3]]} Hz")
    if getattr(a, "seat", None) is not None:
        from fem_reference import assembly, modal
        from fem_reference.static import model_with_loads

        st = _load_seat(a)
        fm = assembly.Model(st)
        fem = modal.modes(model_with_loads(fm, P=np.zeros(fm.ndof)), count=3).frequencies_hz.tolist()
        out["frequencies_hz"] = {"mujoco_linearised": nf["linearised_hz"][:3], "fft": nf["fft_hz"][:3], "fem": fem}
        text += f", FEM {['%.4g' % f for f in fem]} Hz (about the unloaded equilibrium, like the MuJoCo model)"
    _emit(a, out, text)


def _exposure_args(p):
    g = p.add_argument_group("exposure (ISO 2631-5, EU directive); defaults: the chapter-5 case study")
    g.add_argument("--age", type=float, default=24.0, help="age at first exposure, years (default 24)")
    g.add_argument("--sex", choices=("male", "female"), default="male", help="default male")
    g.add_argument("--hours-per-day", type=float, default=0.5, help="daily exposure, h (default 0.5)")
    g.add_argument("--days-per-year", type=float, default=30.0, help="exposure days per year (default 30)")
    g.add_argument("--years", type=float, default=2, help="years of exposure (default 2)")
    g.add_argument("--iso2631-5", dest="iso2631_5", choices=("2004", "2018"), default="2004",
                   help="ISO 2631-5 edition (default 2004, with the modified age/sex method)")


def _exposure(a):
    from .injury import Exposure

    return Exposure(age=a.age, sex=a.sex, hours_per_day=a.hours_per_day, days_per_year=a.days_per_year,
                    years=a.years)


def _impact_spans(text):
    spans = []
    for part in text.split(","):
        try:
            t0, t1 = (float(v) for v in part.split(":"))
        except ValueError:
            raise InputError(f"--impacts {text!r}: each window is start:end in s, comma-separated "
                             f"(bad part {part!r})") from None
        spans.append((t0, t1))
    return spans


def cmd_metrics(a):
    from .injury.records import read_seat_record
    from .injury.report import seat_metrics, summary_text
    from .injury.shock import find_impacts, windows_from_times
    from .io import write_csv, write_json

    exposure = _exposure(a)
    rec = read_seat_record(a.record, units=a.units, accelerometer=a.accelerometer)
    windows = (windows_from_times(rec.t, _impact_spans(a.impacts)) if a.impacts
               else find_impacts(rec.get("az"), rec.fs))
    deck_peak = deck_peaks = None
    if a.deck:
        deck = read_seat_record(a.deck, units=a.units, accelerometer=a.accelerometer)
        dz = np.interp(rec.t, deck.t, deck.get("az"))
        deck_peak = float(dz.max())
        deck_peaks = [float(dz[i0:i1].max()) for i0, i1 in windows]
    m, (tl, lum) = seat_metrics(rec, exposure, iso2631_5=a.iso2631_5, windows=windows,
                                deck_peak=deck_peak, deck_impact_peaks=deck_peaks)
    if a.lumbar_out:
        z = np.zeros_like(tl)
        write_csv(a.lumbar_out, ["t", "alx", "aly", "alz"], [tl, lum.get("alx", z), lum.get("aly", z), lum["alz"]])
    if a.out:
        write_json(a.out / "metrics.json", m)
    _emit(a, m, summary_text(m))


def cmd_impacts(a):
    from .injury.records import read_seat_record
    from .io import write_csv, write_json
    from .waves import impacts as wi

    rec = read_seat_record(a.record, units=a.units, accelerometer=a.accelerometer)
    if "az" not in rec.channels:
        raise InputError(f"record {a.record}: a vertical channel az is required")
    if a.threshold_g <= 0:
        raise InputError(f"--threshold-g {a.threshold_g}: accepted > 0")
    chans = {}
    for k, v in rec.channels.items():
        v = wi.moving_average(v, a.moving_average)
        chans[k] = wi.lowpass(v, rec.fs, a.lowpass_hz) if a.lowpass_hz else v
    found = wi.segment(rec.t, chans["az"], ax=chans.get("ax"), threshold=a.threshold_g * G, end=a.end)
    out = {"record": str(a.record), "fs_hz": rec.fs, "impacts": found}
    if a.out:
        write_json(a.out / "impacts.json", out)
        write_csv(a.out / "impacts.csv", ["t", "az", "az_cut", "az_halfsine"],
                  [rec.t, chans["az"], wi.cut_record(rec.t, chans["az"], found), wi.halfsine_record(rec.t, found)])
        f, A = wi.spectrum(chans["az"], rec.fs)
        write_csv(a.out / "spectrum.csv", ["f_hz", "amplitude_m_s2"], [f, A])
    lines = [f"{len(found)} impacts in {a.record}"]
    for i, m in enumerate(found, 1):
        lines.append(f"  {i}: {m['t_start']:.3f}–{m['t_end']:.3f} s, peak {m['peak_g']:.3f} g, "
                     f"{m['duration_ms']:.1f} ms, Δv {m['dv_m_s']:.3f} m/s (half-sine {m['halfsine_dv_error_pct']:+.2f} %)")
    _emit(a, out, "\n".join(lines))


def cmd_sweep(a):
    from . import sweep

    if a.workers is not None and not 1 <= a.workers <= 1024:
        raise InputError(f"--workers {a.workers}: accepted 1–1024")
    if a.scheduler and a.workers:
        raise InputError("--workers and --scheduler: give one (the cluster has its own workers)")
    if a.rerun_worst is not None and a.rerun_worst < 0:
        raise InputError(f"--rerun-worst {a.rerun_worst}: accepted ≥ 0")
    if a.file is None:  # the embedded default: the main job in miniature
        a.file = Path(__file__).resolve().parent / "data" / "default-sweep.toml"
        a.out = a.out or Path("sweeps") / "default"
        a.rerun_worst = 1 if a.rerun_worst is None else a.rerun_worst
    a.out = a.out or Path("sweeps") / a.file.stem
    a.rerun_worst = a.rerun_worst or 0
    spec = sweep.load(a.file)
    s = sweep.run_sweep(spec, a.out, workers=a.workers, scheduler=a.scheduler, progress=not a.json)
    if a.rerun_worst:
        import pyarrow.parquet as pq

        imp = pq.read_table(a.out / "impacts.parquet").to_pylist()
        worst = sorted(imp, key=lambda r: -r["seat_peak_g"])[: a.rerun_worst]
        s["reruns"] = [sweep.rerun_impact(spec, r["run"], r["impact"],
                                          Path("logs") / f"sweep-run{r['run']:05d}-impact{r['impact']:04d}.rrd")
                       for r in worst]
    text = (f"{s['runs']} runs ({s['runs_this_call']} now), {s['impacts']} impacts, {s['wall_s']:.1f} s, "
            f"{s['impacts_per_s']:.1f} impacts/s; results in {a.out}")
    for row in s["table"]:
        text += "\n  " + ", ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}" for k, v in row.items())
    text += f"\nplots: {', '.join(str(a.out / p) for p in s['plots'])}"
    if s.get("reruns"):
        text += f"\ntraces (rerun viewer: rerun FILE): {', '.join(s['reruns'])}"
    _emit(a, s, text)


def cmd_recommend(a):
    from . import sweep

    spec = sweep.load(a.file)
    s = sweep.run_sweep(spec, a.out, workers=a.workers, progress=not a.json)
    recs = sweep.recommend(spec, s, a.param)
    out = {"sweep": spec["source"], "param": a.param, "recommendations": recs}
    lines = []
    for r in recs:
        where = ", ".join(f"{k.split('_', 1)[1]}={v}" for k, v in r.items() if k.startswith(("param_", "sea_")))
        if r["setting"] is None:
            lines.append(f"{where}: no setting avoids bottoming")
        else:
            m = r["risk_margin"]
            lines.append(f"{where}: {a.param} = {r['setting']} (R_mod {r['R_modified']:.3f}, P {100 * r['probability_modified']:.1f} %"
                         + (f", margin ΔR {m:.3f})" if m is not None else ")"))
    _emit(a, out, "\n".join(lines))


def cmd_clt(a):
    from . import clt

    if not 0 < a.ply_thickness_mm <= 5:
        raise InputError(f"--ply-thickness-mm {a.ply_thickness_mm}: accepted 0 < t ≤ 5 mm")
    if not 0 < a.width_m <= 2:
        raise InputError(f"--width-m {a.width_m}: accepted 0 < b ≤ 2 m")
    p = clt.plate(a.ply_thickness_mm / 1000, a.width_m)
    out = {"A": p["A"].tolist(), "B": p["B"].tolist(), "D": p["D"].tolist(), "units": {"A": "N/m", "B": "N", "D": "N·m"},
           "plies": p["plies"], "thickness_m": p["thickness_m"], "EA_N": p["EA_N"], "EI_N_m2": p["EI_N_m2"],
           "eq_5_8": clt.EQ_5_8, "thickness_study": clt.thickness_study()}
    text = (f"{p['plies']} plies × {a.ply_thickness_mm:g} mm = {1e3 * p['thickness_m']:.2f} mm; "
            f"A11 {p['A'][0, 0]:.4g} N/m, D11 {p['D'][0, 0]:.4g} N·m; EA {p['EA_N']:.4g} N, EI {p['EI_N_m2']:.4g} N·m²")
    for r in out["thickness_study"]:
        text += (f"\n  {r['reading']}: {r['thickness_mm']:.2f} mm, A11 {100 * r['A11_vs_eq_5_8']:+.2f} %, "
                 f"D11 {100 * r['D11_vs_eq_5_8']:+.2f} % vs eq. 5.8")
    _emit(a, out, text)


def cmd_design_pulses(a):
    from .waves.pulses import DESIGN_PULSES, halfsine_dv

    rows = [{"peak_g": pk, "duration_ms": ms, "dv_m_s": halfsine_dv(pk * G, ms / 1000)} for pk, ms in DESIGN_PULSES]
    out = {"pulses": rows, "g_m_s2": G}
    if a.out:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        from .io import atomic_write, write_json

        T, P = np.meshgrid(np.linspace(50, 500, 200), np.linspace(1, 12, 200))
        fig, ax = plt.subplots(figsize=(6, 4.5))
        cs = ax.contour(T, P, halfsine_dv(P * G, T / 1000), levels=np.arange(1, 16))
        ax.clabel(cs, fmt="%.0f m/s", fontsize=7)
        ax.plot([r["duration_ms"] for r in rows], [r["peak_g"] for r in rows], "ko", label="table 4.5")
        ax.set_xlabel("impact duration [ms]")
        ax.set_ylabel("peak acceleration [g]")
        ax.set_title("Δv = 2 a_p T / π (eq. 4.5)")
        ax.legend()
        atomic_write(a.out / "dv_contours.png", lambda p: fig.savefig(p, format="png", dpi=110))
        plt.close(fig)
        write_json(a.out / "design_pulses.json", out)
    _emit(a, out, "\n".join(f"{r['peak_g']} g, {r['duration_ms']} ms: Δv {r['dv_m_s']:.3f} m/s" for r in rows))


def cmd_halfsine_study(a):
    from .injury.records import read_seat_record
    from .io import write_csv, write_json
    from .waves import validity

    for f in a.fn_hz:
        if not 0.1 <= f <= 20:
            raise InputError(f"--fn-hz {f}: accepted 0.1–20 Hz")
    if a.record:
        rec = read_seat_record(a.record, units=a.units)
        if "az" not in rec.channels:
            raise InputError(f"record {a.record}: a vertical channel az is required")
        t, az, source = rec.t, rec.channels["az"], str(a.record)
    else:
        t, az = validity.synthetic_knrm_record()
        source = "synthetic record after table 4.1 / figure 4.8 (not the measured KNRM record)"
    out = validity.study(t, az, fn_hz=tuple(a.fn_hz), end=a.end)
    out["record"] = source
    if a.out:
        write_json(a.out / "halfsine_study.json", out)
        if not a.record:
            write_csv(a.out / "synthetic-knrm.csv", ["t", "az"], [t, az])
        cols = {k: [] for k in ("impact", "fn_hz", "input", "peak_seat_accel_m_s2", "time_of_peak_s",
                                "min_spring_length_m", "time_of_min_length_s")}
        for r in out["rows"]:
            for name, v in r["inputs"].items():
                cols["impact"].append(r["impact"])
                cols["fn_hz"].append(r["fn_hz"])
                cols["input"].append(name)
                for k in ("peak_seat_accel_m_s2", "time_of_peak_s", "min_spring_length_m", "time_of_min_length_s"):
                    cols[k].append(v[k])
        write_csv(a.out / "halfsine_study.csv", list(cols), [np.array(v, dtype=object) for v in cols.values()])
    _emit(a, out, "\n".join([f"record: {source}"] + validity.summary_lines(out)))


def cmd_sea_state(a):
    from .io import write_csv, write_json
    from .waves import seastate

    if a.craft not in seastate.CRAFTS:
        raise InputError(f"--craft {a.craft!r}: accepted {', '.join(seastate.CRAFTS)}")
    if a.duration_s > 86400:
        raise InputError(f"--duration-s {a.duration_s}: accepted up to 86400 s")
    if a.tp_s is not None and a.tp_s <= 0:
        raise InputError(f"--tp-s {a.tp_s}: accepted > 0")
    times, peaks, durations, st = seastate.impact_sequence(
        seastate.CRAFTS[a.craft], speed_kn=a.speed_kn, hs_m=a.hs_m, tp_s=a.tp_s, duration_s=a.duration_s,
        seed=a.seed, heading_deg=a.heading_deg, p_slam=a.p_slam, spectrum=a.spectrum)
    out = dict(st, speed_kn=a.speed_kn, hs_m=a.hs_m, duration_s=a.duration_s, seed=a.seed)
    if a.out:
        t, az = seastate.deck_record(times, peaks, durations, a.duration_s)
        if a.format == "parquet":
            import pyarrow as pa
            import pyarrow.parquet as pq

            from .io import atomic_write
            atomic_write(a.out / "deck.parquet", lambda p: pq.write_table(pa.table({"t": t, "az": az}), p))
            rec = a.out / "deck.parquet"
        else:
            write_csv(a.out / "deck.csv", ["t", "az"], [t, az])
            rec = a.out / "deck.csv"
        write_csv(a.out / "impacts.csv", ["t_impact_s", "peak_g", "duration_ms"], [times, peaks / G, durations * 1000])
        write_json(a.out / "sea_state.json", out)
        out["record"] = str(rec)
    text = (f"{a.craft} at {a.speed_kn:g} kn in H1/3 = {a.hs_m:g} m: {st['impacts']} impacts in {a.duration_s:g} s "
            f"({st['impact_rate_per_min']:.1f}/min), mean peak {st['mean_peak_g']:.2f} g, A1/10 {st['a1_10_g']:.2f} g "
            f"(Savitsky–Brown {st['savitsky_brown_a1_10_g']:.2f} g)")
    for w in st["warnings"]:
        text += f"\n  warning: {w}"
    _emit(a, out, text)


def _fem_load(a):
    from fem_reference import structure

    return structure.load(a.file)


def _node_table(s, q):
    return {n: {"u": float(q[3 * i]), "v": float(q[3 * i + 1]), "theta": float(q[3 * i + 2])}
            for i, n in enumerate(s.node_names)}


def cmd_fem_static(a):
    from fem_reference import assembly, static
    from .io import write_csv, write_json

    s = _fem_load(a)
    st = dict(s.settings["static"])
    if a.control:
        st["control"] = a.control
    if a.steps is not None:
        st["steps"] = a.steps
    if st["steps"] < 1:
        raise InputError(f"--steps {st['steps']}: accepted ≥ 1")
    m = assembly.Model(s)
    r = static.solve(m, control=st["control"], steps=st["steps"], tol=st["tol"], max_iter=st["max_iter"],
                     lambda_end=st["lambda_end"], scale=st["scale"], arc_length=st["arc_length"],
                     max_steps=st["max_steps"])
    out = {"structure": s.name, "converged": r.converged, "lambda": r.lam, "control": st["control"],
           "nodes": _node_table(s, r.q)}
    if r.message:
        out["message"] = r.message
    nodes = s.output_nodes or list(range(len(s.node_names)))
    lam = [p[0] for p in r.path]
    path = {"lambda": lam, "nodes": {s.node_names[j]: {k: [float(p[1][3 * j + c]) for p in r.path]
                                                      for c, k in enumerate(("u", "v", "theta"))} for j in nodes}}
    if a.path:
        out["path"] = path
    if a.out:
        cols, header = [np.array(lam)], ["lambda"]
        for n, d in path["nodes"].items():
            for k in ("u", "v", "theta"):
                cols.append(np.array(d[k]))
                header.append(f"{n}_{k}")
        write_csv(a.out / "path.csv", header, cols)
        write_json(a.out / "static.json", out)
        _plot_path(a.out / "path.png", s, path)
    text = (f"{s.name}: {'converged' if r.converged else 'NOT converged'} at λ = {r.lam:.6g} "
            f"({len(r.path) - 1} increments, {st['control']} control)")
    for n in [s.node_names[j] for j in nodes]:
        d = out["nodes"][n]
        text += f"\n  {n}: u {d['u']:.6g} m, v {d['v']:.6g} m, θ {d['theta']:.6g} rad"
    _emit(a, out, text)


def _plot_path(path_png, s, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .io import atomic_write

    fig, ax = plt.subplots(figsize=(6, 4))
    for n, d in path["nodes"].items():
        ax.plot(d["v"], path["lambda"], label=f"{n}: v")
        ax.plot(d["u"], path["lambda"], "--", label=f"{n}: u")
    ax.set_xlabel("displacement [m]")
    ax.set_ylabel("load factor λ [-]")
    ax.set_title(f"{s.name}: load–displacement path")
    ax.grid(True)
    ax.legend()
    atomic_write(path_png, lambda p: fig.savefig(p, format="png", dpi=120))
    plt.close(fig)


def cmd_fem_dynamic(a):
    from fem_reference import assembly, dynamic
    from fem_reference.excitation import deck_motion
    from .io import write_csv, write_json

    s = _fem_load(a)
    d = dict(s.settings["dynamic"])
    for k in ("method", "duration", "dt"):
        if getattr(a, k) is not None:
            d[k] = getattr(a, k)
    if not d["duration"] > 0 or not d["dt"] > 0 or d["dt"] > d["duration"]:
        raise InputError(f"--duration {d['duration']} / --dt {d['dt']}: need 0 < dt ≤ duration")
    m = assembly.Model(s, dynamic=True)
    motion = deck_motion(s.excitation) if s.excitation else None
    r = dynamic.simulate(m, motion, duration=d["duration"], dt=d["dt"], method=d["method"], alpha=d["alpha"],
                         rtol=d["rtol"], atol=d["atol"], start=d["start"], lowpass_hz=d["lowpass_hz"])
    nodes = s.output_nodes or [j for j in range(len(s.node_names)) if not s.fixed[j].all()]
    peaks = {}
    for j in nodes:
        ax_, ay_ = r.qdd[:, 3 * j], r.qdd[:, 3 * j + 1]
        peaks[s.node_names[j]] = {"peak_ax_m_s2": float(np.max(np.abs(ax_))), "peak_ay_m_s2": float(np.max(ay_)),
                                  "min_ay_m_s2": float(np.min(ay_)), "peak_ay_g": float(np.max(ay_) / G),
                                  "time_of_peak_ay_s": float(r.t[int(np.argmax(ay_))])}
    lengths = {n: {"min_m": float(L.min()), "max_m": float(L.max())} for n, L in r.lengths.items()}
    out = {"structure": s.name, "method": d["method"], "duration_s": d["duration"], "dt_s": d["dt"],
           "nodes": peaks, "elements": lengths, "stats": r.stats}
    if a.out:
        cols, header = [r.t], ["t"]
        for j in nodes:
            n = s.node_names[j]
            for c, k in enumerate(("u", "v", "theta")):
                cols.append(r.q[:, 3 * j + c])
                header.append(f"{n}_{k}")
            for c, k in enumerate(("ax", "ay")):
                cols.append(r.qdd[:, 3 * j + c])
                header.append(f"{n}_{k}")
        for n, L in r.lengths.items():
            cols.append(L)
            header.append(f"{n}_length")
        for n, F in r.forces.items():
            cols.append(F)
            header.append(f"{n}_force")
        write_csv(a.out / "timeseries.csv", header, cols)
        write_json(a.out / "summary.json", out)
    text = f"{s.name}: {d['method']} over {d['duration']:g} s"
    for n, pk in peaks.items():
        text += f"\n  {n}: peak vertical acceleration {pk['peak_ay_g']:.4g} g at {pk['time_of_peak_ay_s']:.4g} s"
    for n, L in lengths.items():
        text += f"\n  {n}: length {L['min_m']:.6g}–{L['max_m']:.6g} m"
    _emit(a, out, text)


def cmd_fem_modes(a):
    from fem_reference import assembly, modal

    s = _fem_load(a)
    st = dict(s.settings["modes"])
    if a.count is not None:
        if a.count < 1:
            raise InputError(f"--count {a.count}: accepted ≥ 1")
        st["count"] = a.count
    r = modal.modes(assembly.Model(s), count=st["count"], about=st["about"])
    out = {"structure": s.name, "frequencies_hz": r.frequencies_hz.tolist(), "about": st["about"]}
    _emit(a, out, f"{s.name}: natural frequencies " + ", ".join(f"{f:.6g}" for f in r.frequencies_hz) + " Hz")


def cmd_seats(a):
    from . import seats

    out = {"seats": [seats.summary(n) for n in seats.SEATS]}
    _emit(a, out, "\n".join(f"{s['name']}: {s['title']} ({s['file']}); seat node {s['seat_node']}, spring "
                            f"{s['spring']}, occupant {s['occupant_kg']:g} kg"
                            + (f", setting {s['setting_pct']:g} %" if s["setting_element"] else ", no setting")
                            for s in out["seats"]))


def cmd_case_study(a):
    from . import case_study
    from .io import write_json

    rec = None
    if a.record is not None:
        from .injury.records import read_seat_record
        r = read_seat_record(a.record, units=a.units)
        rec = (r.t, r.channels["az"], r.channels.get("ax"), str(a.record))
    out = case_study.run(record=rec, occupant_kg=a.occupant_kg)
    if a.out:
        write_json(a.out / "case_study.json", out)
    _emit(a, out, case_study.table_text(out))


def cmd_seat_study(a):
    from .seats import studies

    if not 3 <= a.n <= 60:
        raise InputError(f"--n {a.n}: accepted 3–60 grid points per axis")
    res = studies.run(a.study, n=a.n)
    out = {"study": a.study}
    if a.study == "frequency-map":
        f = res["f1_hz"]
        out.update(L13_m=res["L13_m"].tolist(), Lj_m=res["Lj_m"].tolist(),
                   f1_hz=[[None if not np.isfinite(v) else float(v) for v in row] for row in f],
                   setting_pct=res["setting_pct"], occupant_kg=res["occupant_kg"],
                   f1_range_hz=[float(np.nanmin(f)), float(np.nanmax(f))] if np.isfinite(f).any() else None)
    else:
        out["rows"] = res["rows"]
    if a.out:
        out["files"] = studies.write_outputs(a.study, res, a.out)
    _emit(a, out, "\n".join(str(r) for r in out.get("rows", [])) or
          f"f1 over the map {out['f1_range_hz']} Hz; {int(np.isnan(res['f1_hz']).sum())} points not assembled")


def _validate_cross(a):
    from . import cross, seats
    from .io import write_json

    for n in a.seat or []:
        if n not in seats.SEATS:
            raise InputError(f"--seat {n!r}: accepted {', '.join(seats.SEATS)}")
    rows = cross.run_suite(a.seat or None, reduced=a.reduced)
    out = {"suite": "cross", "cases": rows, "passed": all(r["passed"] for r in rows),
           "failed": sum(not r["passed"] for r in rows)}
    if a.out:
        write_json(a.out / "validation.json", out)
    lines = [f"{'ok  ' if r['passed'] else 'FAIL'} {r['seat']} / {r['case']}: vertical {r['mujoco']['peak_vertical_g']:.3f} "
             f"vs {r['fem']['peak_vertical_g']:.3f} g ({r['rel_diff_peak_vertical']:.1e}), horizontal "
             f"{r['mujoco']['peak_horizontal_g']:.3f} vs {r['fem']['peak_horizontal_g']:.3f} g, spring "
             f"{r['diff_spring_length_m'] * 1e3:.3f} mm, time {r['diff_time_of_peak_s'] * 1e3:.2f} ms, bottoming "
             f"{r['mujoco']['bottoming_events']}/{r['fem']['bottoming_events']}" for r in rows]
    lines.append(f"{len(rows) - out['failed']}/{len(rows)} passed")
    _emit(a, out, "\n".join(lines))
    return 0 if out["passed"] else 1


def cmd_validate(a):
    from fem_reference import validation
    from .io import write_json

    if a.suite == "cross":
        return _validate_cross(a)
    if a.seat or a.reduced:
        raise InputError("--seat and --reduced belong to --suite cross")

    names = a.case or None
    for n in names or []:
        if n not in validation.CASES:
            raise InputError(f"--case {n!r}: accepted {', '.join(validation.CASES)}")
    rows = validation.run_suite(names)
    out = {"suite": a.suite, "cases": rows, "passed": all(r["passed"] for r in rows),
           "failed": sum(not r["passed"] for r in rows)}
    if a.out:
        write_json(a.out / "validation.json", out)
    lines = [f"{'ok  ' if r['passed'] else 'FAIL'} {r['name']}: {r['quantity']}: reference {r['reference']:.6g}, "
             f"value {r['value']:.6g}, error {r['rel_error']:.2e} (tolerance {r['tolerance']:.2g})" for r in rows]
    lines.append(f"{len(rows) - out['failed']}/{len(rows)} passed")
    _emit(a, out, "\n".join(lines))
    return 0 if out["passed"] else 1


def parser():
    p = argparse.ArgumentParser(prog="sms-mj", description="Shock-mitigating seat simulation on a moving deck")
    p.add_argument("--version", action="version", version=f"sms-mj {__version__}")
    sub = p.add_subparsers(dest="cmd", required=False)

    s = sub.add_parser("simulate", help="dynamic run of a seat model on a deck excitation")
    _model_args(s)
    s.add_argument("--pulse", choices=None, help="half-sine (default for sdof and drop)")
    s.add_argument("--peak-g", type=float, default=4.0, help="pulse peak, g (default 4)")
    s.add_argument("--duration-ms", type=float, default=200.0, help="pulse duration, ms (default 200)")
    s.add_argument("--channel", choices=("heave", "surge", "pitch"), default="heave",
                   help="which deck motion the pulse drives (pitch: --peak-g is read as rad/s²)")
    s.add_argument("--drop", action="store_true", help="drop-test mode: fall at Δv, the pulse stops the deck")
    s.add_argument("--record", type=Path, help="CSV deck record: t [s] and any of ax, az, pitch_acc")
    s.add_argument("--units", choices=("si", "g"), default="si", help="units of ax, az in --record")
    s.add_argument("--duration", type=float, help="simulated time, s")
    s.add_argument("--dt", type=float, help="time step, s (default: from the stiffest element)")
    s.add_argument("--integrator", default="RK4", help="RK4 (default), euler, implicitfast, implicit")
    s.add_argument("--lowpass-hz", type=float, help="zero-phase Butterworth low-pass of accelerations, Hz")
    s.add_argument("--rerun", nargs="?", const="", help="write a rerun recording (default logs/<model>.rrd)")
    s.add_argument("--solver", choices=("mujoco", "fem"), default="mujoco",
                   help="with --seat: mujoco (default) or the reference FEM on the same file")
    s.add_argument("--metrics", action="store_true",
                   help="add the injury and exposure metrics of the seat acceleration (key 'metrics')")
    _exposure_args(s)
    _common(s)
    s.set_defaults(func=cmd_simulate)

    me = sub.add_parser("metrics", help="injury and exposure metrics of a seat acceleration record")
    me.add_argument("--record", type=Path, required=True,
                    help="CSV: t [s] and any of ax, ay, az (m/s², kinematic: 0 at rest)")
    me.add_argument("--units", choices=("si", "g"), default="si", help="units of ax, ay, az in --record")
    me.add_argument("--accelerometer", action="store_true",
                    help="the record is raw specific force (+1 g at rest on z); g is subtracted from az")
    me.add_argument("--deck", type=Path, help="deck record (same format) for transmissibility factors")
    me.add_argument("--impacts", help="impact windows 't0:t1,t0:t1' in s (default: found from az)")
    me.add_argument("--lumbar-out", type=Path, help="CSV of the lumbar responses at 160 Hz: t, alx, aly, alz")
    _exposure_args(me)
    _common(me)
    me.set_defaults(func=cmd_metrics)

    st = sub.add_parser("static", help="static equilibrium under gravity, preload and a load")
    _model_args(st)
    st.add_argument("--load-n", type=float, help="vertical load at the load point, N (default: the model's)")
    _common(st)
    st.set_defaults(func=cmd_static)

    t = sub.add_parser("transmissibility", help="shock transmissibility curves (figures 2.3, 2.4)")
    t.add_argument("--peak-g", type=float, default=4.0)
    t.add_argument("--duration-ms", type=float, default=200.0)
    t.add_argument("--points", type=int, default=60, help="natural frequencies from 0.1 to 20 Hz")
    _common(t)
    t.set_defaults(func=cmd_transmissibility)

    im = sub.add_parser("impacts", help="segment the wave impacts of a deck record (section 4.3.1)")
    im.add_argument("--record", type=Path, required=True, help="CSV: t [s], az (and ax) in m/s² unless --units g")
    im.add_argument("--units", choices=("si", "g"), default="si")
    im.add_argument("--accelerometer", action="store_true", help="raw specific force (+1 g at rest): g is removed")
    im.add_argument("--moving-average", type=int, default=1, help="moving average over N samples (odd; thesis 77)")
    im.add_argument("--lowpass-hz", type=float, help="zero-phase Butterworth low-pass before segmenting, Hz")
    im.add_argument("--threshold-g", type=float, default=1.5, help="smallest impact peak, g (default 1.5)")
    im.add_argument("--end", choices=("1g", "dv-match"), default="1g",
                    help="end of the impact: a_z back at 1 g (default) or the half-sine Δv match")
    _common(im)
    im.set_defaults(func=cmd_impacts)

    sw = sub.add_parser("sweep", help="Monte Carlo sweep over settings, sea states and seeds (TOML file); "
                                      "without a file, the embedded default (seat A gas, three settings)")
    sw.add_argument("file", type=Path, nargs="?", help="sweep file (default: the embedded default sweep)")
    sw.add_argument("--out", type=Path, help="results directory, resumable (default sweeps/<file name>)")
    sw.add_argument("--workers", type=int, help="local worker processes (default: all cores)")
    sw.add_argument("--scheduler", help="Dask distributed scheduler address, e.g. tcp://host:8786")
    sw.add_argument("--json", action="store_true", help="print the summary as JSON, no progress bar")
    sw.add_argument("--rerun", "--rerun-worst", dest="rerun_worst", type=int, nargs="?", const=1, metavar="N",
                    help="re-simulate the N worst impacts (highest seat peaks; N = 1 when omitted) into logs/*.rrd "
                         "(default none; 1 for the embedded default)")
    sw.set_defaults(func=cmd_sweep)

    rc = sub.add_parser("recommend", help="the setting that minimises the modified risk without bottoming")
    rc.add_argument("file", type=Path, help="sweep file (run, or resumed, into --out)")
    rc.add_argument("--out", type=Path, required=True)
    rc.add_argument("--param", required=True, help="the swept setting to choose (e.g. the gas pressure setting)")
    rc.add_argument("--workers", type=int)
    rc.add_argument("--json", action="store_true")
    rc.set_defaults(func=cmd_recommend)

    cl = sub.add_parser("clt", help="Classical Laminate Theory for the seat B leaf springs (eq. 5.1–5.9)")
    cl.add_argument("--ply-thickness-mm", type=float, default=0.115,
                    help="ply thickness, mm (default 0.115: the value that reproduces eq. 5.8)")
    cl.add_argument("--width-m", type=float, default=0.15, help="plate width for EA, EI (default 0.15 m)")
    _common(cl)
    cl.set_defaults(func=cmd_clt)

    dp = sub.add_parser("design-pulses", help="the design pulses of table 4.5 and the Δv contours of figure 4.16")
    _common(dp)
    dp.set_defaults(func=cmd_design_pulses)

    hv = sub.add_parser("halfsine-study", help="validity of the half-sine (section 4.3.2) and the composite pulse")
    hv.add_argument("--record", type=Path, help="deck record CSV (default: a SYNTHETIC record after table 4.1)")
    hv.add_argument("--units", choices=("si", "g"), default="si")
    hv.add_argument("--fn-hz", type=float, nargs="+", default=[1.0, 2.0, 3.0], help="seat frequencies (table 4.2)")
    hv.add_argument("--end", choices=("1g", "dv-match"), default="dv-match", help="impact end rule (see impacts)")
    _common(hv)
    hv.set_defaults(func=cmd_halfsine_study)

    ss = sub.add_parser("sea-state", help="seeded synthetic impact sequence and deck record (Savitsky & Brown)")
    ss.add_argument("--craft", default="frisc", help="frisc (default) or knrm")
    ss.add_argument("--speed-kn", type=float, required=True)
    ss.add_argument("--hs-m", type=float, required=True, help="significant wave height H1/3, m")
    ss.add_argument("--tp-s", type=float, help="modal period, s (default 4√Hs + 2)")
    ss.add_argument("--heading-deg", type=float, default=180.0, help="wave heading, 180 = head seas")
    ss.add_argument("--p-slam", type=float, default=0.5, help="probability of a slam per encounter")
    ss.add_argument("--spectrum", choices=("pm", "jonswap"), default="pm")
    ss.add_argument("--duration-s", type=float, required=True)
    ss.add_argument("--seed", type=int, required=True)
    ss.add_argument("--format", choices=("csv", "parquet"), default="csv",
                    help="deck record file under --out: deck.csv (default) or deck.parquet (t s, az m/s²)")
    _common(ss)
    ss.set_defaults(func=cmd_sea_state)

    fe = sub.add_parser("fem", help="the reference FEM solver (fem_reference) on a structure TOML file")
    fsub = fe.add_subparsers(dest="fem_cmd", required=True)
    fs = fsub.add_parser("static", help="static equilibrium path (load or arc-length control)")
    fs.add_argument("file", type=Path)
    fs.add_argument("--control", choices=("load", "arc-length"), help="override [static] control")
    fs.add_argument("--steps", type=int, help="override [static] steps (load control)")
    fs.add_argument("--path", action="store_true", help="add the load-displacement path (arrays) to the JSON")
    _common(fs)
    fs.set_defaults(func=cmd_fem_static)
    fd = fsub.add_parser("dynamic", help="time integration with the deck excitation and loads of the file")
    fd.add_argument("file", type=Path)
    fd.add_argument("--method", choices=("radau", "bdf", "hht", "newmark"), help="override [dynamic] method")
    fd.add_argument("--duration", type=float, help="override [dynamic] duration, s")
    fd.add_argument("--dt", type=float, help="override [dynamic] dt (output / HHT step), s")
    _common(fd)
    fd.set_defaults(func=cmd_fem_dynamic)
    fm = fsub.add_parser("modes", help="natural frequencies about the static equilibrium")
    fm.add_argument("file", type=Path)
    fm.add_argument("--count", type=int, help="override [modes] count")
    _common(fm)
    fm.set_defaults(func=cmd_fem_modes)

    va = sub.add_parser("validate", help="validation suites (exit code 1 when a case fails)")
    va.add_argument("--suite", choices=("fem", "cross"), required=True,
                    help="fem: the reference solver's cases; cross: every library seat in MuJoCo and the FEM")
    va.add_argument("--case", action="append", help="fem: run only these cases (repeatable)")
    va.add_argument("--seat", action="append", help="cross: only these library seats (repeatable)")
    va.add_argument("--reduced", action="store_true", help="cross: three design pulses and the record (CI)")
    _common(va)
    va.set_defaults(func=cmd_validate)

    se = sub.add_parser("seats", help="the seat library with its parameters")
    _common(se)
    se.set_defaults(func=cmd_seats)

    cs = sub.add_parser("case-study", help="chapter-5 case study: seat A coil and gas 0–150 %% (tables 5.5–5.8)")
    cs.add_argument("--record", type=Path, help="deck record CSV (t, az[, ax]); default: the synthetic three-impact record")
    cs.add_argument("--units", choices=("si", "g"), default="si", help="units of --record")
    cs.add_argument("--occupant-kg", type=float, default=70.0, help="occupant mass, kg (30–200; default 70)")
    _common(cs)
    cs.set_defaults(func=cmd_case_study)

    ss = sub.add_parser("seat-study", help="seat A geometry and frequency studies of section 5.3, seat B's segment "
                        "convergence (CSV + PNG with --out)")
    ss.add_argument("--study", required=True,
                    choices=("stroke", "height", "frequency-map", "occupant-mass", "leaf-segments"),
                    help="stroke (fig. 5.7), height (5.8), frequency-map (5.10), occupant-mass (5.11), "
                         "leaf-segments (seat B's chain against n, C.17 and the FEM)")
    ss.add_argument("--n", type=int, default=11, help="frequency-map: grid points per axis (default 11)")
    _common(ss)
    ss.set_defaults(func=cmd_seat_study)

    mo = sub.add_parser("modes", help="natural frequencies: linearised model and FFT of a free response")
    _model_args(mo)
    _common(mo)
    mo.set_defaults(func=cmd_modes)
    return p


def main(argv=None):
    p = parser()
    a = p.parse_args(argv)
    if a.cmd is None:
        a = p.parse_args(["simulate"] + (argv if argv is not None else sys.argv[1:]))
    from fem_reference.errors import ConvergenceError

    try:
        rc = a.func(a)
    except (InputError, InstabilityError, ConvergenceError, ValueError) as e:
        sys.stderr.write(f"sms-mj: error: {e}\n")
        return 2
    return rc or 0


if __name__ == "__main__":
    sys.exit(main())
