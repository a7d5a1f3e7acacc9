"""The sweep's one-page report, ``OUT/report.html``: what a user sends a colleague.

Self-contained (the plots are embedded as base64 PNG; no script, style sheet or font is
fetched): the summary table with units (the cells of
:func:`sms_mj.sweep.results.summary_columns`, the same text the command prints), the
recommendation (:func:`sms_mj.sweep.results.recommendation_lines`, the text of ``recommend``),
the plots, the assumptions (seat, sea-state law and its statistics per sea, impact and
bottoming thresholds, settling rule, seeds, stepping, the signal path of the metrics, the
exposure scenario) with the validity warnings the run rows carry, and relative links to the
rerun traces of the worst impacts when the sweep wrote them.
"""
from __future__ import annotations

import base64
import html
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, cast

from sms_mj.records import atomic_write

if TYPE_CHECKING:
    from sms_mj.occupants import OccupantName
    from sms_mj.sweep.results import SweepSummary
    from sms_mj.sweep.spec import Run, SweepSpec

CSS = """body{font-family:system-ui,sans-serif;max-width:1100px;margin:1.5em auto;padding:0 1em;color:#222}
h1{font-size:1.5em}h2{font-size:1.15em;margin-top:1.4em;border-bottom:1px solid #ccc}
table{border-collapse:collapse;font-size:.9em}td,th{padding:.25em .6em;border-bottom:1px solid #ddd;text-align:right}
th{background:#f3f3f3}.rec{font-size:1.05em;background:#eef6ee;padding:.6em 1em;border-left:4px solid #2a2}
.warn{color:#a40}figure{display:inline-block;margin:.4em}figure img{width:480px;border:1px solid #ddd}
code{background:#f5f5f5;padding:0 .2em}"""


def _e(x: Any) -> str:
    return html.escape(str(x))


def _occupant_line(spec: SweepSpec) -> str:
    """What the seat carries: the occupant of the design points and its idealisations."""
    from sms_mj import occupants

    names = sorted({str(r.params.get("occupant", "rigid")) for r in spec.runs})
    belted = sorted({bool(r.params.get("belted", False)) for r in spec.runs})
    parts = []
    for n in names:
        if n == "rigid":
            parts.append("rigid: one point mass welded to the seat pan (the thesis' idealisation: it cannot lift "
                         "off, and the pan carries it whole)")
        else:
            d = occupants.describe(cast("OccupantName", n))  # the spec's occupants are checked names
            parts.append(f"{_e(n)}: {_e(d['title'])} ({_e(d['source'])}), segments {_e(', '.join(d['segments']))} on "
                         "vertical rails over the seat node, a compression-only seat contact (it can lift off and "
                         "land), vertical motion only, no legs and no hands (docs/occupant.md)")
    belts: dict[tuple[bool, ...], str] = {
        (False,): "unbelted: with no legs and no hands nothing holds the body down in a free fall, so it floats off "
                  "the pan and lands on it",
        (True,): "belted (a tension-only lap belt, with slack; it stands in for the foot straps and hand "
                 "holds the model lacks)"}
    belt = belts.get(tuple(belted), "belted and unbelted")
    return (f"Occupant: {'; '.join(parts)}; {belt if names != ['rigid'] else 'no belt'}.  DRI and ISO 2631-5 read "
            "the seat-pan acceleration, the input their standards define.")


