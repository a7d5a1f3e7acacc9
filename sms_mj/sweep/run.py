"""One sweep run: the seat through its whole sea in one simulation from rest.

The deck moves between the listed impacts (a record's deck, and a sea state's every
encounter), so the sea is simulated whole.  Per listed impact, over its span (midpoint to
midpoint between the listed impacts): peak seat and deck accelerations, transmissibility,
DRI, extreme spring length, bottoming events, and whether the seat was at rest at the span's
end (relative speed < 1 cm/s and spring within 1 mm of its static length); per run: ISO
2631-1, ISO 2631-5 and the modified risk on the whole seat record.  Seat peaks follow
:mod:`sms_mj.injury.conventions` (10 Hz), DRI and the exposure metrics the unfiltered seat.
A run is one part (:func:`simulate_part`), finished by :func:`finish_run` (the record, its
exposure metrics, the run row).
A thread keeps the models of the design points it ran last (:func:`_prepared`: the model,
its compile and its rest states), so a design point's repeats and sea states build and
solve them once; a run's results do not depend on what the thread ran before (tested).
"""
from __future__ import annotations

import gc
import math
import threading
import time
from collections import OrderedDict
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from sms_mj import G
from sms_mj.engine.body import gas_pressures, occupant_histories, rated_pressure
from sms_mj.injury.conventions import peak_signal
from sms_mj.sweep.sources import deck_source
from sms_mj.sweep.spec import Run, SweepSpec, build_model, run_model

from dataclasses import dataclass, field, fields
from typing import Any, Literal

ISO5_VALID_PEAK_G = 4.0  # g: ISO 2631-5:2004's lumbar model is validated for seat peaks up to 4 g (thesis 3.3.2)
REBOUND_S = 0.4  # s after an impact's half-sine in which a top-stop entry is its rebound (the lift phase's length)
PRE_S, POST_S = 0.3, 1.5  # a rerun impact's window: s before its free fall, after its impact
RECORD_HZ = 1000.0  # Hz, the run's seat record for the exposure metrics
SETTLED_V, SETTLED_L = 0.01, 1e-3  # m/s, m: at rest below this relative speed and within this of the static length
# sea-state statistics carried into each run row (:meth:`sms_mj.waves.seastate.SeaState.to_dict`)
SEA_STATS = ("threshold_g", "a_mean_g", "encounters", "a1_3_g", "a1_100_g", "dose_share_below_threshold",
             "station_factor", "bow_factor")


@dataclass(frozen=True)
class _Row:
    """A frozen result row (a dataclass without fields of its own): ``to_dict()`` is its
    Parquet/JSON row; ``row["key"]`` reads it."""

    def to_dict(self) -> dict:
        out = {}
        for f in fields(self):
            v = getattr(self, f.name)
            if "flatten" in f.metadata:
                out.update({f"{f.metadata['flatten']}{k}": x for k, x in v.items()})
            elif not (f.metadata.get("optional") and v is None):
                out[f.name] = v
        return out

    def __getitem__(self, key: str) -> Any:
        return self.to_dict()[key]

    def get(self, key: str, default: Any = None) -> Any:
        return self.to_dict().get(key, default)


