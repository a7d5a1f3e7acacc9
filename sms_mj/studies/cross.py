"""MuJoCo ⇄ FEM cross-check: every library seat in both solvers, from the same structure.

Per case (a seat under one deck input, :func:`cases`) both solvers report, in deck axes:
the peak vertical and horizontal seat accelerations (g) and the time of the vertical peak
(s) after the same zero-phase 10 Hz 4th-order Butterworth low-pass (:data:`LOWPASS_HZ`, on
each solver's own grid); the main spring's extreme lengths (m, unfiltered); on the
unfiltered seat acceleration resampled linearly to the common grid k·:data:`GRID_DT`
(0.5 ms, the FEM's output step), the unfiltered vertical peak (g), DRI and ISO 2631-5:2004
R and S_ed (MPa), read by :func:`sms_mj.api.metrics`; and the main spring's bottoming and
topping counts (hard-zone entries at the short and the long end, through the law's own zone
function on each solver's length history).

``passed`` requires every quantity within its tolerance and both counts equal: a scalar
passes when |MuJoCo − FEM| ≤ max(rel·|FEM|, floor) (:data:`TOLERANCES`, per seat family),
and each check's margin |difference| / tolerance is reported.  The time of the peak is
compared only where the FEM's filtered vertical peak reaches :data:`TIME_OF_PEAK_MIN_G`.
Known model differences are flagged in each row (:data:`MODEL_DIFFERENCES`, and the shared
rest state, :data:`REST_STATE_NOTE`).  Cases the FEM refuses (pitch on a rail's deck node)
are skipped with its reason.

MuJoCo works in the deck frame (rigid links, tendon laws in the native callback), the FEM in
the inertial frame (stiff elastic bars, prescribed deck nodes, HHT-α with Newton at 0.5 ms;
its seat acceleration rotated into deck axes, R(θ_d)ᵀ a): two independent formulations of
the same description.  The inputs, every compared key, the tolerances with the observed
disagreements and discretisation studies they come from, and the results:
``docs/validation.md``, "MuJoCo ⇄ FEM cross-check".
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, cast

import numpy as np

from sms_mj.injury.conventions import PEAK_FILTER_HZ, peak_signal
from sms_mj.studies.fem_run import FEM_DT
from sms_mj.waves.pulses import DESIGN_PULSES

if TYPE_CHECKING:
    from fem_reference.excitation import Channel, DeckMotion
    from fem_reference.structure import Structure

    from sms_mj.occupants import OccupantName

G = 9.80665
LOWPASS_HZ = PEAK_FILTER_HZ  # both solvers' accelerations, as the peaks are read (10 Hz)
GRID_DT = FEM_DT  # the common grid of the unfiltered quantities (s): the FEM's output step
TAIL_S = 1.0
LATE_S = 1.5  # surge, pitch and combined cases run this long past their last pulse's end (s)

# (relative, absolute floor) per compared quantity: a difference passes when it is at most
# max(rel·|FEM value|, floor); the floor serves quantities that are tiny in both solvers (a
# rail's horizontal peak, the vertical on a surge or pitch input).  Derivation: docs/validation.md.
_ACC_FLOOR_G, _R_FLOOR, _SED_FLOOR_MPA = 0.01, 0.001, 0.003
TOLERANCES: dict[str, dict[str, tuple[float, float]]] = {
    # rigid-link seats (seat A and its variants, the rails D and E): twice the largest
    # disagreement observed over the suite, rounded up
    "default": {"peak_vertical_g": (0.015, _ACC_FLOOR_G), "peak_horizontal_g": (0.03, _ACC_FLOOR_G),
                "peak_vertical_unfiltered_g": (0.03, _ACC_FLOOR_G), "dri": (0.005, _ACC_FLOOR_G),
                "R": (0.025, _R_FLOOR), "Sed_MPa": (0.025, _SED_FLOOR_MPA), "spring_length_m": (0.0, 2.5e-4),
                "time_of_peak_s": (0.0, 1e-3)},
    # seat B (24 rigid elements per leaf): twice MuJoCo's change from 16 to 24 elements; R and
    # S_ed twice its change from 24 to 48 (1.9 % at 6 g / 200 ms: R converges unevenly in n,
    # 0.02 % from 16 to 24, docs/validation.md); the spring length keeps 2 mm (the observed
    # 1.62 mm is not MuJoCo's discretisation)
    "seatB": {"peak_vertical_g": (0.015, _ACC_FLOOR_G), "peak_horizontal_g": (0.025, _ACC_FLOOR_G),
              "peak_vertical_unfiltered_g": (0.15, _ACC_FLOOR_G), "dri": (0.015, _ACC_FLOOR_G),
              "R": (0.04, _R_FLOOR), "Sed_MPa": (0.04, _SED_FLOOR_MPA), "spring_length_m": (0.0, 2e-3),
              "time_of_peak_s": (0.0, 1e-3)},
    # seat C (8 rigid elements per leaf): twice the largest disagreement observed over the suite;
    # the unfiltered peak twice the 2.9 % of the record case with the published occupant, the
    # largest since the frame became a rigid triangle (docs/validation.md; 15 % before, twice
    # the 7.5 % of the degenerate frame's sway)
    "seatC": {"peak_vertical_g": (0.01, _ACC_FLOOR_G), "peak_horizontal_g": (0.025, _ACC_FLOOR_G),
              "peak_vertical_unfiltered_g": (0.06, _ACC_FLOOR_G), "dri": (0.01, _ACC_FLOOR_G),
              "R": (0.01, _R_FLOOR), "Sed_MPa": (0.01, _SED_FLOOR_MPA), "spring_length_m": (0.0, 1.6e-3),
              "time_of_peak_s": (0.0, 2e-3)},
}
TIME_OF_PEAK_MIN_G = 0.5  # the time of the vertical peak is compared where the FEM's filtered peak reaches this
SCALARS = ("peak_vertical_g", "peak_horizontal_g", "peak_vertical_unfiltered_g", "dri", "R", "Sed_MPa")
# ISO 2631-5's network reads the record at 160 Hz, so R and S_ed of one record moved by a
# fraction of its 6.25 ms sample differ (by up to 19 % on a single impact, docs/validation.md):
# the check compares them averaged over PHASES phases of that grid (the "_phase_mean" keys),
# and reports the single-phase values users read ("R", "Sed_MPa") beside them
PHASES = 8
CHECKED = {"R": "R_phase_mean", "Sed_MPa": "Sed_MPa_phase_mean"}
COUNTS = ("bottoming_count", "topping_count")

# known model differences, flagged in the rows (``model_differences``); every check still gates
MODEL_DIFFERENCES = {
    "seatB": ["MuJoCo only: armature on the leaf hinges and the axial slide ([seat.mujoco] hinge_armature, "
              "axial_armature; sms_mj/models/from_structure/members.py), a selective mass scaling that lowers the "
              "leaves' own modes (64–88 Hz) by up to about 5 %; the 10 Hz-filtered quantities do not see it, the "
              "unfiltered peak does"],
}
# the rest state: both solvers start from the seat semantics of fem_reference/seat.py
REST_STATE_NOTE = ("rest state shared: both solvers take the spring setting (gas p0 or spring preload from the "
                   "virtual-work balance force) and the occupant from fem_reference/seat.py, so this check cannot "
                   "see an error in it; tests/studies/test_cross.py checks it against a closed-form static balance")


def tolerances(seat: str) -> dict[str, tuple[float, float]]:
    """The tolerance table ({quantity: (rel, abs floor)}) of ``seat``."""
    return TOLERANCES.get(seat, TOLERANCES["default"])


def _half_sine(t, peak, T, t0=0.0):
    s = np.clip((t - t0) / T, 0.0, 1.0)
    return np.where((t >= t0) & (t <= t0 + T), peak * np.sin(np.pi * s), 0.0)


def cases(*, reduced: bool = False) -> list[tuple[str, dict[str, Any]]]:
    """Deck inputs: list of (name, dict(kind, ...)).  The eight heave half-sines of table 4.5,
    the synthetic three-impact heave record, a surge and a pitch half-sine and a combined
    (ax, az, pitch_acc) record.  reduced: three heave pulses, the record, surge and pitch."""
    pulses = DESIGN_PULSES if not reduced else (DESIGN_PULSES[0], DESIGN_PULSES[4], DESIGN_PULSES[7])
    out = [(f"half-sine {pk:g} g {ms:g} ms", {"kind": "half-sine", "peak_g": pk, "duration_ms": ms}) for pk, ms in pulses]
    out.append(("synthetic three-impact record", {"kind": "record"}))
    out.append(("surge half-sine 2 g 200 ms", {"kind": "half-sine", "channel": "surge", "peak_g": 2, "duration_ms": 200}))
    out.append(("pitch half-sine 2 rad/s² 200 ms",
                {"kind": "half-sine", "channel": "pitch", "peak": 2.0, "duration_ms": 200}))
    if not reduced:
        out.append(("combined surge, heave and pitch record", {"kind": "combined"}))
    return out


def _input(case, fs=2000.0):
    """(t (n,) s, channels {ax, az, pitch_acc: (n,) m/s² or rad/s²}, the run's duration s).
    Heave half-sines run to the pulse's end + 1 s; surge, pitch and combined cases to their
    last pulse's end + 1.5 s (past the pulse + 1 s, where a deck integrated only that far stops)."""
    if case["kind"] == "record":
        from sms_mj.studies.halfsine import synthetic_knrm_record
        t, az = synthetic_knrm_record(fs=fs)
        return t, {"az": az}, float(t[-1])
    if case["kind"] == "combined":
        # surge 2 g / 200 ms from 0, heave 4 g / 100 ms from 50 ms, pitch 1 rad/s² / 250 ms from 100 ms
        end = 0.35
        t = np.arange(0.0, end + LATE_S + 1.0, 1.0 / fs)
        return t, {"ax": _half_sine(t, 2 * G, 0.2), "az": _half_sine(t, 4 * G, 0.1, 0.05),
                   "pitch_acc": _half_sine(t, 1.0, 0.25, 0.1)}, end + LATE_S
    T = case["duration_ms"] / 1000
    ch = case.get("channel", "heave")
    t = np.arange(0.0, T + max(TAIL_S, LATE_S) + 1.0, 1.0 / fs)
    if ch == "heave":
        return t, {"az": _half_sine(t, case["peak_g"] * G, T)}, T + TAIL_S
    if ch == "surge":
        return t, {"ax": _half_sine(t, case["peak_g"] * G, T)}, T + LATE_S
    return t, {"pitch_acc": _half_sine(t, case["peak"], T)}, T + LATE_S


def _bottoming(model, lengths):
    """Hard-zone entries of all law elements (same zone functions for both solvers).
    lengths: dict element name → (n,) m."""
    n = 0
    for e in model.elements:
        if e.name in lengths:
            hard = np.abs(np.asarray(e.zone(lengths[e.name]))) >= 2
            n += int(np.sum(hard[1:] & ~hard[:-1]) + hard[0])
    return n


def _entries(z, side):
    """Entries into the hard zone at one end (side −1: the short end, zone ≤ −2; +1: the long
    end, zone ≥ +2) of a zone history; a run that starts there counts one."""
    hard = (np.asarray(z) * side) >= 2
    return int(np.sum(hard[1:] & ~hard[:-1]) + hard[0])


def _spring_counts(model, spring, L):
    """(bottoming, topping): entries of the main spring's law into its hard zone at the short
    and the long end, on the length history L (m) with the law's own zone function."""
    e = next(e for e in model.elements if e.name == spring)
    z = e.zone(np.asarray(L, float))
    return _entries(z, -1), _entries(z, +1)


def _reads(t, az, ax, duration, label):
    """What a user reads from a seat acceleration (deck axes, unfiltered, m/s²) sampled at t:
    resampled (linear interpolation) to the common grid k·GRID_DT, 0 ≤ t ≤ duration, then the
    unfiltered vertical peak (g), DRI (the largest over the impacts sms_mj.api.metrics finds)
    and ISO 2631-5:2004 R and S_ed (MPa) with the default exposure (sms_mj.api.metrics on a
    SeatRecord of ax and az, as the case study reads them); and R and S_ed averaged over
    PHASES phases of the standard's 160 Hz grid (``R_phase_mean``, ``Sed_MPa_phase_mean``,
    with ``R_phase_range`` [min, max]), which the check compares."""
    from sms_mj.api import metrics
    from sms_mj.injury.iso2631_5 import FS_RNN, Exposure, iso2631_5_2004
    from sms_mj.injury.records import SeatRecord

    tg = np.arange(0.0, duration + 0.5 * GRID_DT, GRID_DT)
    sz, sx = np.interp(tg, t, az), np.interp(tg, t, ax)
    m = metrics(SeatRecord(tg, {"ax": sx, "az": sz}, label=label), only="dri,iso2631-5").to_dict()
    dri = m["dri"]["max"] if m.get("dri") else None
    i5 = m.get("iso2631_5") or {}
    out = {"peak_vertical_unfiltered_g": float(sz.max() / G), "dri": dri, "R": i5.get("R"),
           "Sed_MPa": i5.get("Sed_MPa"), "grid_dt_s": GRID_DT}
    # R and S_ed over PHASES phases of the standard's 160 Hz grid: the record read k/PHASES of
    # a 6.25 ms sample earlier, k = 0 … PHASES − 1, averaged (what the check compares)
    rs, ss = [i5.get("R")], [i5.get("Sed_MPa")]
    for k in range(1, PHASES if i5.get("R") is not None else 1):
        d = k / (PHASES * FS_RNN)
        rec = SeatRecord(tg, {"ax": np.interp(tg + d, t, ax), "az": np.interp(tg + d, t, az)}, label=label)
        ik = iso2631_5_2004(rec, Exposure())[0]  # what metrics() reports as iso2631_5, with its default exposure
        rs.append(ik.get("R"))
        ss.append(ik.get("Sed_MPa"))
    ok = all(v is not None for v in rs + ss)
    out["R_phase_mean"] = float(np.mean(rs)) if ok else None
    out["Sed_MPa_phase_mean"] = float(np.mean(ss)) if ok else None
    out["R_phase_range"] = [float(min(rs)), float(max(rs))] if ok else None
    return out


def run_mujoco(st: Structure, t: np.ndarray, channels: dict[str, np.ndarray] | np.ndarray,
               duration: float) -> dict[str, Any]:
    """Summary dict of the MuJoCo run of structure ``st`` on the sampled deck ``channels``
    ({ax, az, pitch_acc}: (n,) on t; an array for az alone is the heave input)."""
    from sms_mj.engine.deck import DeckExcitation
    from sms_mj.models import seat_model
    from sms_mj.engine.simulate import simulate

    chans = channels if isinstance(channels, dict) else {"az": channels}
    model = seat_model(st)
    deck = DeckExcitation(t=t, label="cross", ax=chans.get("ax"), az=chans.get("az"), pitch_acc=chans.get("pitch_acc"))
    res = simulate(model, deck, duration=duration, record_bodies=False)
    i = res.element_names.index(st.seat["spring"])
    out = _summary(res.t, res.seat_acc[:, 2], res.seat_acc[:, 0], res.lengths[:, i], dt=res.dt)
    out["bottoming_events"] = _bottoming(model, {n: res.lengths[:, k] for k, n in enumerate(res.element_names)})
    out["bottoming_count"], out["topping_count"] = _spring_counts(model, st.seat["spring"], res.lengths[:, i])
    out.update(_reads(res.t, res.seat_acc[:, 2], res.seat_acc[:, 0], duration, "cross mujoco"))
    return out


def fem_seat_run(st: Structure, channels: Mapping[str, Channel], *, duration: float, dt: float = FEM_DT,
                 lowpass_hz: float | None = LOWPASS_HZ) -> tuple[Any, DeckMotion]:
    """The reference FEM on seat structure ``st`` with its deck nodes (every fixed node) driven by
    ``channels`` ({name: fem_reference.excitation.Channel}).  ``st`` is not changed.
    Returns (DynamicResult, DeckMotion)."""
    import dataclasses

    from fem_reference import assembly, dynamic
    from fem_reference.excitation import DeckMotion

    deck = [i for i in range(len(st.node_names)) if st.fixed[i].any()]
    driven = dataclasses.replace(st, excitation={"nodes": np.array(deck), "pivot": np.zeros(2), "units": "si"})
    motion = DeckMotion(channels, [0.0, 0.0])
    r = dynamic.simulate(assembly.Model(driven, dynamic=True), motion, duration=duration, dt=dt, method="hht",
                         lowpass_hz=lowpass_hz)
    return r, motion


def deck_axes(r: Any, motion: Any, j: int) -> tuple[np.ndarray, np.ndarray]:
    """The FEM's seat-node acceleration (inertial) rotated into deck axes, R(θ_d)ᵀ a: (ax, az)."""
    th = motion.origin(r.t)[3]
    c, sn = np.cos(th), np.sin(th)
    ax_i, ay_i = r.qdd[:, 3 * j], r.qdd[:, 3 * j + 1]
    return c * ax_i + sn * ay_i, -sn * ax_i + c * ay_i


def run_fem(st: Structure, t: np.ndarray, channels: dict[str, np.ndarray] | np.ndarray,
            duration: float) -> dict[str, Any]:
    """Summary dict of the FEM run of structure ``st`` on the same input (unfiltered; the
    10 Hz low-pass is applied here as on the MuJoCo run).  Raises StructureError where the
    FEM refuses the case (a rail node on a pitching deck)."""
    from fem_reference.excitation import Channel

    from sms_mj.models import seat_model

    chans = channels if isinstance(channels, dict) else {"az": channels}
    r, motion = fem_seat_run(st, {k: Channel("sampled", t=t, a=a) for k, a in chans.items()}, duration=duration,
                             lowpass_hz=None)
    j = st.node_index(st.seat["seat_node"])
    ax, az = deck_axes(r, motion, j)
    L = r.lengths[st.seat["spring"]]
    out = _summary(r.t, az, ax, L, dt=FEM_DT)
    model = seat_model(st)
    out["bottoming_events"] = _bottoming(model, r.lengths)
    out["bottoming_count"], out["topping_count"] = _spring_counts(model, st.seat["spring"], L)
    out.update(_reads(r.t, az, ax, duration, "cross fem"))
    return out


def _summary(t, az, ax, L, *, dt):
    """Peaks of the 10 Hz zero-phase low-passed accelerations (m/s², on their own grid t) and
    the spring's extreme lengths (unfiltered)."""
    fs = 1.0 / float(np.median(np.diff(t)))
    f, _ = peak_signal(np.stack([ax, az], axis=1), fs)
    axf, azf = f[:, 0], f[:, 1]
    k = int(np.argmax(azf))
    return {"peak_vertical_g": float(azf[k] / G), "peak_horizontal_g": float(np.max(np.abs(axf)) / G),
            "time_of_peak_s": float(t[k]), "min_spring_length_m": float(np.min(L)),
            "max_spring_length_m": float(np.max(L)), "dt_s": float(dt)}


def _check(d, ref, rel, floor):
    """(passed, margin, tolerance) of a difference d against max(rel·|ref|, floor)."""
    tol = max(rel * abs(ref), floor)
    return d <= tol, d / tol, tol


@dataclass(frozen=True)
class CrossCase:
    """One cross-check case: both solvers' summaries (``mujoco``, ``fem``: the keys of
    :func:`run_mujoco` / :func:`run_fem`), the differences, each check's margin (|difference| /
    tolerance) and ``passed``; or, for a case the FEM refuses, ``skipped`` (its reason) with
    ``passed`` None and no solver results.  ``case["key"]`` reads a key of :meth:`to_dict`
    (what ``validate --suite cross --json`` prints per case)."""

    seat: str
    case: str
    occupant: str
    mujoco: Mapping[str, Any] | None = None
    fem: Mapping[str, Any] | None = None
    rel_diff_peak_vertical: float | None = None
    rel_diff_peak_horizontal: float | None = None
    diff_spring_length_m: float | None = None
    diff_time_of_peak_s: float | None = None
    bottoming_events_equal: bool | None = None
    diffs: Mapping[str, float | None] | None = None
    margins: Mapping[str, float | None] | None = None
    tolerance_values: Mapping[str, float | None] | None = None
    checks: Mapping[str, bool] | None = None
    passed: bool | None = None
    model_differences: tuple[str, ...] = ()
    tolerances: Mapping[str, float] | None = None
    tolerance_table: Mapping[str, list[float]] | None = None
    skipped: str | None = None

    def to_dict(self) -> dict[str, Any]:
        """The JSON object: a skipped case's five keys, else every key but ``skipped``."""
        if self.skipped is not None:
            return {"seat": self.seat, "case": self.case, "occupant": self.occupant, "skipped": self.skipped,
                    "passed": None}
        d = {k: getattr(self, k) for k in self.__dataclass_fields__ if k != "skipped"}
        d["model_differences"] = list(self.model_differences)
        return d

    def __getitem__(self, key: str) -> Any:
        return self.to_dict()[key]

    def __contains__(self, key: object) -> bool:
        return key in self.to_dict()


def compare(seat: str, case_name: str, case: Mapping[str, Any], *, structure: Structure | None = None,
            occupant: OccupantName | None = None) -> CrossCase:
    """One row: both solvers' summaries, the differences, per-check margins (|difference| /
    tolerance) and ``passed``; ``occupant``: the seat's occupant (None: the file's rigid one;
    a published model's name, carried by both solvers through the same structure,
    :mod:`sms_mj.occupants`).  A case the FEM refuses returns a row with ``skipped`` (its
    reason) and no solver results."""
    from fem_reference.errors import StructureError
    from sms_mj import seats

    st = structure if structure is not None else seats.load(seat, occupant=occupant)
    t, channels, duration = _input(case)
    base: dict[str, Any] = {"seat": seat, "case": case_name, "occupant": occupant or "rigid"}
    try:
        fe = run_fem(st, t, channels, duration)
    except StructureError as e:
        if "pitch_acc" not in channels:
            raise
        return CrossCase(**base, skipped=f"the FEM refuses this case: {e}")
    mj = run_mujoco(st, t, channels, duration)
    tol = tolerances(seat)
    diffs: dict[str, float | None] = {}
    margins: dict[str, float | None] = {}
    checks: dict[str, bool] = {}
    tols: dict[str, float | None] = {}
    for q in SCALARS:
        a, b = mj[CHECKED.get(q, q)], fe[CHECKED.get(q, q)]
        if a is None or b is None:  # not computable on this record (both must agree on that)
            checks[q], diffs[q], margins[q], tols[q] = (a is None) == (b is None), None, None, None
            continue
        diffs[q] = abs(a - b)
        checks[q], margins[q], tols[q] = _check(diffs[q], b, *tol[q])
    d_len = max(abs(mj["min_spring_length_m"] - fe["min_spring_length_m"]),
                abs(mj["max_spring_length_m"] - fe["max_spring_length_m"]))
    diffs["spring_length_m"] = d_len
    checks["spring_length"], margins["spring_length_m"], tols["spring_length_m"] = _check(d_len, 0.0, *tol["spring_length_m"])
    d_t = abs(mj["time_of_peak_s"] - fe["time_of_peak_s"])
    diffs["time_of_peak_s"] = d_t
    if fe["peak_vertical_g"] >= TIME_OF_PEAK_MIN_G:
        checks["time_of_peak"], margins["time_of_peak_s"], tols["time_of_peak_s"] = _check(d_t, 0.0, *tol["time_of_peak_s"])
    else:  # no vertical pulse: the time of a tiny maximum is not a read quantity
        checks["time_of_peak"], margins["time_of_peak_s"], tols["time_of_peak_s"] = True, None, None
    for q in COUNTS:
        diffs[q] = abs(mj[q] - fe[q])
        checks[q], margins[q] = mj[q] == fe[q], float(mj[q] != fe[q])
    checks["peak_vertical"], checks["peak_horizontal"] = checks.pop("peak_vertical_g"), checks.pop("peak_horizontal_g")
    rel_v = abs(mj["peak_vertical_g"] - fe["peak_vertical_g"]) / max(abs(fe["peak_vertical_g"]), 1e-9)
    rel_h = abs(mj["peak_horizontal_g"] - fe["peak_horizontal_g"]) / max(abs(fe["peak_horizontal_g"]), 1e-9)
    return CrossCase(
        **base, mujoco=mj, fem=fe, rel_diff_peak_vertical=rel_v, rel_diff_peak_horizontal=rel_h,
        diff_spring_length_m=d_len, diff_time_of_peak_s=d_t,
        bottoming_events_equal=mj["bottoming_events"] == fe["bottoming_events"], diffs=diffs, margins=margins,
        tolerance_values=tols, checks=checks, passed=all(checks.values()),
        model_differences=(*MODEL_DIFFERENCES.get(seat, []), REST_STATE_NOTE),
        tolerances={"peak_rel": tol["peak_vertical_g"][0], "spring_length_m": tol["spring_length_m"][1],
                    "time_of_peak_s": tol["time_of_peak_s"][1]},
        tolerance_table={q: list(v) for q, v in tol.items()})


def run_suite(seat_names: Sequence[str] | None = None, *, reduced: bool = False,
              occupants: Sequence[OccupantName | None] = (None,),
              skipped: list[CrossCase] | None = None) -> list[CrossCase]:
    """All rows (list of dicts) for the library seats (or ``seat_names``), each with every
    occupant of ``occupants`` (None: the rigid one).  Cases the FEM refuses are left out of
    the rows and appended to ``skipped`` (a list, where given) with their reason."""
    from sms_mj import seats

    rows: list[CrossCase] = []
    for s in seat_names or list(seats.SEATS):
        for occ in occupants:
            for name, case in cases(reduced=reduced):
                r = compare(s, name, case, occupant=occ)
                if r.skipped is not None:
                    if skipped is not None:
                        skipped.append(r)
                    continue
                rows.append(r)
    return rows


def fem_frequencies(st: Structure, count: int = 3) -> list[float]:
    """The FEM's first ``count`` natural frequencies (Hz) of seat structure ``st`` about its
    unloaded equilibrium (as the MuJoCo model's)."""
    from fem_reference import assembly, modal
    from fem_reference.static import model_with_loads

    fm = assembly.Model(st)
    return modal.modes(model_with_loads(fm, P=np.zeros(fm.ndof)), count=count).frequencies_hz.tolist()


def suite(seat_names: Sequence[str] | None = None, *, reduced: bool = False,
          occupants: Sequence[str] = ("rigid",)) -> dict[str, Any]:
    """The cross-check suite's report (what ``sms-mj validate --suite cross --json`` prints):
    ``suite`` ("cross"), ``cases`` (the rows of :func:`run_suite`), ``passed`` (every case
    passed), ``failed`` (the count that did not) and ``skipped`` (the cases the FEM refuses,
    with its reason).  ``seat_names``: library seats (None: all); ``occupants``: ``rigid`` or
    published models, each seat run with each.  An unknown seat or occupant is refused
    (InputError naming it) before any run."""
    from sms_mj import occupants as occupant_models
    from sms_mj import seats
    from sms_mj.errors import InputError

    for n in seat_names or []:
        if n not in seats.SEATS:
            raise InputError(f"seat {n!r}: accepted {', '.join(seats.SEATS)}")
    for n in occupants:
        occupant_models.check(n)
    occ = tuple(None if n == "rigid" else cast("OccupantName", n) for n in occupants)  # checked above
    skipped: list[CrossCase] = []
    rows = run_suite(seat_names or None, reduced=reduced, occupants=occ, skipped=skipped)
    return {"suite": "cross", "cases": rows, "passed": all(r["passed"] for r in rows),
            "failed": sum(not r["passed"] for r in rows), "skipped": skipped}
