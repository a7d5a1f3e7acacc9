"""Gathering a sweep's results: ``impacts.parquet``, ``runs.parquet``, the summary table (per
design point: the distribution of the per-impact peaks, the bottoming share with its
interval, the risk from the dose pooled over the runs with its interval) and
``summary.json``; the recommendation of a setting."""
from __future__ import annotations

import json
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, fields
from pathlib import Path
from statistics import NormalDist
from typing import TYPE_CHECKING, Any

import numpy as np

from sms_mj.errors import InputError
from sms_mj.records import atomic_write, dumps
from sms_mj.sweep.decide import CRITERIA, comparisons, impact_column
from sms_mj.sweep.spec import SweepSpec, plain, read_only

if TYPE_CHECKING:
    import pyarrow as pa
    from numpy.typing import ArrayLike

    from sms_mj.injury.iso2631_5 import Exposure


@dataclass(frozen=True)
class SweepSummary:
    """A sweep's summary: what ``summary.json`` holds (:func:`gather`) and, with the four
    optional keys after it, what ``sms-mj sweep --json`` prints (``to_dict()``).

    ``sweep``: the sweep file; ``model``: its model; ``runs``, ``impacts``: totals;
    ``simulated_s``: the runs' simulated time, s; ``runs_this_call``, ``impacts_this_call``,
    ``wall_s`` (s) and ``impacts_per_s``: this call's work; ``warnings``: the runs' validity
    warnings (distinct, sorted); ``crn``, ``criteria``: the spec's; ``table``: one row per
    design point (:func:`table`); ``comparisons``: the paired comparisons
    (:func:`sms_mj.sweep.decide.comparisons`); ``plots``: the PNG names in the output folder.
    Optional (None: left out of ``to_dict()``): ``recommendations`` and
    ``recommendation_param`` (:func:`recommend`), ``reruns`` (the trace paths) and
    ``report`` (the path of report.html).  Rows are read-only mappings; their values are
    the JSON's."""

    sweep: str
    model: str
    runs: int
    impacts: int
    simulated_s: float
    runs_this_call: int
    impacts_this_call: int
    wall_s: float
    impacts_per_s: float
    warnings: tuple[str, ...]
    crn: bool
    criteria: Mapping[str, float]
    table: tuple[Mapping[str, Any], ...]
    comparisons: tuple[Mapping[str, Any], ...]
    plots: tuple[str, ...]
    recommendations: tuple[Mapping[str, Any], ...] | None = None
    recommendation_param: str | None = None
    reruns: tuple[str, ...] | None = None
    report: str | None = None

    def to_dict(self) -> dict:
        """The summary as plain JSON-able data, its keys in field order, the optional ones
        left out where None."""
        return {f.name: plain(getattr(self, f.name)) for f in fields(self)
                if not (f.name in _OPTIONAL and getattr(self, f.name) is None)}


_OPTIONAL = ("recommendations", "recommendation_param", "reruns", "report")