@dataclass(frozen=True)
class ImpactRow(_Row):
    """One impact of a run (a row of ``impacts.parquet``).  Peaks in g, times s, lengths m.
    ``seat_peak_g`` and ``transmissibility``: the seat acceleration (absolute, deck axes)
    through the 10 Hz rigid-body low-pass named in ``filter_hz``
    (:mod:`sms_mj.injury.conventions`), over ``deck_peak_g``, the deck's peak in the span on
    the run's 1 kHz input record (the same for every model of one sea); ``dri``: on the unfiltered
    seat acceleration; ``bottoming_events``: entries of any of the seat's springs into its hard
    zone at its short end within the impact's span (:func:`bottoming_events`; the main
    spring's bottoming, for a gas spring its remaining stroke below the law's bottoming zone,
    see the law's module; a stop element's hard contact); ``topping_events``: entries into the
    hard zone at the long end from the impact's start to REBOUND_S after its half-sine, the
    top stop hit on the rebound (:func:`topping_events`; the free fall before an impact
    lets a pre-loaded gas spring reach its top stop too, which is not counted);
    ``settled``: the seat was at rest at the end of the impact's span (:func:`settled`)."""

    run: int
    impact: int
    t_s: float
    deck_peak_g: float
    duration_ms: float
    seat_peak_g: float
    transmissibility: float
    dri: float
    min_spring_length_m: float
    max_spring_length_m: float
    bottoming_events: int
    settled: bool
    filter_hz: float | None = None
    topping_events: int = 0
    # the seat pan's unfiltered absolute vertical peak (g): what a seat-pad accelerometer
    # reads, the input of DRI and ISO 2631-5 (the rigid occupant rides it; absent in rows
    # written before the column existed)
    seat_peak_unfiltered_g: float | None = field(default=None, metadata={"optional": True})
    # the peak absolute pressure of the seat's gas springs in the span (bar; absent without one)
    gas_peak_bar: float | None = field(default=None, metadata={"optional": True})
    # a segmented occupant (absent for the rigid one): the pelvis' and head's unfiltered
    # absolute peaks (g), the lumbar link's peak force (N) and the lift-offs begun in the span
    pelvis_peak_g: float | None = field(default=None, metadata={"optional": True})
    head_peak_g: float | None = field(default=None, metadata={"optional": True})
    lumbar_peak_n: float | None = field(default=None, metadata={"optional": True})
    lift_off_events: int | None = field(default=None, metadata={"optional": True})


_OPT = {"optional": True}


@dataclass(frozen=True)
class RunRow(_Row):
    """One run (a row of ``runs.parquet`` and ``runs/run-NNNNN.json``): its design point
    (``param_*``, ``sea_*``), the sea's statistics, the per-impact aggregates and the exposure
    metrics of the whole seat record (ISO 2631-1 a_w, VDV and A(8) on z; ISO 2631-5 S_ed, R
    and the modified R and probability; None without impacts)."""

    run: int
    seed: int
    repeat: int
    params: dict = field(metadata={"flatten": "param_"})
    sea: dict = field(metadata={"flatten": "sea_"})
    impacts: int = 0
    impact_rate_per_min: float = 0.0
    a1_10_g: float = 0.0
    sea_stats: dict = field(default_factory=dict, metadata={"flatten": ""})
    warnings: list = field(default_factory=list)
    bottoming_rate: float = 0.0
    topping_rate: float = 0.0
    max_seat_peak_g: float = 0.0
    unsettled_windows: int = 0
    simulated_s: float = 0.0
    record_s: float = 0.0  # s, the seat record's length (the exposure the run's dose stands for)
    dt_s: float | None = None
    stepping: str = "adaptive"
    impacts_above_iso2631_5_validity: int = 0  # impacts whose seat peak exceeds ISO5_VALID_PEAK_G
    aw_z: float | None = field(default=None, metadata=_OPT)
    vdv_z: float | None = field(default=None, metadata=_OPT)
    a8: float | None = field(default=None, metadata=_OPT)
    vdv_daily: float | None = field(default=None, metadata=_OPT)
    Sed_MPa: float | None = field(default=None, metadata=_OPT)
    R: float | None = field(default=None, metadata=_OPT)
    R_modified: float | None = field(default=None, metadata=_OPT)
    probability_modified: float | None = field(default=None, metadata=_OPT)
    wall_s: float = 0.0


def settled(v: np.ndarray, L: float, rest_length: float) -> bool:
    """At rest: every component of the seat's speed relative to the deck ``v`` (m/s) below
    1 cm/s and the spring's length ``L`` within 1 mm of its static length (m)."""
    return bool(float(np.abs(v).max()) < SETTLED_V and abs(float(L) - float(rest_length)) < SETTLED_L)


def window_samples(n: int, fs: float, t0: float, tt: np.ndarray, seat: np.ndarray) -> tuple[int, np.ndarray]:
    """The samples one window writes into the run's record: (k0, values), values = the
    record's samples k0, k0 + 1, … .

    n: the record's length, on the grid k/fs, k = 0 … n−1 (s of the sea); t0: the window's
    start, s; tt: (m,) the window's sample times, s of the sea (tt[0] = t0); seat: (m,) its
    values.  The samples k/fs from round(t0·fs) up to the window's last time (and within
    the record), the window's signal linearly interpolated there."""
    k0 = int(round(t0 * fs))
    k1 = min(k0 + int((tt[-1] - t0) * fs) + 1, n)
    return k0, np.interp(np.arange(k0, k1) / fs, tt, seat)