def _assumptions(spec: SweepSpec, runs: list[dict]) -> list[str]:
    """Assumption lines (HTML-escaped text) from the sweep file and the run rows."""
    from sms_mj.injury.iso2631_5 import FS_RNN
    from sms_mj.sweep.run import RECORD_HZ
    from sms_mj.sweep.sources import deck_source

    lines = [f"Seat model <code>{_e(spec.model)}</code>; parameters per design point as in the table; "
             f"design {_e(spec.design)}, {_e(spec.repeats)} seeded repeat(s) per point."]
    seen: dict[str, Run] = {}
    for r in spec.runs:
        seen.setdefault(repr(sorted(r.sea.items())), r)
    for r in seen.values():
        st = deck_source(spec, r).stats
        sea = ", ".join(f"{k} = {v}" for k, v in r.sea.items() if v is not None and k != "units")
        if "a_mean_g" in st:
            lines.append(
                f"Sea ({_e(sea)}): every encounter on the deck ({st['encounter_rate_per_min']:.1f} a minute), its "
                f"peak at the seat's station ({st['station_m']:g} m forward of the LCG, factor "
                f"{st['station_factor']:.3f}; bow factor {st['bow_factor']:.3f}) from an exponential law of mean "
                f"ā = {st['a_mean_g']:.3f} g ({_e(st.get('a_mean_source', ''))}); the listed impacts are the encounters "
                f"above {st['threshold_g']:g} g (threshold + Exp(ā)), {st['impact_rate_per_min']:.1f} a minute in the "
                "first run; the deck record is anti-aliased (each sample the pulse train's mean over its interval); "
                f"craft data: {_e(st.get('craft_source', st.get('craft', '')))} (sms_mj/waves/seastate.py).")
        else:
            lines.append(f"Sea ({_e(sea)}): the deck record, impacts found by sms_mj.waves.impacts.segment "
                         f"({st['impact_rate_per_min']:.1f} a minute).")
    lines += [
        f"Sea time per run: {spec.duration_s:g} s.  Seeds: master seed {_e(spec.seed)}; "
        + ("common random numbers: the seed belongs to the sea point and the repeat (numpy SeedSequence.spawn), so "
           "every design point of one repeat meets the same sea"
           if spec.crn else
           f"independent seas (crn = false): each of the {len(spec.runs)} runs has its own seed from numpy "
           "SeedSequence.spawn in design order")
        + " (columns <code>seed</code> and <code>repeat</code> of runs.parquet); the results do not depend on the "
        "worker count.",
        _occupant_line(spec),
        f"Time stepping: {_e(spec.stepping)} (sms_mj.engine.simulate).",
        "Simulation: each run's whole sea in one simulation from the seat at rest (every encounter is on the "
        "deck); an impact's span runs from the midpoint after the listed impact before it to the midpoint before "
        "the next; the seat is at rest at a span's end when its relative speed is < 1 cm/s and its spring within "
        "1 mm of its rest length.",
        "Bottoming: an entry of the main spring into its hard zone at its short end during the impact (for a gas "
        "spring: less than 10 % of its stroke left on the ideal gas law, not contact); the bottoming share is "
        "bottomed impacts / impacts, with its Wilson 95 % interval.",
        "Filtering (sms_mj.injury.conventions): seat peaks and transmissibility through the thesis' 10 Hz "
        "rigid-body low-pass (4th-order Butterworth, zero phase); DRI and the ISO methods on the unfiltered seat.",
        f"Metrics: seat acceleration as simulated (absolute, vertical, no low-pass), sampled at {RECORD_HZ:g} Hz "
        "over the whole sea time; ISO 2631-1 W_k "
        "weighting (a_w, VDV; the daily A(8) and VDV pooled over a design point's runs); ISO 2631-5: "
        f"low-passed at {0.4 * FS_RNN:g} Hz and resampled to {FS_RNN:g} Hz for the lumbar model, the dose pooled "
        "over a design point's runs (S_ed⁶ time-weighted), R and the modified R with bootstrap 95 % intervals over the runs.",
        "Exposure: " + (", ".join(f"{k} = {v}" for k, v in spec.exposure.items())
                        or "the chapter-5 case study's defaults") + ".",
    ]
    return lines


def _criteria_table(recs: Sequence[Mapping[str, Any]], param: str) -> str:
    """HTML: every candidate value of each group with its criteria (value / limit, met)."""
    from sms_mj.sweep.decide import CRITERIA_SOURCES

    names = list(recs[0]["criteria"])
    keys = [k for k in recs[0] if k.startswith(("param_", "sea_")) and len({str(r.get(k)) for r in recs}) > 1]
    head = [k.split("_", 1)[1] for k in keys] + [param] + names + ["meets all", "chosen"]
    rows = []
    for r in recs:
        for c in r["candidates"]:
            cells = [str(r[k]) for k in keys] + [str(c["value"])]
            for n in names:
                x = c["criteria"][n]
                v = "–" if x["value"] is None else f"{x['value']:.3g}"
                cells.append(f"{v} / {x['limit']:g} {'✓' if x['met'] else '✗'}")
            cells += ["yes" if c["meets_all"] else "no", "◀" if c["value"] == r["recommended"] else ""]
            rows.append(cells)
    src = "".join(f"<li><code>{_e(n)}</code>: {_e(CRITERIA_SOURCES.get(n, ''))}</li>" for n in names)
    return ("<h2>Criteria</h2><p>Each value against each limit (value / limit, ✓ met); the limits and their "
            f"sources:</p><ul>{src}</ul><div style='overflow-x:auto'><table id=criteria><tr>"
            + "".join(f"<th>{_e(h)}</th>" for h in head) + "</tr>"
            + "".join("<tr>" + "".join(f"<td>{_e(c)}</td>" for c in row) + "</tr>" for row in rows)
            + "</table></div>")


def _differences_table(comps: Sequence[Mapping[str, Any]]) -> str:
    """HTML: the paired differences b − a of adjacent values, their 95 % intervals and whether
    the pair is distinguishable (the interval excludes 0)."""
    if not comps:
        return "<h2>Differences</h2><p>(no swept parameter with two values)</p>"
    rows = []
    for c in comps:
        where = ", ".join(f"{k} = {v}" for k, v in c["where"].items())
        ci = "–" if c["ci95"] is None else f"{c['ci95'][0]:.3g} … {c['ci95'][1]:.3g}"
        dist = {None: "–", True: "yes", False: "no"}[c["distinguishable"]]
        rows.append([c["param"], str(c["a"]), str(c["b"]), where, c["metric"], f"{c['diff']:.3g}", ci,
                     str(c["paired_runs"]), dist])
    head = ["param", "a", "b", "where", "metric", "b − a", "95 % interval", "pairs", "distinguishable"]
    return ("<h2>Differences</h2><p>Paired differences between adjacent values, run by run with the same repeat "
            "(the same sea under common random numbers); the interval is Student's t on the pairs.</p>"
            "<div style='overflow-x:auto'><table id=differences><tr>" + "".join(f"<th>{_e(h)}</th>" for h in head)
            + "</tr>" + "".join("<tr>" + "".join(f"<td>{_e(c)}</td>" for c in row) + "</tr>" for row in rows)
            + "</table></div>")