def gather(spec: SweepSpec, out: str | Path, wall: float, ran: int, n_imp: int) -> SweepSummary:
    """Gather the rows of every run of ``spec`` in ``out`` (``wall``: this call's wall time,
    s; ``ran``, ``n_imp``: its runs and impacts) into ``impacts.parquet`` and
    ``runs.parquet``; write ``summary.json`` and return the summary."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    from sms_mj.sweep.plots import plots

    out = Path(out)
    runs = [json.loads((out / "runs" / f"run-{r.run:05d}.json").read_text()) for r in spec.runs]
    tables = [pq.read_table(out / "runs" / f"run-{r.run:05d}.parquet") for r in spec.runs]
    tables = [t for t in tables if t.num_rows]
    # runs of different models carry different optional columns (a gas spring's pressure, a
    # segmented occupant's body): the union, the others' cells null
    impacts = pa.concat_tables(tables, promote_options="default") if tables else \
        pa.table({"run": pa.array([], pa.int64())})
    atomic_write(out / "impacts.parquet", lambda p: pq.write_table(impacts, p))
    runs_table = pa.Table.from_pylist(runs)
    atomic_write(out / "runs.parquet", lambda p: pq.write_table(runs_table, p))
    rows = table(runs, impacts, spec.exposure)
    summary = SweepSummary(
        sweep=spec.source, model=spec.model, runs=len(runs), impacts=int(impacts.num_rows),
        simulated_s=float(sum(r.get("simulated_s", 0.0) for r in runs)), runs_this_call=ran, impacts_this_call=n_imp,
        wall_s=wall, impacts_per_s=n_imp / wall if wall > 0 and n_imp else 0.0,
        warnings=tuple(sorted({w for r in runs for w in r.get("warnings", [])})), crn=spec.crn,
        criteria=spec.criteria, table=tuple(map(read_only, rows)),
        comparisons=tuple(map(read_only, comparisons(runs, impacts))), plots=tuple(plots(runs, impacts, out, rows)))
    text = dumps(summary.to_dict(), indent=2)
    atomic_write(out / "summary.json", lambda p: p.write_text(text))
    return summary


def check_param(spec: SweepSpec, param: str) -> None:
    """Refuse a ``param`` that the sweep does not vary (InputError naming the swept ones),
    before any run."""
    swept = sorted({k for r in spec.runs for k in r.params})
    if param not in swept:
        raise InputError(f"param {param!r}: not a swept parameter of {spec.source}; swept: "
                         f"{', '.join(swept) or 'none'}")


def recommend(spec: SweepSpec, summary: SweepSummary | Mapping[str, Any], param: str) -> list[dict]:
    """Per group of the other parameters and the sea state: the value of ``param`` chosen by
    the sweep's named criteria (:func:`sms_mj.sweep.decide.recommend`: the lowest modified
    risk among the values that meet every criterion, the binding criterion, the reason).
    ``summary``: the sweep's summary, or ``summary.json`` read back (a dict)."""
    from sms_mj.sweep import decide

    key = f"param_{param}"
    tbl = summary.table if isinstance(summary, SweepSummary) else summary["table"]
    if not tbl or key not in tbl[0]:
        raise InputError(f"param {param!r}: not a swept parameter of {spec.source}; "
                         f"swept: {', '.join(k[6:] for k in (tbl[0] if tbl else {}) if k.startswith('param_'))}")
    return decide.recommend(tbl, param, spec.criteria or CRITERIA)


PERCENTILES = (50.0, 90.0, 95.0, 99.0, 99.9)
BOOTSTRAP = 2000  # resamples of the runs for the confidence intervals (fixed seed: reproducible)


Z95 = NormalDist().inv_cdf(0.975)  # the standard normal's 97.5th percentile, 1.959964…


def _wilson(k, n, z=Z95):
    """Wilson score 95 % interval of a binomial share k/n (None for n = 0):
    (p + z²/2n ± z √(p(1 − p)/n + z²/4n²)) / (1 + z²/n), p = k/n, clipped to [0, 1]."""
    if n == 0:
        return None
    p = k / n
    den = 1 + z * z / n
    mid = (p + z * z / (2 * n)) / den
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return [max(0.0, mid - half), min(1.0, mid + half)]


def pooled_sed(sed: ArrayLike, seconds: ArrayLike) -> float:
    """The daily dose S_ed (MPa) of several records pooled into one exposure: the ISO 2631-5
    doses are sixth-power sums, D = (Σ A⁶)^⅙, and S_ed scales with (t_d/t_m)^⅙, so
    S_ed⁶ = Σ_r S_ed,r⁶ t_r / Σ_r t_r (records r of t_r s)."""
    sed, seconds = np.asarray(sed, float), np.asarray(seconds, float)
    return float((np.sum(sed ** 6 * seconds) / np.sum(seconds)) ** (1 / 6))