def write_samples(record: np.ndarray, segments: list[tuple[int, np.ndarray]]) -> None:
    """Write ``segments`` ((k0, values) pairs of :func:`window_samples`) into the run's record
    (n,), in place and in their order (a later window's samples over an earlier one's)."""
    for k0, values in segments:
        record[k0:k0 + len(values)] = values


def merge_window(record: np.ndarray, fs: float, t0: float, tt: np.ndarray, seat: np.ndarray) -> None:
    """Write one window's seat signal into the run's record (n,), in place: the samples of
    :func:`window_samples`; the others are untouched."""
    write_samples(record, [window_samples(len(record), fs, t0, tt, seat)])


def impact_spans(t0: float, t_end: float, times: np.ndarray, idx: list[int]) -> list[tuple[float, float]]:
    """The span [lo, hi) of each impact ``idx`` of a window starting at ``t0`` s and ending at
    ``t_end`` s (inclusive): from the window's start (or the midpoint after the previous
    impact) to the midpoint before the next impact (or past the window's end).  Returns a
    list of (lo, hi) pairs, s of the sea."""
    cuts = [t0] + [0.5 * (times[a] + times[b]) for a, b in zip(idx[:-1], idx[1:])] + [t_end + 1e-9]
    return list(zip(cuts[:-1], cuts[1:]))


def bottoming_events(events: list[dict], t0: float, lo: float, hi: float, *,
                     end: Literal["short", "long"] = "short") -> int:
    """Entries of any spring into its hard zone at its short end (``events`` of
    :class:`~sms_mj.engine.simulate.Result`, times s from the window's start ``t0``) within
    the span [lo, hi) s of the sea; ``end="long"``: at its long end, the top stop
    (:func:`topping_events`)."""
    return sum(1 for e in events if e["kind"] == "hard" and e["end"] == end and lo <= e["t"] + t0 < hi)


def topping_events(events: list[dict], t0: float, lo: float, hi: float) -> int:
    """Entries of any spring into its hard zone at its long end, the seat's top stop on the
    rebound, within the span [lo, hi) s of the sea (as :func:`bottoming_events`)."""
    return bottoming_events(events, t0, lo, hi, end="long")


@dataclass(frozen=True)
class Window:
    """One simulated window: its start and end (s of the sea), the state at its end (the seat's
    speed relative to the deck, (3,) m/s; the main spring's length, m) and whether that state
    is at rest (:func:`settled`)."""

    start_s: float
    end_s: float
    seat_rel_vel_end: tuple
    spring_length_end_m: float
    settled: bool


@dataclass(frozen=True)
class RunOutput:
    """One run: its impact rows, its run row and the seat record its exposure metrics read.

    record_t: (n,) s of the sea, the 1 kHz grid 0, 1 ms, … below the run's duration;
    record_az: (n,) m/s², the seat's absolute vertical acceleration (deck axes, unfiltered),
    merged from the windows (:func:`window_samples`, :func:`write_samples`) and zero between them;
    windows: the simulated windows (:class:`Window`), in time order."""

    impacts: list
    run: RunRow
    record_t: np.ndarray
    record_az: np.ndarray
    windows: list


def run_one(spec: SweepSpec, run: Run) -> tuple[list[ImpactRow], RunRow]:
    """Simulate one run; returns (impact rows list, run row) (:func:`simulate_run`)."""
    out = simulate_run(spec, run)
    return out.impacts, out.run


def simulate_run(spec: SweepSpec, run: Run) -> RunOutput:
    """Simulate one run of sweep ``spec`` (``run``: one of ``spec.runs``), window by window:
    its parts (:func:`simulate_part`) in turn, then :func:`finish_run`.  The same result,
    to the last bit, as the parts run anywhere and finished together (tested)."""
    n = run_parts(spec, run)
    return finish_run(spec, run, [simulate_part(spec, run, p, n) for p in range(n)])


def run_parts(spec: SweepSpec, run: Run) -> int:
    """How many parts a run is simulated in (:func:`simulate_part`): one, since the sea is
    simulated whole (its deck never rests, so no later stretch can start from the seat at
    rest).  A part is a pool's unit of work."""
    return 1


