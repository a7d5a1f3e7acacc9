"""What a run did to the body on the seat and to the gas in the strut.

* the occupant (:attr:`sms_mj.models.base.SeatModel.occupant`): the peak absolute vertical
  acceleration of the pelvis and the head (unfiltered, g at this edge), the peak seat–pelvis
  contact force (N), the lift-offs (the contact force falling to zero after contact; count
  and longest, s) and the peak lumbar force (the lumbar link's spring plus damper in
  compression, N).  A
  rigid occupant's pelvis and head are the pan, its contact force is m (a_z + g) (the pan
  carries it whole), it never lifts off, and it has no lumbar link (None);
* the gas spring: the peak absolute gas pressure (bar at this edge) on its own law,
  P = P_c (l_top / l)^γ at the smallest gas column l reached (:mod:`sms_mj.elements.gas_spring`),
  and a warning where it passes the strut's rated pressure: the structure file's ``[seat]``
  ``rated_pressure_bar`` (its ``rated_pressure_source`` named, if given, else "stated in the
  seat file"), or, where the file states none, :data:`RATED_PRESSURE_BAR`, a stated default.
Units SI inside.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from sms_mj import G

if TYPE_CHECKING:
    from sms_mj.engine.result import Result
    from sms_mj.models.base import Element, SeatModel

RATED_PRESSURE_BAR = 250.0  # bar: a stated default rating, for a seat file that states none (docs/occupant.md)


def _zero_runs(on: np.ndarray, t: np.ndarray) -> tuple[int, float]:
    """(count, longest s) of the stretches where ``on`` is False after it was first True."""
    if not np.any(on):
        return 0, 0.0
    first = int(np.argmax(on))
    off = ~on[first:]
    tt = t[first:]
    edges = np.diff(off.astype(int))
    starts = list(np.flatnonzero(edges == 1) + 1)
    ends: list[int | np.integer[Any]] = list(np.flatnonzero(edges == -1) + 1)
    if off[-1]:
        ends.append(len(off) - 1)
    longest = max((float(tt[e] - tt[s]) for s, e in zip(starts, ends)), default=0.0)
    return len(starts), longest


def occupant_histories(
        res: Result) -> tuple[np.ndarray, np.ndarray | None, np.ndarray | None, np.ndarray] | None:
    """(pelvis a_z, head a_z or None, m/s²; lumbar force or None, N, compression > 0; contact
    force, N) histories of a segmented occupant's run, each (n,); None without one (the rigid
    occupant is the pan)."""
    occ = getattr(res.model, "occupant", None)
    if not occ or occ["name"] == "rigid":
        return None
    f, names = res.forces, res.element_names
    # the lumbar link's compression: its spring and damper push their ends apart (F > 0)
    lumbar = np.asarray(sum(f[:, names.index(nm)] for nm in occ["lumbar"])) if occ["lumbar"] else None
    head = res.body_acc[occ["head"]][:, 2] if occ["head"] else None
    return res.body_acc[occ["pelvis"]][:, 2], head, lumbar, f[:, names.index(occ["contact"])]


def occupant_summary(res: Result) -> dict[str, Any]:
    """The occupant's keys of a run's summary (empty without an occupant)."""
    occ = getattr(res.model, "occupant", None)
    if not occ:
        return {}
    g = res.model.gravity
    if occ["name"] == "rigid":
        az = res.seat_acc[:, 2]
        return {"occupant": "rigid", "peak_pelvis_accel_g": float(np.max(az) / G), "peak_head_accel_g": float(np.max(az) / G),
                "peak_contact_force_n": float(occ["mass_kg"] * np.max(az + g)), "lift_off_events": 0,
                "longest_lift_off_s": 0.0, "peak_lumbar_force_n": None}
    hist = occupant_histories(res)
    assert hist is not None  # a segmented occupant
    pelvis, head, lumbar, contact = hist
    count, longest = _zero_runs(contact > 0.0, res.t)
    return {"occupant": occ["name"],
            "peak_pelvis_accel_g": float(np.max(pelvis) / G),
            "peak_head_accel_g": None if head is None else float(np.max(head) / G),
            "peak_contact_force_n": float(np.max(contact)), "lift_off_events": count,
            "longest_lift_off_s": float(longest),
            "peak_lumbar_force_n": None if lumbar is None else float(np.max(lumbar))}


def gas_pressure(el: Element, length: ArrayLike) -> np.ndarray:
    """Absolute gas pressure of gas-spring element ``el`` at element lengths ``length`` (m),
    Pa, shape of ``length`` (NaN at a zero gas column): P_c (l_top / l)^γ, l = L_s + L_d,
    capped at P_c on the transition and beyond the top (the column does not grow past l_top)."""
    from sms_mj.elements.gas_spring import _charge

    p = el.params
    L = np.asarray(length, dtype=float)
    Lg = L
    if float(p.get("k_series", 0.0)) > 0:
        Lg = L - (float(p["L_series"]) - np.asarray(el.force(L, np.zeros_like(L))) / float(p["k_series"]))
    pa = float(p.get("p_atm", 101325.0)) if p.get("gas_model", "thesis") == "gauge" else 0.0
    pc, ltop = _charge(float(p["p0"]), float(p["stroke"]), float(p["gamma"]), pa, float(p.get("L_dead", 0.0)),
                       float(p.get("L_rest", 0.0)))
    col = np.minimum(Lg - float(p.get("L_pr", 0.0)) - float(p.get("L_br", 0.0)) + float(p.get("L_dead", 0.0)), ltop)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(col > 0, pc * (ltop / np.where(col > 0, col, 1.0)) ** float(p["gamma"]), np.nan)


def gas_pressures(res: Result) -> list[np.ndarray]:
    """Each gas spring's absolute pressure history in run ``res`` (:func:`gas_pressure` of its
    lengths), Pa, one (n,) array per gas spring in element order; empty without one."""
    return [gas_pressure(el, res.lengths[:, i]) for i, el in enumerate(res.model.elements) if el.law == "gas_spring"]


def gas_summary(res: Result) -> dict[str, float | tuple[str, ...]]:
    """``peak_gas_pressure_bar`` of the run's gas springs (the highest) and its warning."""
    peaks = [float(np.nanmax(p)) for p in gas_pressures(res)]
    if not peaks:
        return {}
    peak = max(peaks) / 1e5
    out: dict[str, float | tuple[str, ...]] = {"peak_gas_pressure_bar": peak}
    rated, basis = rated_pressure(res.model)
    if peak > rated:
        bumper = any(float(el.params.get("L_bump", 0.0)) > 0 for el in res.model.elements if el.law == "gas_spring")
        why = ("its bumper did not hold the gas below it" if bumper else
               "this strut has no bumper, so its polytropic gas law has no end stop")
        out["warnings"] = (f"peak gas pressure {peak:.0f} bar exceeds the strut's rated {rated:.0f} bar ({basis}): "
                           f"{why}; beyond the rating the number is an idealisation, not a strut that would survive",)
    return out


def rated_pressure(model: SeatModel) -> tuple[float, str]:
    """(rated pressure bar, what it rests on) of a model's gas strut: its structure file's
    ``[seat]`` ``rated_pressure_bar`` ("sourced: <rated_pressure_source>" where the file names
    one, else "stated in the seat file"), or :data:`RATED_PRESSURE_BAR` where the file states
    none ("a stated default: the seat file states no rating")."""
    seat = getattr(getattr(model, "structure", None), "seat", None) or {}
    if "rated_pressure_bar" in seat:
        src = str(seat.get("rated_pressure_source", "")).strip()
        return float(seat["rated_pressure_bar"]), (f"sourced: {src}" if src else "stated in the seat file")
    return RATED_PRESSURE_BAR, "a stated default: the seat file states no rating"


def body_summary(res: Result) -> dict[str, Any]:
    """The occupant's and the gas spring's keys of a run's summary."""
    return {**occupant_summary(res), **gas_summary(res)}