def table(runs: Sequence[Mapping[str, Any]], impacts: pa.Table | None = None,
          exposure: Mapping[str, Any] | None = None) -> list[dict]:
    """One row per design point (parameters and sea state), over all its runs and impacts.

    * ``impacts``, ``runs``: totals;
    * ``seat_peak_p50_g`` … ``seat_peak_p99_9_g`` and ``max_seat_peak_g``: the distribution of
      the per-impact seat peaks over all the point's impacts (``impacts``: the impact rows;
      without them, the largest of the runs' maxima);
    * ``bottoming_rate`` (also ``bottoming_share``): bottomed impacts / impacts, with its
      Wilson 95 % interval ``bottoming_rate_ci95``; ``topping_share``: impacts that hit the
      top stop / impacts, with ``topping_share_ci95``; ``dri_p95``: the 95th percentile of
      the impacts' DRI;
    * ``Sed_MPa``, ``R``, ``R_modified``, ``probability_modified``: from the dose pooled over
      the runs (:func:`pooled_sed`: the runs are one exposure of their total duration), not
      an average of per-run R; ``R_runs``/``R_modified_runs``: the runs' own [min, max];
      ``R_ci95``/``R_modified_ci95``: the percentile bootstrap over the runs, the 2.5th and
      97.5th percentiles of the pooled dose over BOOTSTRAP resamples (one generator seeded
      with 0, drawn for the design points in order), mapped through R (increasing in S_ed);
    * ``impacts_above_iso2631_5_validity``: impacts with seat peaks above 4 g, where ISO
      2631-5:2004's lumbar model is not validated (thesis 3.3.2); ``runs_with_warnings``;
    * ``a8_m_s2``, ``vdv_daily_m_s1_75``: the daily exposure (:func:`daily_exposure`);
    * ``seat_peak_unfiltered_p99_g``: the 99th percentile of the pan's unfiltered peaks (what a
      seat-pad accelerometer reads); ``gas_peak_max_bar``: the highest gas pressure of the
      point's impacts (a gas spring only); each only where the impact rows carry it;
    * ``pelvis_peak_p99_g``, ``head_peak_p99_g``, ``lift_off_share``: a segmented occupant's
      99th-percentile unfiltered pelvis and head peaks and the share of impacts with a
      lift-off (only where the impact rows carry them);
    * ``warnings``: the runs' validity warnings (distinct).
    ``exposure``: the sweep's ``[exposure]`` dict (default: the case study's)."""
    from sms_mj.injury.iso2631_5 import Exposure

    ex = Exposure(**(exposure or {}))
    keys = sorted({k for r in runs for k in r if k.startswith(("param_", "sea_"))})
    peaks_by_run, extra_by_run, body_by_run = _impacts_by_run(impacts)
    optional: list[tuple[str, Callable[[Sequence[float]], float], dict[int, list[float]]]] = [
        ("seat_peak_unfiltered_p99_g", _p99, _column_by_run(impacts, "seat_peak_unfiltered_g")),
        ("gas_peak_max_bar", max, _column_by_run(impacts, "gas_peak_bar"))]
    groups: dict[tuple[Any, ...], list[Mapping[str, Any]]] = {}
    for r in runs:
        groups.setdefault(tuple(r.get(k) for k in keys), []).append(r)
    rng = np.random.default_rng(0)
    rows = []
    for key, rs in groups.items():
        row = dict(zip(keys, key))
        n_imp = int(sum(r.get("impacts", 0) for r in rs))
        row["runs"], row["impacts"] = len(rs), n_imp
        pk = [p for r in rs for p, _ in peaks_by_run.get(r["run"], [])]
        bot = [b for r in rs for _, b in peaks_by_run.get(r["run"], [])]
        for q in PERCENTILES:
            row[f"seat_peak_p{q:g}_g".replace(".", "_")] = float(np.percentile(pk, q)) if pk else None
        row["max_seat_peak_g"] = float(max(pk)) if pk else max((r.get("max_seat_peak_g", 0.0) for r in rs), default=0.0)
        if peaks_by_run:
            k = sum(b > 0 for b in bot)
            row["bottoming_rate"] = k / len(bot) if bot else 0.0
            row["bottoming_rate_ci95"] = _wilson(k, len(bot))
        else:
            row["bottoming_rate"] = float(np.mean([r["bottoming_rate"] for r in rs]))
            row["bottoming_rate_ci95"] = None
        ex_rows = [x for r in rs for x in extra_by_run.get(r["run"], [])]
        kt = sum(t > 0 for _, t in ex_rows)
        row["bottoming_share"], row["bottoming_share_ci95"] = row["bottoming_rate"], row["bottoming_rate_ci95"]
        row["topping_share"] = kt / len(ex_rows) if ex_rows else 0.0
        row["topping_share_ci95"] = _wilson(kt, len(ex_rows))
        dris = [d for d, _ in ex_rows if d is not None]
        row["dri_p95"] = float(np.percentile(dris, 95)) if dris else None
        row.update(_pooled_risk([r for r in rs if r.get("Sed_MPa") is not None], ex, rng))
        for name, agg, by_run in optional:
            vals = [v for r in rs for v in by_run.get(r["run"], [])]
            if vals:
                row[name] = float(agg(vals))
        body = [x for r in rs for x in body_by_run.get(r["run"], [])]
        if body:  # the body on the seat, beside the seat's own peaks
            row["pelvis_peak_p99_g"] = float(np.percentile([x[0] for x in body], 99))
            row["head_peak_p99_g"] = float(np.percentile([x[1] for x in body], 99))
            row["lift_off_share"] = sum(x[2] > 0 for x in body) / len(body)
        out = sum(r.get("impacts_above_iso2631_5_validity", 0) for r in rs)
        row["impacts_above_iso2631_5_validity"] = int(out)
        row["runs_with_warnings"] = sum(bool(r.get("warnings")) for r in rs)
        row.update(daily_exposure(rs, ex))
        row["warnings"] = sorted({w for r in rs for w in r.get("warnings", [])})
        rows.append(row)
    return rows