@contextmanager
def _gc_paused():
    """Pause Python's cyclic garbage collector (``gc.disable``) within the block, and restore
    its state after it; cycles made meanwhile are collected at a later collection.  A run
    allocates many short-lived objects (arrays, event dicts) that reference counting frees,
    and each collection they trigger walks every object of the process (with numba and
    scipy loaded, about 3 % of a sweep's time)."""
    was = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was:
            gc.enable()


@dataclass(frozen=True)
class PartOutput:
    """One part of a run (:func:`simulate_part`): the windows that start within its span, in
    time order, their impact rows and what :func:`finish_run` needs of them.

    segments: per window (k0, values): the samples k0, k0 + 1, … of the run's 1 kHz seat
    record that the window writes (:func:`window_samples`), m/s²; simulated_s: per window,
    the simulated time, s; dt_s: the last window's output step (None without windows);
    stats: the deck source's statistics; duration_s: the run's sea, s; rated_bar: the rated
    pressure of the seat's gas strut and what it rests on
    (:func:`sms_mj.engine.body.rated_pressure`; None without a gas spring)."""

    part: int
    parts: int
    impacts: list
    windows: list
    segments: list
    simulated_s: list
    dt_s: float | None
    stats: dict
    duration_s: float
    wall_s: float
    rated_bar: tuple[float, str] | None = None


def simulate_part(spec: SweepSpec, run: Run, part: int, parts: int) -> PartOutput:
    """Simulate part ``part`` of ``parts`` of run ``run`` (:func:`run_parts`: one, the whole
    sea in one simulation from the seat at rest), with Python's cyclic garbage collector
    paused (:func:`_gc_paused`)."""
    if not (isinstance(parts, int) and isinstance(part, int) and 0 <= part < parts):
        raise ValueError(f"part {part!r} of {parts!r}: accepted 0 <= part < parts")
    with _gc_paused():
        return _simulate_part(spec, run, part, parts)


def _simulate_part(spec: SweepSpec, run: Run, part: int, parts: int) -> PartOutput:
    from sms_mj.engine import passive
    from sms_mj.engine.deck import DeckExcitation
    from sms_mj.injury import dri as dri_mod
    from sms_mj.engine.simulate import simulate

    passive.install(python=False)  # a sweep's runs add up: the native callback, whatever one run's length
    t_run = time.perf_counter()
    source = deck_source(spec, run)
    times, durs = source.times, source.durations
    model, spring, static_len, compiled = _prepared(*run_model(spec, run))
    fs = RECORD_HZ
    duration = source.duration_s
    n_record = record_length(duration)
    rows, done, segments, simulated, dt = [], [], [], [], None
    if part == 0 and duration > 0:
        # the sea is simulated whole, from the seat at rest: its deck moves between the listed
        # impacts too (a record's, and a sea state's every encounter), so the exposure metrics
        # need the seat there; the record's grid is the run's own
        t = np.arange(record_length(duration)) / fs
        az = source.signal(t, range(len(times)))
        res = simulate(model, DeckExcitation(az=az, t=t), duration=float(t[-1]) if t.size > 1 else 1.0 / fs,
                       record_bodies=False, stepping=spec.stepping, compiled_cache=compiled)
        L = res.lengths[:, res.element_names.index(spring)]
        rel = res.seat_rel_vel
        at_rest = settled(rel[-1], float(L[-1]), static_len)
        simulated.append(float(res.t[-1]))
        dt = float(res.dt)
        seat = res.seat_acc[:, 2]  # unfiltered: DRI and the exposure record
        seat_f, cut = peak_signal(seat, 1.0 / res.dt)  # the peaks' 10 Hz rigid-body signal
        deck = res.deck["az"]
        tt = res.t
        segments.append(window_samples(n_record, fs, 0.0, tt, seat))
        done.append(Window(0.0, float(tt[-1]), tuple(map(float, rel[-1])), float(L[-1]), at_rest))
        dri_t = dri_mod.dri_history(seat, res.dt)
        body = occupant_histories(res)
        gas = _gas_history(res)
        idx = list(range(len(times)))
        for i, (lo, hi) in zip(idx, impact_spans(0.0, float(tt[-1]), times, idx)):
            m = (tt >= lo) & (tt < hi)
            if not m.any():
                continue
            last = int(np.flatnonzero(m)[-1])
            m_in = (t >= lo) & (t < hi)  # the deck's peak on the run's own input grid: the same for every model
            ps, pd = float(seat_f[m].max()), float(az[m_in].max() if m_in.any() else deck[m].max())
            rows.append(ImpactRow(
                run=run.run, impact=int(i), t_s=float(times[i]), deck_peak_g=pd / G, duration_ms=float(durs[i] * 1000),
                seat_peak_g=ps / G, transmissibility=ps / pd if pd > 0 else float("nan"),
                dri=float(max(dri_t[m].max(), 0.0)), min_spring_length_m=float(L[m].min()),
                max_spring_length_m=float(L[m].max()),
                bottoming_events=bottoming_events(res.events, 0.0, lo, hi),
                settled=settled(rel[last], float(L[last]), static_len), filter_hz=cut,
                topping_events=topping_events(res.events, 0.0, float(times[i]),
                                              min(float(times[i] + durs[i]) + REBOUND_S, hi)),
                seat_peak_unfiltered_g=float(seat[m].max() / G),
                gas_peak_bar=None if gas is None else _gas_peak_bar(gas[m]),
                **_body_peaks(body, m)))
    rated = rated_pressure(model) if any(el.law == "gas_spring" for el in model.elements) else None
    return PartOutput(part=part, parts=parts, impacts=rows, windows=done, segments=segments, simulated_s=simulated,
                      dt_s=dt, stats=source.stats, duration_s=duration, wall_s=time.perf_counter() - t_run,
                      rated_bar=rated)