def write_report(spec: SweepSpec, summary: SweepSummary, runs: list[dict], out: str | Path, *,
                 recommendations: Sequence[Mapping[str, Any]] | None = None, param: str | None = None,
                 traces: Sequence[str | os.PathLike | tuple[str | os.PathLike, str]] = ()) -> Path:
    """Write ``out/report.html`` (atomically) and return its path.

    ``summary``: the sweep summary (:func:`sms_mj.sweep.results.gather`); ``runs``: the run
    rows; ``recommendations``/``param``: :func:`sms_mj.sweep.results.recommend`'s answer for
    the swept parameter (None: no line); ``traces``: rerun recordings, each a path or (path,
    description), linked by their paths relative to ``out``."""
    from sms_mj.sweep.results import recommendation_lines, summary_columns

    out = Path(out)
    head, body = summary_columns(summary.table)
    parts = [f"<!DOCTYPE html><html lang=en><head><meta charset=utf-8><title>sweep {_e(summary.sweep)}</title>"
             f"<style>{CSS}</style></head><body>",
             f"<h1>Sweep <code>{_e(Path(str(summary.sweep)).name)}</code>: {_e(summary.model)}</h1>",
             f"<p>{summary.runs} runs of {spec.duration_s:g} s of sea, {summary.impacts} impacts, "
             f"{summary.simulated_s:.0f} s simulated.</p>"]
    if recommendations and param is not None:
        parts.append("<h2>Recommendation</h2><p class=rec>The lowest modified ISO 2631-5 risk among the values "
                     "that meet every criterion (or, where none does, the one least over its limits):<br>"
                     + "<br>".join(_e(x) for x in recommendation_lines(recommendations, param)) + "</p>")
    parts.append("<h2>Summary per design point</h2>")
    if head:
        parts.append("<div style='overflow-x:auto'><table id=summary><tr>"
                     + "".join(f"<th>{_e(h)}</th>" for h in head) + "</tr>"
                     + "".join("<tr>" + "".join(f"<td>{_e(c)}</td>" for c in row) + "</tr>" for row in body)
                     + "</table></div>")
        parts.append("<p>Seat peaks: per impact, absolute vertical seat acceleration in g through the 10 Hz "
                     "rigid-body filter (p99: 99th percentile over the impacts); pan: the same peak unfiltered, "
                     "what a seat-pad accelerometer reads; gas max: the strut's highest absolute pressure over "
                     "the impacts; pelvis, head (a segmented "
                     "occupant): their unfiltered absolute peaks, and the share of impacts with a lift-off; "
                     "topping %: the impacts that hit the seat's top stop on the rebound; "
                     "R, R_mod: ISO 2631-5 risk factor and "
                     "the modified method's, from the pooled dose, with 95 % intervals over the runs; P_mod: the "
                     "modified method's injury probability; &gt; 4 g: impacts outside ISO 2631-5:2004's validity "
                     "(thesis 3.3.2), where R is a lower bound; A(8), VDV/day: the daily exposure at the sweep's "
                     "[exposure], against the EU directive's 0.5/1.15 m/s² and 9.1/21 m/s^1.75.</p>")
    else:
        parts.append("<p>(no runs)</p>")
    if recommendations and param is not None:
        parts.append(_criteria_table(recommendations, param))
    parts.append(_differences_table(summary.comparisons))
    if summary.plots:
        parts.append("<h2>Plots</h2>")
        for name in summary.plots:
            data = base64.b64encode((out / name).read_bytes()).decode("ascii")
            parts.append(f"<figure><img alt='{_e(name)}' src='data:image/png;base64,{data}'>"
                         f"<figcaption>{_e(name)}</figcaption></figure>")
    if traces:
        parts.append("<h2>Traces of the worst impacts</h2><p>Open with <code>rerun FILE</code>.</p><ul>")
        for p in traces:
            p, what = (p, "") if isinstance(p, (str, os.PathLike)) else p
            rel = Path(os.path.relpath(Path(p).resolve(), out.resolve())).as_posix()
            parts.append(f"<li><a href='{_e(rel)}'>{_e(Path(p).name)}</a>{': ' + _e(what) if what else ''}</li>")
        parts.append("</ul>")
    parts.append("<h2>Assumptions</h2><ul>" + "".join(f"<li>{x}</li>" for x in _assumptions(spec, runs)) + "</ul>")
    warns = summary.warnings
    parts.append("<h2>Validity warnings</h2>" + ("<ul>" + "".join(f"<li class=warn>{_e(w)}</li>" for w in warns) + "</ul>"
                                                   if warns else "<p>none</p>"))
    parts.append("</body></html>\n")
    text = "\n".join(parts)
    return atomic_write(out / "report.html", lambda p: p.write_text(text, encoding="utf-8"))