def _p99(values: Sequence[float]) -> float:
    return float(np.percentile(values, 99))


def _column_by_run(impacts: pa.Table | None, column: str) -> dict[int, list[float]]:
    """An optional impact column's values per run, {run: [value]}, leaving out None and NaN
    (inf stays: a closed gas column's pressure); empty where the table lacks the column."""
    out: dict[int, list[float]] = {}
    if impacts is None or not impacts.num_rows:
        return out
    for run, v in zip(impacts.column("run").to_pylist(), impact_column(impacts, column, None)):
        if v is not None and not math.isnan(v):
            out.setdefault(run, []).append(v)
    return out


def _impacts_by_run(impacts: pa.Table | None) -> tuple[dict, dict, dict]:
    """The impact columns :func:`table` reads, per run: {run: [(seat peak g, bottoming
    events)]}, {run: [(DRI, topping events)]} and a segmented occupant's {run: [(pelvis peak
    g, head peak g, lift-offs)]} (empty without impact rows)."""
    peaks_by_run: dict[int, list[tuple[float, int]]] = {}
    extra_by_run: dict[int, list[tuple[float | None, int]]] = {}
    body_by_run: dict[int, list[tuple[float, float | None, int | None]]] = {}
    if impacts is not None and impacts.num_rows:
        for run, pk, b in zip(impacts.column("run").to_pylist(), impacts.column("seat_peak_g").to_pylist(),
                              impacts.column("bottoming_events").to_pylist()):
            peaks_by_run.setdefault(run, []).append((pk, b))
        top, dri = impact_column(impacts, "topping_events", 0), impact_column(impacts, "dri", None)
        for run, d, t in zip(impacts.column("run").to_pylist(), dri, top):
            extra_by_run.setdefault(run, []).append((d, t))
        if "pelvis_peak_g" in impacts.column_names:
            for run, p, h, lo in zip(*(impacts.column(c).to_pylist() for c in
                                       ("run", "pelvis_peak_g", "head_peak_g", "lift_off_events"))):
                if p is not None:
                    body_by_run.setdefault(run, []).append((p, h, lo))
    return peaks_by_run, extra_by_run, body_by_run