def _gas_peak_bar(p: np.ndarray) -> float:
    """The highest of pressures ``p`` (Pa) in bar; inf where the gas column closed (a NaN
    sample: no finite pressure), which is above any rating."""
    return math.inf if np.isnan(p).any() else float(p.max() / 1e5)


def _gas_history(res) -> np.ndarray | None:
    """The highest absolute pressure of a run's gas springs at each output sample (n,), Pa
    (NaN where a zero gas column has no finite pressure); None without a gas spring."""
    laws = gas_pressures(res)
    if not laws:
        return None
    with np.errstate(invalid="ignore"):
        return np.max(laws, axis=0) if len(laws) > 1 else laws[0]


def _body_peaks(body, m):
    """The occupant's columns of one impact's row (samples ``m``); {} without an occupant."""
    if body is None:
        return {}
    pelvis, head, lumbar, contact = body
    on = contact > 0.0
    lifts = np.flatnonzero(on[:-1] & ~on[1:]) + 1  # contact → no contact
    return {"pelvis_peak_g": float(pelvis[m].max() / G),
            "head_peak_g": None if head is None else float(head[m].max() / G),
            "lumbar_peak_n": None if lumbar is None else float(lumbar[m].max()),
            "lift_off_events": int(np.count_nonzero(m[lifts]))}


def record_grid(duration_s: float) -> np.ndarray:
    """The run's seat record's sample times (n,), s: 0, 1/RECORD_HZ, … below ``duration_s``."""
    return np.arange(0.0, duration_s, 1.0 / RECORD_HZ)


def record_length(duration_s: float) -> int:
    """The length of :func:`record_grid` without building it: numpy's ceil(stop / step)."""
    return max(0, math.ceil(duration_s / (1.0 / RECORD_HZ)))


def finish_run(spec: SweepSpec, run: Run, parts: list[PartOutput]) -> RunOutput:
    """A run from all its parts (:func:`simulate_part`, ``parts``: each part of the split
    they were simulated in once, in any order): the seat record merged from the windows in
    time order (zero between them), its exposure metrics (ISO 2631-1 and ISO 2631-5, as
    :func:`sms_mj.api.metrics` calls them) and the run row."""
    parts = sorted(parts, key=lambda p: p.part)
    n = parts[0].parts if parts else 0
    if not parts or [(p.part, p.parts) for p in parts] != [(k, n) for k in range(n)]:
        raise ValueError(f"run {run.run}: parts {[p.part for p in parts]} of {n}, "
                         f"expected each of 0 … {n - 1} once")
    with _gc_paused():
        return _finish_run(spec, run, parts)