def _pooled_risk(dosed: list[Mapping[str, Any]], ex: Exposure, rng: np.random.Generator) -> dict:
    """A design point's risk from the dose of its dosed runs pooled (:func:`table`): S_ed, R,
    the modified R and probability (None without a dosed run), the runs' [min, max] of R
    and R_modified, and their bootstrap 95 % intervals (drawn from ``rng``; None for one run)."""
    from sms_mj.injury.iso2631_5 import modified_risk, risk_factor

    row = dict.fromkeys(("Sed_MPa", "R", "R_modified", "probability_modified"))
    if not dosed:
        return row
    sed = np.array([r["Sed_MPa"] for r in dosed])
    sec = np.array([r.get("record_s", 1.0) for r in dosed])
    s_pool = pooled_sed(sed, sec)
    mod = modified_risk(s_pool, ex)
    row.update(Sed_MPa=s_pool, R=risk_factor(s_pool, ex), R_modified=mod["R"], probability_modified=mod["probability"],
               R_runs=[min(r["R"] for r in dosed), max(r["R"] for r in dosed)],
               R_modified_runs=[min(r["R_modified"] for r in dosed), max(r["R_modified"] for r in dosed)])
    if len(dosed) > 1:
        idx = rng.integers(len(dosed), size=(BOOTSTRAP, len(dosed)))
        boot = (np.sum(sed[idx] ** 6 * sec[idx], axis=1) / np.sum(sec[idx], axis=1)) ** (1 / 6)
        lo, hi = np.percentile(boot, [2.5, 97.5])
        row["R_ci95"] = [risk_factor(lo, ex), risk_factor(hi, ex)]
        row["R_modified_ci95"] = [modified_risk(lo, ex)["R"], modified_risk(hi, ex)["R"]]
    else:
        row["R_ci95"] = row["R_modified_ci95"] = None
    return row


def daily_exposure(runs: Sequence[Mapping[str, Any]], exposure: Exposure) -> dict[str, float | None]:
    """The daily ISO 2631-1 / EU-directive exposure of a design point from its runs' z-axis
    values, the runs read as one exposure of their total duration T = Σ t_r:

    * a_w from the energy average, a_w² = Σ a_w,r² t_r / T; A(8) = k a_w √(h/8 h) with
      k_z = 1 (Directive 2002/44/EC, annex A; h: ``exposure.hours_per_day``);
    * VDV from the fourth-power sum, VDV⁴ = Σ VDV_r⁴ (the fourth-power dose of ISO 2631-1
      6.3.2 adds over successive periods), scaled to the day as
      :func:`sms_mj.injury.iso2631_1.health_metrics` scales one record:
      VDV_day = VDV (h·3600 s / T)^¼ (the exposure repeated at the same rate).

    Returns {a8_m_s2, vdv_daily_m_s1_75} (None without a dosed run) to read against the
    directive's action/limit values 0.5/1.15 m/s² and 9.1/21 m/s^1.75."""
    rs = [r for r in runs if r.get("aw_z") is not None and r.get("record_s")]
    if not rs:
        return {"a8_m_s2": None, "vdv_daily_m_s1_75": None}
    T = float(sum(r["record_s"] for r in rs))
    aw = math.sqrt(sum(r["aw_z"] ** 2 * r["record_s"] for r in rs) / T)
    vdv = sum(r["vdv_z"] ** 4 for r in rs) ** 0.25
    h = exposure.hours_per_day
    return {"a8_m_s2": aw * math.sqrt(h / 8.0), "vdv_daily_m_s1_75": vdv * (h * 3600.0 / T) ** 0.25}