def _finish_run(spec: SweepSpec, run: Run, parts: list[PartOutput]) -> RunOutput:
    from sms_mj.injury.iso2631_1 import health_metrics
    from sms_mj.injury.iso2631_5 import Exposure, iso2631_5_2004
    from sms_mj.injury.records import SeatRecord

    t_run = time.perf_counter()
    sea, st, fs = run.sea, parts[0].stats, RECORD_HZ
    full_t = record_grid(parts[0].duration_s)
    seat_az = np.zeros_like(full_t)
    rows = [r for p in parts for r in p.impacts]
    write_samples(seat_az, [seg for p in parts for seg in p.segments])
    simulated = sum(s for p in parts for s in p.simulated_s)  # in window order, as one run would add them
    dts = [p.dt_s for p in parts if p.dt_s is not None]
    exposure = {}
    if len(full_t) and parts[0].segments:
        # the two exposure families of :func:`sms_mj.api.metrics`, called as it calls them (the
        # sweep's impacts have their own peaks, so the record's peaks are not read)
        rec = SeatRecord(full_t, {"az": seat_az}, label=f"run {run.run}")
        exp = Exposure(**spec.exposure)
        i1, (i5, _) = health_metrics(rec, hours_per_day=exp.hours_per_day), iso2631_5_2004(rec, exp)
        exposure = {"aw_z": i1["z"]["aw"], "vdv_z": i1["z"]["vdv"], "a8": i1["a8"], "vdv_daily": i1["vdv_daily"],
                    "Sed_MPa": i5["Sed_MPa"],
                    "R": i5["R"], "R_modified": i5["R_modified"], "probability_modified": i5["probability_modified"]}
    n_out = sum(r.seat_peak_g > ISO5_VALID_PEAK_G for r in rows)
    warnings = list(st.get("warnings", []))
    if n_out:
        warnings.append(f"ISO 2631-5 outside its validity: impacts with seat peaks above {ISO5_VALID_PEAK_G:g} g "
                        f"(counted in impacts_above_iso2631_5_validity, the '> 4 g' column), where its lumbar model "
                        "is not validated and under-predicts the spine's response (thesis 3.3.2, 3.6)")
    if len(rows) > 1:
        warnings.append("DRI: a single-shock criterion, not validated for repeated impacts (thesis 3.4.2); read it "
                        "per impact")
    rated = parts[0].rated_bar
    if rated is not None and any(r.gas_peak_bar is not None and r.gas_peak_bar > rated[0] for r in rows):
        # one text per strut, so that the summary lists it once; the impacts' gas_peak_bar
        # say which and how far (inf: the gas column closed)
        warnings.append(f"peak gas pressure above the strut's rated {rated[0]:.0f} bar ({rated[1]}) in some "
                        "impacts (gas_peak_bar; gas_peak_max_bar in the summary): beyond the rating the number "
                        "is an idealisation, not a strut that would survive")
    run_row = RunRow(
        run=run.run, seed=run.seed, repeat=run.repeat, params=dict(run.params),
        sea={k: v for k, v in sea.items() if v is not None and k != "units"}, impacts=len(rows),
        impact_rate_per_min=st["impact_rate_per_min"], a1_10_g=st["a1_10_g"],
        sea_stats={k: st[k] for k in SEA_STATS if k in st}, warnings=warnings,
        bottoming_rate=(sum(r.bottoming_events > 0 for r in rows) / len(rows)) if rows else 0.0,
        topping_rate=(sum(r.topping_events > 0 for r in rows) / len(rows)) if rows else 0.0,
        max_seat_peak_g=max((r.seat_peak_g for r in rows), default=0.0),
        unsettled_windows=sum(not r.settled for r in rows), simulated_s=simulated, record_s=len(full_t) / fs,
        impacts_above_iso2631_5_validity=n_out,
        dt_s=dts[-1] if rows else None, stepping=spec.stepping, **exposure,
        wall_s=time.perf_counter() - t_run + sum(p.wall_s for p in parts))
    return RunOutput(impacts=rows, run=run_row, record_t=full_t, record_az=seat_az,
                     windows=[w for p in parts for w in p.windows])


_LOCAL = threading.local()  # per thread: a compile and its MjData serve one run at a time
PREPARED_MODELS = 8  # the models a thread keeps prepared, the most recently used


def _prepared_cache():
    """This thread's OrderedDict (model name, params) → (model, main spring, rest length,
    compile cache) of :func:`_prepared`."""
    cache = getattr(_LOCAL, "prepared", None)
    if cache is None:
        cache = _LOCAL.prepared = OrderedDict()
    return cache