def summary_columns(table: Sequence[Mapping[str, Any]]) -> tuple[list[str], list[list[str]]]:
    """The summary table as text cells with units: (header, rows), the swept keys, runs,
    impacts, per-impact seat peaks (99th percentile and maximum), bottoming share with its
    95 % interval, topping share, the pooled R and R_modified with their 95 % intervals over the runs, and
    the modified probability, the impacts above ISO 2631-5's validity (4 g) and the daily
    A(8) and VDV; where the rows carry them, the pan's unfiltered p99 peak and the highest
    gas pressure, then a segmented occupant's pelvis, head and lift-off columns; rows sorted
    by the swept keys.  ``summary_lines`` prints it,
    the HTML report (:mod:`sms_mj.sweep.report`) shows it."""
    from sms_mj.sweep.plots import swept_axes

    if not table:
        return [], []
    x, lines = swept_axes(table)
    keys = [k for k in [x, *lines] if k]

    def rng(v: Sequence[float] | None, fmt: str) -> str:
        return "–" if v is None else f"{fmt.format(v[0])}–{fmt.format(v[1])}"

    head = [k.split("_", 1)[1] for k in keys] + ["runs", "impacts", "p99 g (10 Hz)", "max g (10 Hz)", "bottoming %",
                                                 "(95 %)", "topping %", "R", "(95 %)", "R_mod", "(95 %)", "P_mod %",
                                                 "> 4 g", "A(8) m/s²", "VDV/day m/s^1.75"]
    # where the impact rows carry them: the pan's unfiltered peak (a seat-pad accelerometer),
    # the gas strut's highest pressure
    extra = [(k, h, f) for k, h, f in (("seat_peak_unfiltered_p99_g", "pan p99 g", "{:.1f}"),
                                       ("gas_peak_max_bar", "gas max bar", "{:.0f}"))
             if any(r.get(k) is not None for r in table)]
    head += [h for _, h, _ in extra]
    occupied = any("pelvis_peak_p99_g" in r for r in table)
    if occupied:  # the body on the seat: pelvis and head (unfiltered), lift-offs
        head += ["pelvis p99 g", "head p99 g", "lift-off %"]
    body = []
    for r in sorted(table, key=lambda r: tuple(str(r.get(k)) if isinstance(r.get(k), str) else r.get(k) or 0 for k in keys)):
        ci = r.get("bottoming_rate_ci95")
        body.append([f"{r[k]:g}" if isinstance(r[k], float) else str(r[k]) for k in keys] + [
            str(r["runs"]), str(r["impacts"]),
            "–" if r.get("seat_peak_p99_g") is None else f"{r['seat_peak_p99_g']:.2f}", f"{r['max_seat_peak_g']:.2f}",
            f"{100 * r['bottoming_rate']:.1f}", rng(None if ci is None else [100 * ci[0], 100 * ci[1]], "{:.1f}"),
            "–" if r.get("topping_share") is None else f"{100 * r['topping_share']:.1f}",
            "–" if r.get("R") is None else f"{r['R']:.3f}", rng(r.get("R_ci95"), "{:.2f}"),
            "–" if r.get("R_modified") is None else f"{r['R_modified']:.3f}", rng(r.get("R_modified_ci95"), "{:.2f}"),
            "–" if r.get("probability_modified") is None else f"{100 * r['probability_modified']:.1f}",
            str(r.get("impacts_above_iso2631_5_validity", 0)),
            "–" if r.get("a8_m_s2") is None else f"{r['a8_m_s2']:.3f}",
            "–" if r.get("vdv_daily_m_s1_75") is None else f"{r['vdv_daily_m_s1_75']:.2f}"])
        body[-1] += ["–" if r.get(k) is None else f.format(r[k]) for k, _, f in extra]
        if occupied:
            body[-1] += ["–" if r.get("pelvis_peak_p99_g") is None else f"{r['pelvis_peak_p99_g']:.1f}",
                         "–" if r.get("head_peak_p99_g") is None else f"{r['head_peak_p99_g']:.1f}",
                         "–" if r.get("lift_off_share") is None else f"{100 * r['lift_off_share']:.0f}"]
    return head, body


def summary_lines(table: Sequence[Mapping[str, Any]]) -> list[str]:
    """The summary table (:func:`summary_columns`) as aligned text lines."""
    head, body = summary_columns(table)
    if not head:
        return ["(no runs)"]
    w = [max(len(h), *(len(b[i]) for b in body)) for i, h in enumerate(head)]
    out = ["  ".join(h.rjust(w[i]) for i, h in enumerate(head))]
    out += ["  ".join(c.rjust(w[i]) for i, c in enumerate(b)) for b in body]
    return out


def recommendation_lines(recs: Sequence[Mapping[str, Any]], param: str) -> list[str]:
    """Text of :func:`recommend`'s answer, one line per group of the other keys (named only
    where they differ between the groups): the value, its risk, the binding criterion and the
    reason."""
    keys = [k for k in (recs[0] if recs else {}) if k.startswith(("param_", "sea_"))
            and len({str(r.get(k)) for r in recs}) > 1]
    lines = []
    for r in recs:
        where = ", ".join(f"{k.split('_', 1)[1]}={r[k]}" for k in keys)
        where = f"{where}: " if where else ""
        v = r["recommended"]
        shown = f"{v:g}" if isinstance(v, float) else str(v)
        risk = "" if r.get("R_modified") is None else (f" (R_mod {r['R_modified']:.3f}, "
                                                       f"P {100 * r['probability_modified']:.1f} %)")
        lines.append(f"{where}{param} = {shown}{risk}, binding: {r['binding'] or 'none (lowest risk)'}; "
                     f"{r['reason']}")
    return lines