def _prepared(name, params):
    """(model, name of its main spring, its static length m, its compile cache) for model
    ``name`` with ``params`` (:func:`~sms_mj.sweep.spec.build_model`), kept per thread for
    the PREPARED_MODELS most recently used: a sweep's runs of one design point (its repeats,
    its sea states) then share one model description, its compile
    (:func:`sms_mj.engine.simulate.compiled_for`, the deck block rewritten for each window)
    and its rest states, instead of building and solving them again per run.  Per thread,
    since a compile and its data serve one run at a time (a Dask worker may run several
    threads).  The models are the library's or the registry's, which do not change while a
    process runs."""
    cache = _prepared_cache()
    key = (name, tuple(sorted(params.items())))
    hit = cache.get(key)
    if hit is None:
        model, spring = build_model(name, params)
        hit = (model, spring, _rest_length(model, spring), {})
        cache[key] = hit
        while len(cache) > PREPARED_MODELS:
            cache.popitem(last=False)
    cache.move_to_end(key)
    return hit


def _rest_length(model, spring):
    """Length (m) of element ``spring`` in the model's unloaded static equilibrium."""
    import mujoco

    from sms_mj.engine.simulate import _cached_static

    m = model.compile()
    d = mujoco.MjData(m)
    d.qpos[:] = _cached_static(model)
    mujoco.mj_forward(m, d)
    return float(d.ten_length[m.tendon(spring).id])


def rerun_impact(spec: SweepSpec, run_id: int, impact: int, path: str | Path, *, full_rate: bool = False) -> str:
    """Simulate impact ``impact`` of run ``run_id`` alone, from the seat at rest PRE_S s before
    its free fall to POST_S s after it, on the run's own deck (a sea state's every encounter
    in that span, or a record), with every body recorded, and write its rerun recording to
    ``path`` (:func:`sms_mj.recording.write_recording`; ``full_rate``: every solver step).
    The recording's description names the run's parameters, sea, seed and the impact.
    Returns the path as a string."""
    from sms_mj.engine.deck import DeckExcitation
    from sms_mj.engine.simulate import simulate
    from sms_mj.recording import run_info, write_recording

    run = spec.runs[run_id]
    source = deck_source(spec, run)
    t_i, d_i, ff = source.times[impact], source.durations[impact], source.free_fall[impact]
    t = np.arange(max(t_i - ff - PRE_S, 0.0), t_i + d_i + POST_S, 1e-3)
    az = source.signal(t, [impact])
    name, params = run_model(spec, run)
    model, _ = build_model(name, params)
    res = simulate(model, DeckExcitation(az=az, t=t - t[0], label=f"run {run_id} impact {impact}"),
                   duration=float(t[-1] - t[0]), stepping=spec.stepping)
    sea = ", ".join(f"{k} {v}" for k, v in run.sea.items() if v is not None and k != "units")
    deck = (f"sweep {spec.source} run {run_id} (seed {run.seed}, repeat {run.repeat}), "
            f"impact {impact} at {t_i:.2f} s of the sea: peak {float(np.max(az)) / G:.2f} g, {d_i * 1000:.0f} ms; "
            f"recording time 0 = the impact's start; simulated from the seat at rest {PRE_S:g} s before its free fall, "
            f"every encounter of that span on the deck (the run met it with the seat in motion)")
    write_recording(res, path, full_rate=full_rate, time_zero=float(t_i - t[0]),
                    info=run_info(model, deck=deck, sea=sea, stepping=spec.stepping,
                                  **params))
    return str(path)


def worst_impacts(out: str | Path, n: int) -> list[dict]:
    """The ``n`` impacts of the sweep in ``out`` with the highest seat peaks, as impact rows
    (dicts of ``impacts.parquet``), highest first."""
    import pyarrow.parquet as pq

    imp = pq.read_table(Path(out) / "impacts.parquet").to_pylist()
    return sorted(imp, key=lambda r: -r["seat_peak_g"])[:n]


def rerun_worst(spec: SweepSpec, out: str | Path, n: int, logs: str | Path, *, full_rate: bool = False) -> list[str]:
    """Recordings of the ``n`` worst impacts (:func:`worst_impacts`) in folder ``logs``
    (``sweep-runNNNNN-impactNNNN.rrd``); returns their paths as strings."""
    return [rerun_impact(spec, r["run"], r["impact"], Path(logs) / f"sweep-run{r['run']:05d}-impact{r['impact']:04d}.rrd",
                         full_rate=full_rate) for r in worst_impacts(out, n)]
